#include "results/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace gaitopt::results {
namespace {

// Number of ways to reach each U with m values of one sample among m + n (no ties):
// the recurrence c(m, n, u) = c(m - 1, n, u - n) + c(m, n - 1, u) (Mann & Whitney 1947).
std::vector<double> ExactUDistribution(int m, int n) {
  // table[j][u] for the current m, j = 0..n.
  std::vector<std::vector<double>> prev(n + 1), cur(n + 1);
  for (int j = 0; j <= n; ++j) prev[j] = {1.0};  // m = 0: U = 0 one way
  for (int i = 1; i <= m; ++i) {
    cur[0] = {1.0};
    for (int j = 1; j <= n; ++j) {
      std::vector<double> c(i * j + 1, 0.0);
      for (size_t u = 0; u < prev[j].size(); ++u) c[u + j] += prev[j][u];    // largest is from a
      for (size_t u = 0; u < cur[j - 1].size(); ++u) c[u] += cur[j - 1][u];  // largest from b
      cur[j] = std::move(c);
    }
    prev = cur;
  }
  return prev[n];
}

}  // namespace

MannWhitney MannWhitneyU(const std::vector<double>& a, const std::vector<double>& b) {
  const size_t m = a.size(), n = b.size();
  // Midranks of the pooled sample.
  std::vector<std::pair<double, int>> pooled;
  for (double v : a) pooled.push_back({v, 0});
  for (double v : b) pooled.push_back({v, 1});
  std::sort(pooled.begin(), pooled.end(),
            [](const auto& l, const auto& r) { return l.first < r.first; });
  double rank_sum_a = 0, tie_term = 0;
  bool ties = false;
  for (size_t i = 0; i < pooled.size();) {
    size_t j = i;
    while (j < pooled.size() && pooled[j].first == pooled[i].first) ++j;
    const double midrank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2.0;
    const double t = static_cast<double>(j - i);
    if (t > 1) {
      ties = true;
      tie_term += t * t * t - t;
    }
    for (size_t k = i; k < j; ++k)
      if (pooled[k].second == 0) rank_sum_a += midrank;
    i = j;
  }
  MannWhitney r;
  const double dm = static_cast<double>(m), dn = static_cast<double>(n);
  r.u = rank_sum_a - dm * (dm + 1) / 2;
  if (!ties && m <= 50 && n <= 50) {
    const std::vector<double> counts = ExactUDistribution(static_cast<int>(m), static_cast<int>(n));
    const double total = std::accumulate(counts.begin(), counts.end(), 0.0);
    const long u = std::lround(r.u);
    double lower = 0, upper = 0;
    for (size_t k = 0; k < counts.size(); ++k) {
      if (static_cast<long>(k) <= u) lower += counts[k];
      if (static_cast<long>(k) >= u) upper += counts[k];
    }
    r.p = std::min(1.0, 2.0 * std::min(lower, upper) / total);
    r.exact = true;
    return r;
  }
  const double mean = dm * dn / 2;
  const double N = dm + dn;
  const double variance = dm * dn / 12.0 * ((N + 1) - tie_term / (N * (N - 1)));
  if (variance <= 0) {
    r.p = 1.0;
    return r;
  }
  const double z = (std::abs(r.u - mean) - 0.5) / std::sqrt(variance);  // continuity correction
  r.p = std::min(1.0, std::erfc(std::max(z, 0.0) / std::sqrt(2.0)));
  return r;
}

std::vector<double> HolmAdjust(const std::vector<double>& p) {
  const size_t k = p.size();
  std::vector<size_t> order(k);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t l, size_t r) { return p[l] < p[r]; });
  std::vector<double> adjusted(k);
  double running = 0;
  for (size_t i = 0; i < k; ++i) {
    running = std::max(running, std::min(1.0, static_cast<double>(k - i) * p[order[i]]));
    adjusted[order[i]] = running;
  }
  return adjusted;
}

double SmallestAttainableP(int m, int n) {
  std::vector<double> a(m), b(n);
  std::iota(a.begin(), a.end(), 0.0);
  std::iota(b.begin(), b.end(), static_cast<double>(m));
  return MannWhitneyU(a, b).p;
}

std::optional<std::string> SignificanceWarning(int optimizers, int seeds, double alpha) {
  if (optimizers < 2 || seeds < 1) return std::nullopt;
  const double pairs = optimizers * (optimizers - 1) / 2.0;
  auto adjusted = [&](int s) { return std::min(1.0, pairs * SmallestAttainableP(s, s)); };
  if (adjusted(seeds) < alpha) return std::nullopt;
  int enough = seeds + 1;
  while (adjusted(enough) >= alpha) ++enough;
  auto text = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return std::string(buf);
  };
  return "with " + std::to_string(seeds) + " seeds no pair of the " + std::to_string(optimizers) +
         " optimizers can differ significantly after Holm correction: the smallest attainable "
         "Mann-Whitney p is " +
         text(SmallestAttainableP(seeds, seeds)) + ", " + text(adjusted(seeds)) +
         " after adjusting for " + text(pairs) + " pairs (alpha " + text(alpha) + "); " +
         std::to_string(enough) + " seeds or more could give a significant pair";
}

double VarghaDelaneyA12(const std::vector<double>& a, const std::vector<double>& b) {
  double wins = 0;
  for (double x : a)
    for (double y : b) wins += x > y ? 1.0 : (x == y ? 0.5 : 0.0);
  return wins / (static_cast<double>(a.size()) * static_cast<double>(b.size()));
}

const char* A12Magnitude(double a12) {
  const double d = std::abs(a12 - 0.5);
  if (d < 0.06) return "negligible";
  if (d < 0.14) return "small";
  if (d < 0.21) return "medium";
  return "large";
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return std::nan("");
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  const double frac = pos - static_cast<double>(lo);
  if (frac == 0) return v[lo];
  return v[lo] + frac * (v[hi] - v[lo]);
}

}  // namespace gaitopt::results
