#include "results/landscape_features.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "results/statistics.hpp"

namespace gaitopt::results {

namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();

double Mean(const std::vector<double>& v) {
  if (v.empty()) return kNan;
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

// Sample standard deviation (divisor n - 1).
double Sd(const std::vector<double>& v) {
  if (v.size() < 2) return kNan;
  const double m = Mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

double Pearson(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size() || a.size() < 2) return kNan;
  const double ma = Mean(a), mb = Mean(b);
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa > 0 && sbb > 0 ? sab / std::sqrt(saa * sbb) : kNan;
}

double Distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

// Adjusted R^2 of the least-squares fit of y on the columns of `terms` (an intercept added).
double AdjustedR2(const Eigen::MatrixXd& terms, const Eigen::VectorXd& y,
                  Eigen::VectorXd* coefficients = nullptr) {
  const Eigen::Index n = terms.rows(), p = terms.cols();
  if (n <= p + 1) return kNan;
  Eigen::MatrixXd design(n, p + 1);
  design.col(0).setOnes();
  design.rightCols(p) = terms;
  const Eigen::VectorXd beta = design.colPivHouseholderQr().solve(y);
  if (coefficients) *coefficients = beta;
  const double total = (y.array() - y.mean()).square().sum();
  if (!(total > 0)) return kNan;
  const double residual = (y - design * beta).squaredNorm();
  const double r2 = 1.0 - residual / total;
  return 1.0 - (1.0 - r2) * static_cast<double>(n - 1) / static_cast<double>(n - p - 1);
}

// The sample's points as an N x n matrix.
Eigen::MatrixXd Points(const LandscapeSample& s) {
  const Eigen::Index rows = static_cast<Eigen::Index>(s.x.size());
  const Eigen::Index n = rows ? static_cast<Eigen::Index>(s.x[0].size()) : 0;
  Eigen::MatrixXd x(rows, n);
  for (Eigen::Index i = 0; i < rows; ++i)
    for (Eigen::Index j = 0; j < n; ++j) x(i, j) = s.x[i][j];
  return x;
}

// Every product x_j x_k, j < k, as columns.
Eigen::MatrixXd Interactions(const Eigen::MatrixXd& x) {
  const Eigen::Index n = x.cols();
  Eigen::MatrixXd out(x.rows(), n * (n - 1) / 2);
  Eigen::Index c = 0;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index k = j + 1; k < n; ++k) out.col(c++) = x.col(j).cwiseProduct(x.col(k));
  return out;
}

Eigen::MatrixXd Join(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  Eigen::MatrixXd out(a.rows(), a.cols() + b.cols());
  out << a, b;
  return out;
}

// Pairwise distances of the points `index` selects.
std::vector<double> PairDistances(const LandscapeSample& s, const std::vector<size_t>& index) {
  std::vector<double> d;
  for (size_t a = 0; a < index.size(); ++a)
    for (size_t b = a + 1; b < index.size(); ++b)
      d.push_back(Distance(s.x[index[a]], s.x[index[b]]));
  return d;
}

// Entropy of consecutive unequal symbol pairs, base 6 (Munoz et al.'s H).
double Entropy(const std::vector<int>& psi) {
  if (psi.size() < 2) return kNan;
  double counts[3][3] = {};
  for (size_t i = 0; i + 1 < psi.size(); ++i) counts[psi[i] + 1][psi[i + 1] + 1] += 1;
  const double pairs = static_cast<double>(psi.size() - 1);
  double h = 0;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      if (a == b || counts[a][b] == 0) continue;
      const double p = counts[a][b] / pairs;
      h -= p * std::log(p) / std::log(6.0);
    }
  }
  return h;
}

// Partial information content: the symbols without zeros and without repeats, over n - 1.
double PartialInformation(const std::vector<int>& psi) {
  if (psi.size() < 2) return kNan;
  std::vector<int> kept;
  for (int s : psi)
    if (s != 0) kept.push_back(s);
  long changes = 0;
  for (size_t i = 1; i < kept.size(); ++i) changes += kept[i] != kept[i - 1] ? 1 : 0;
  return static_cast<double>(changes) / static_cast<double>(psi.size() - 1);
}

}  // namespace

