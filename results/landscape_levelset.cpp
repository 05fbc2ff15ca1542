// Level-set features (flacco's ela_level): how well a linear and a quadratic discriminant
// separate the sample's best points from the rest, by 10-fold cross-validation.
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "results/landscape_features.hpp"
#include "results/statistics.hpp"

namespace gaitopt::results {

namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();

struct ClassModel {
  Eigen::VectorXd mean;
  Eigen::MatrixXd covariance;
  double prior = 0;
  std::size_t count = 0;
};

// The mean and the covariance (divisor count - 1) of the rows `index` of x.
ClassModel Fit(const Eigen::MatrixXd& x, const std::vector<Eigen::Index>& index, double total) {
  ClassModel m;
  m.count = index.size();
  m.prior = static_cast<double>(index.size()) / total;
  m.mean = Eigen::VectorXd::Zero(x.cols());
  for (Eigen::Index i : index) m.mean += x.row(i).transpose();
  m.mean /= static_cast<double>(index.size());
  m.covariance = Eigen::MatrixXd::Zero(x.cols(), x.cols());
  for (Eigen::Index i : index) {
    const Eigen::VectorXd d = x.row(i).transpose() - m.mean;
    m.covariance += d * d.transpose();
  }
  if (index.size() > 1) m.covariance /= static_cast<double>(index.size() - 1);
  return m;
}

// The misclassification error of LDA (pooled covariance) or QDA (one per class) over 10 folds;
// NaN when a fold leaves a class too small for its covariance (QDA: at most n points).
double CrossValidatedError(const Eigen::MatrixXd& x, const std::vector<int>& label, bool quadratic,
                           std::uint64_t seed) {
  const Eigen::Index count = x.rows(), n = x.cols();
  std::vector<int> fold(static_cast<size_t>(count));
  for (Eigen::Index i = 0; i < count; ++i) fold[i] = static_cast<int>(i % 10);
  std::mt19937_64 rng(seed);
  for (Eigen::Index i = count - 1; i > 0; --i)
    std::swap(fold[i], fold[static_cast<size_t>(rng() % static_cast<std::uint64_t>(i + 1))]);
  long wrong = 0;
  for (int f = 0; f < 10; ++f) {
    std::vector<Eigen::Index> members[2];
    for (Eigen::Index i = 0; i < count; ++i)
      if (fold[i] != f) members[label[i]].push_back(i);
    const double total = static_cast<double>(members[0].size() + members[1].size());
    if (members[0].size() < 2 || members[1].size() < 2) return kNan;
    ClassModel model[2] = {Fit(x, members[0], total), Fit(x, members[1], total)};
    Eigen::MatrixXd inverse[2];
    double log_det[2] = {0, 0};
    if (quadratic) {
      for (int k = 0; k < 2; ++k) {
        if (static_cast<Eigen::Index>(model[k].count) <= n) return kNan;
        const Eigen::LDLT<Eigen::MatrixXd> ldlt(model[k].covariance);
        if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) return kNan;
        inverse[k] = ldlt.solve(Eigen::MatrixXd::Identity(n, n));
        log_det[k] = ldlt.vectorD().array().log().sum();
      }
    } else {
      const double dof = total - 2;
      if (!(dof > static_cast<double>(n) - 1)) return kNan;
      const Eigen::MatrixXd pooled =
          ((static_cast<double>(model[0].count) - 1) * model[0].covariance +
           (static_cast<double>(model[1].count) - 1) * model[1].covariance) /
          dof;
      const Eigen::LDLT<Eigen::MatrixXd> ldlt(pooled);
      if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0)) return kNan;
      inverse[0] = inverse[1] = ldlt.solve(Eigen::MatrixXd::Identity(n, n));
    }
    for (Eigen::Index i = 0; i < count; ++i) {
      if (fold[i] != f) continue;
      double score[2];
      for (int k = 0; k < 2; ++k) {
        const Eigen::VectorXd d = x.row(i).transpose() - model[k].mean;
        score[k] = -0.5 * d.dot(inverse[k] * d) - 0.5 * log_det[k] + std::log(model[k].prior);
      }
      wrong += (score[1] > score[0] ? 1 : 0) != label[i] ? 1 : 0;
    }
  }
  return static_cast<double>(wrong) / static_cast<double>(count);
}

}  // namespace

std::vector<LandscapeFeature> LevelSetFeatures(const LandscapeSample& sample, std::uint64_t seed) {
  const Eigen::Index count = static_cast<Eigen::Index>(sample.y.size());
  const Eigen::Index n = count ? static_cast<Eigen::Index>(sample.x[0].size()) : 0;
  Eigen::MatrixXd x(count, n);
  for (Eigen::Index i = 0; i < count; ++i)
    for (Eigen::Index j = 0; j < n; ++j) x(i, j) = sample.x[i][j];
  std::vector<LandscapeFeature> out;
  for (const auto& [q, label] :
       {std::pair<double, const char*>{0.10, "10"}, {0.25, "25"}, {0.50, "50"}}) {
    double lda = kNan, qda = kNan;
    if (count >= 20) {
      const double threshold = Quantile(sample.y, q);
      std::vector<int> labels(static_cast<size_t>(count));
      for (Eigen::Index i = 0; i < count; ++i) labels[i] = sample.y[i] <= threshold ? 1 : 0;
      lda = CrossValidatedError(x, labels, false, seed);
      qda = CrossValidatedError(x, labels, true, seed);
    }
    const std::string s(label);
    out.push_back({"ela_level.mmce_lda_" + s, lda});
    out.push_back({"ela_level.mmce_qda_" + s, qda});
    out.push_back({"ela_level.lda_qda_" + s, lda / qda});
  }
  return out;
}

}  // namespace gaitopt::results