std::vector<LandscapeFeature> DistributionFeatures(const std::vector<double>& y) {
  const double n = static_cast<double>(y.size());
  double skewness = kNan, kurtosis = kNan, peaks = kNan;
  if (y.size() >= 3) {
    const double m = Mean(y);
    double m2 = 0, m3 = 0, m4 = 0;
    for (double v : y) {
      const double d = v - m;
      m2 += d * d / n;
      m3 += d * d * d / n;
      m4 += d * d * d * d / n;
    }
    if (m2 > 0) {
      // e1071's type 3: b1 = g1 ((n - 1) / n)^(3/2), b2 = (g2 + 3)(1 - 1/n)^2 - 3.
      skewness = m3 / std::pow(m2, 1.5) * std::pow((n - 1) / n, 1.5);
      kurtosis = m4 / (m2 * m2) * std::pow(1 - 1 / n, 2) - 3;
      // bw.nrd0: 0.9 min(sd, IQR / 1.34) n^(-1/5).
      const double iqr = Quantile(y, 0.75) - Quantile(y, 0.25);
      double spread = std::min(Sd(y), iqr / 1.34);
      if (!(spread > 0)) spread = Sd(y);
      const double h = 0.9 * spread * std::pow(n, -0.2);
      const auto [lo_it, hi_it] = std::minmax_element(y.begin(), y.end());
      const double lo = *lo_it - 3 * h, hi = *hi_it + 3 * h;
      constexpr int kGrid = 512;
      std::vector<double> density(kGrid);
      const double step = (hi - lo) / (kGrid - 1);
      for (int g = 0; g < kGrid; ++g) {
        const double at = lo + step * g;
        double sum = 0;
        for (double v : y) sum += std::exp(-0.5 * std::pow((at - v) / h, 2));
        density[g] = sum / (n * h * std::sqrt(2 * M_PI));
      }
      std::vector<int> minima = {0};
      for (int g = 1; g + 1 < kGrid; ++g)
        if (density[g] < density[g - 1] && density[g] < density[g + 1]) minima.push_back(g);
      minima.push_back(kGrid - 1);
      int count = 0;
      for (size_t k = 0; k + 1 < minima.size(); ++k) {
        double mass = 0;
        for (int g = minima[k]; g <= minima[k + 1]; ++g) mass += density[g] * step;
        count += mass > 0.01 ? 1 : 0;
      }
      peaks = count;
    }
  }
  return {{"ela_distr.skewness", skewness},
          {"ela_distr.kurtosis", kurtosis},
          {"ela_distr.number_of_peaks", peaks}};
}

std::vector<LandscapeFeature> MetaModelFeatures(const LandscapeSample& sample) {
  const Eigen::MatrixXd x = Points(sample);
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(
      sample.y.data(), static_cast<Eigen::Index>(sample.y.size()));
  const Eigen::Index n = x.cols();
  Eigen::VectorXd linear, quadratic;
  const double lin = AdjustedR2(x, y, &linear);
  double intercept = kNan, coef_min = kNan, coef_max = kNan;
  if (linear.size() == n + 1) {
    intercept = linear(0);
    coef_min = linear.tail(n).cwiseAbs().minCoeff();
    coef_max = linear.tail(n).cwiseAbs().maxCoeff();
  }
  const Eigen::MatrixXd squares = x.cwiseProduct(x);
  const double quad = AdjustedR2(Join(x, squares), y, &quadratic);
  double cond = kNan;
  if (quadratic.size() == 2 * n + 1) {
    const Eigen::VectorXd q = quadratic.tail(n).cwiseAbs();
    cond = q.maxCoeff() / q.minCoeff();
  }
  // The models with interactions only when the sample can fit them (2211 terms at n = 65).
  const Eigen::Index interaction_terms = n * (n - 1) / 2;
  double lin_interact = kNan, quad_interact = kNan;
  if (x.rows() > n + interaction_terms + 1) {
    const Eigen::MatrixXd products = Interactions(x);
    lin_interact = AdjustedR2(Join(x, products), y);
    if (x.rows() > 2 * n + interaction_terms + 1)
      quad_interact = AdjustedR2(Join(Join(x, squares), products), y);
  }
  return {{"ela_meta.lin_simple.adj_r2", lin},
          {"ela_meta.lin_simple.intercept", intercept},
          {"ela_meta.lin_simple.coef.min", coef_min},
          {"ela_meta.lin_simple.coef.max", coef_max},
          {"ela_meta.lin_simple.coef.max_by_min", coef_max / coef_min},
          {"ela_meta.lin_w_interact.adj_r2", lin_interact},
          {"ela_meta.quad_simple.adj_r2", quad},
          {"ela_meta.quad_simple.cond", cond},
          {"ela_meta.quad_w_interact.adj_r2", quad_interact}};
}

std::vector<LandscapeFeature> DispersionFeatures(const LandscapeSample& sample) {
  std::vector<size_t> all(sample.y.size());
  std::iota(all.begin(), all.end(), 0);
  const std::vector<double> everything = PairDistances(sample, all);
  const double mean_all = Mean(everything), median_all = Quantile(everything, 0.5);
  std::vector<LandscapeFeature> out;
  for (const auto& [q, label] :
       {std::pair<double, const char*>{0.02, "02"}, {0.05, "05"}, {0.10, "10"}, {0.25, "25"}}) {
    const double threshold = Quantile(sample.y, q);
    std::vector<size_t> best;
    for (size_t i = 0; i < sample.y.size(); ++i)
      if (sample.y[i] <= threshold) best.push_back(i);
    const std::vector<double> d = PairDistances(sample, best);
    const double mean = d.empty() ? kNan : Mean(d), median = d.empty() ? kNan : Quantile(d, 0.5);
    const std::string s(label);
    out.push_back({"disp.ratio_mean_" + s, mean / mean_all});
    out.push_back({"disp.ratio_median_" + s, median / median_all});
    out.push_back({"disp.diff_mean_" + s, mean - mean_all});
    out.push_back({"disp.diff_median_" + s, median - median_all});
  }
  return out;
}

std::vector<LandscapeFeature> InformationContentFeatures(const LandscapeSample& sample,
                                                         std::uint64_t seed) {
  const size_t count = sample.y.size();
  std::vector<LandscapeFeature> nan = {{"ic.h_max", kNan},
                                       {"ic.eps_s", kNan},
                                       {"ic.eps_max", kNan},
                                       {"ic.eps_ratio", kNan},
                                       {"ic.m0", kNan}};
  if (count < 3) return nan;
  // The walk: from a seeded start, always to the nearest point not yet visited.
  std::mt19937_64 rng(seed);
  std::vector<char> visited(count, 0);
  std::vector<size_t> order = {static_cast<size_t>(rng() % count)};
  visited[order[0]] = 1;
  while (order.size() < count) {
    const size_t at = order.back();
    size_t next = count;
    double best = std::numeric_limits<double>::infinity();
    for (size_t j = 0; j < count; ++j) {
      if (visited[j]) continue;
      const double d = Distance(sample.x[at], sample.x[j]);
      if (d < best) best = d, next = j;
    }
    visited[next] = 1;
    order.push_back(next);
  }
  std::vector<double> slopes;
  for (size_t i = 0; i + 1 < count; ++i) {
    const double d = Distance(sample.x[order[i]], sample.x[order[i + 1]]);
    slopes.push_back(d > 0 ? (sample.y[order[i + 1]] - sample.y[order[i]]) / d : 0.0);
  }
  std::vector<double> epsilons = {0.0};
  for (int k = 0; k < 1000; ++k) epsilons.push_back(std::pow(10.0, -5.0 + 20.0 * k / 999.0));
  std::vector<double> h(epsilons.size()), m(epsilons.size());
  for (size_t e = 0; e < epsilons.size(); ++e) {
    std::vector<int> psi(slopes.size());
    for (size_t i = 0; i < slopes.size(); ++i)
      psi[i] = std::abs(slopes[i]) <= epsilons[e] ? 0 : (slopes[i] > 0 ? 1 : -1);
    h[e] = Entropy(psi);
    m[e] = PartialInformation(psi);
  }
  const double h_max = *std::max_element(h.begin(), h.end());
  std::vector<double> at_max, above_half;
  double eps_s = kNan;
  for (size_t e = 0; e < epsilons.size(); ++e) {
    if (h[e] == h_max) at_max.push_back(epsilons[e]);
    if (std::isnan(eps_s) && h[e] < 0.05) eps_s = std::log10(epsilons[e]);
    if (m[e] > 0.5 * m[0]) above_half.push_back(epsilons[e]);
  }
  const double eps_ratio =
      above_half.empty() ? kNan
                         : std::log10(*std::max_element(above_half.begin(), above_half.end()));
  return {{"ic.h_max", h_max},
          {"ic.eps_s", eps_s},
          {"ic.eps_max", std::log10(Quantile(at_max, 0.5))},
          {"ic.eps_ratio", eps_ratio},
          {"ic.m0", m[0]}};
}

std::vector<LandscapeFeature> NearestBetterFeatures(const LandscapeSample& sample) {
  const size_t count = sample.y.size();
  std::vector<double> nn, nb, ratio, indegree_of, y_of;
  std::vector<double> indegree(count, 0);
  for (size_t i = 0; i < count; ++i) {
    double nearest = std::numeric_limits<double>::infinity(), better = nearest;
    size_t better_index = count;
    for (size_t j = 0; j < count; ++j) {
      if (j == i) continue;
      const double d = Distance(sample.x[i], sample.x[j]);
      nearest = std::min(nearest, d);
      if (sample.y[j] < sample.y[i] && d < better) better = d, better_index = j;
    }
    if (better_index == count || !std::isfinite(nearest)) continue;  // the best: none better
    nn.push_back(nearest);
    nb.push_back(better);
    ratio.push_back(better > 0 ? nearest / better : kNan);
    indegree[better_index] += 1;
  }
  for (size_t i = 0; i < count; ++i) {
    indegree_of.push_back(indegree[i]);
    y_of.push_back(sample.y[i]);
  }
  return {{"nbc.nn_nb.sd_ratio", Sd(nn) / Sd(nb)},
          {"nbc.nn_nb.mean_ratio", Mean(nn) / Mean(nb)},
          {"nbc.nn_nb.cor", Pearson(nn, nb)},
          {"nbc.dist_ratio.coeff_var", Sd(ratio) / Mean(ratio)},
          {"nbc.nb_fitness.cor", Pearson(indegree_of, y_of)}};
}

std::vector<LandscapeFeature> FitnessDistanceFeatures(const LandscapeSample& sample) {
  if (sample.y.size() < 3) return {{"fdc.cor_best", kNan}};
  const size_t best =
      static_cast<size_t>(std::min_element(sample.y.begin(), sample.y.end()) - sample.y.begin());
  std::vector<double> d;
  for (const auto& x : sample.x) d.push_back(Distance(x, sample.x[best]));
  return {{"fdc.cor_best", Pearson(sample.y, d)}};
}

std::vector<LandscapeFeature> LandscapeFeatures(const LandscapeSample& sample, std::uint64_t seed) {
  std::vector<LandscapeFeature> out = DistributionFeatures(sample.y);
  for (auto part : {MetaModelFeatures(sample), LevelSetFeatures(sample, seed),
                    DispersionFeatures(sample), InformationContentFeatures(sample, seed),
                    NearestBetterFeatures(sample), FitnessDistanceFeatures(sample)})
    out.insert(out.end(), part.begin(), part.end());
  return out;
}

}  // namespace gaitopt::results
