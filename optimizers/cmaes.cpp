#include "optimizers/cmaes.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "optimizers/evolution_strategy.hpp"

namespace gaitopt::optimizers {

std::optional<objective::InputError> CmaesOptions::Validate() const {
  return ValidateFields("cmaes", CmaesFields(), *this);
}

const std::vector<OptionField<CmaesOptions>>& CmaesFields() {
  using O = CmaesOptions;
  static const std::vector<OptionField<O>> fields = {
      RealField<O>("sigma0", "initial step size (box units)", &O::sigma0, 0, 1, true),
      AutoIntField<O>("lambda", "offspring per generation (auto: 4 + floor(3 ln n))", &O::lambda, 2,
                      100000),
      ChoiceField<O>("bounds", "a sample outside the box: mirror (reflect) or clamp (project)",
                     &O::bounds, BoxHandlings()),
      BoolField<O>("ipop", "double lambda at each restart (IPOP)", &O::ipop),
      RealField<O>("tolx", "restart when the step size falls below this", &O::tolx, 0, 1, true,
                   true),
  };
  return fields;
}

CmaesConstants ComputeCmaesConstants(int n, std::optional<int> lambda_override) {
  CmaesConstants c;
  const double dn = n;
  c.lambda = lambda_override ? *lambda_override : DefaultPopulation(n);
  c.mu = c.lambda / 2;
  // Hansen tutorial (49): w_i proportional to ln((lambda+1)/2) - ln i, normalized to sum 1.
  for (int i = 1; i <= c.mu; ++i) c.weights.push_back(std::log((c.lambda + 1) / 2.0) - std::log(i));
  const double sum = std::accumulate(c.weights.begin(), c.weights.end(), 0.0);
  double sum_sq = 0;
  for (auto& w : c.weights) {
    w /= sum;
    sum_sq += w * w;
  }
  c.mu_eff = 1.0 / sum_sq;
  // Tutorial (55)-(58).
  c.c_sigma = (c.mu_eff + 2) / (dn + c.mu_eff + 5);
  c.d_sigma = 1 + 2 * std::max(0.0, std::sqrt((c.mu_eff - 1) / (dn + 1)) - 1) + c.c_sigma;
  c.c_c = (4 + c.mu_eff / dn) / (dn + 4 + 2 * c.mu_eff / dn);
  c.c_1 = 2 / ((dn + 1.3) * (dn + 1.3) + c.mu_eff);
  c.c_mu =
      std::min(1 - c.c_1, 2 * (c.mu_eff - 2 + 1 / c.mu_eff) / ((dn + 2) * (dn + 2) + c.mu_eff));
  c.chi_n = std::sqrt(dn) * (1 - 1 / (4 * dn) + 1 / (21 * dn * dn));
  return c;
}

std::pair<Termination, std::string> Cmaes::DoRun(objective::BudgetedProblem& problem,
                                                 const RunContext& context) const {
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  std::mt19937_64 rng(context.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = problem.Dimension();
  std::optional<int> lambda_setting = options_.lambda;
  std::vector<double> start = context.x0 ? *context.x0 : problem.Inner().Centre();

  for (int restart = 0; problem.Remaining() > 0; ++restart) {
    const CmaesConstants k = ComputeCmaesConstants(n, lambda_setting);
    VectorXd mean = Eigen::Map<const VectorXd>(start.data(), n);
    double sigma = options_.sigma0;
    MatrixXd C = MatrixXd::Identity(n, n), B = MatrixXd::Identity(n, n);
    VectorXd D = VectorXd::Ones(n), p_sigma = VectorXd::Zero(n), p_c = VectorXd::Zero(n);
    Eigen::SelfAdjointEigenSolver<MatrixXd> eigen;

    for (long generation = 0; problem.Remaining() > 0; ++generation) {
      // Sample lambda offspring: y = B D z, x = m + sigma y, then mirror x into the box.
      std::vector<VectorXd> ys(k.lambda);
      std::vector<std::vector<double>> xs(k.lambda, std::vector<double>(n));
      for (int i = 0; i < k.lambda; ++i) {
        VectorXd z(n);
        for (int d = 0; d < n; ++d) z[d] = normal(rng);
        const VectorXd x = mean + sigma * (B * D.asDiagonal() * z);
        xs[i] = IntoBox(std::vector<double>(x.data(), x.data() + n), options_.bounds);
        ys[i] = options_.bounds == "clamp"
                    ? VectorXd((x - mean) / sigma)
                    : VectorXd((Eigen::Map<const VectorXd>(xs[i].data(), n) - mean) / sigma);
      }
      const auto evaluated = problem.EvaluateBatch(xs);
      if (static_cast<int>(evaluated.size()) < k.lambda) break;  // budget met exactly
      const std::vector<int> order = RankByCost(problem, evaluated);

      // Recombination (tutorial 41-42).
      VectorXd y_w = VectorXd::Zero(n);
      for (int i = 0; i < k.mu; ++i) y_w += k.weights[i] * ys[order[i]];
      mean += sigma * y_w;

      // Step-size path (43) with C^{-1/2} = B D^{-1} B^T, and h_sigma.
      const VectorXd c_inv_sqrt_y = B * (B.transpose() * y_w).cwiseQuotient(D);
      p_sigma = (1 - k.c_sigma) * p_sigma +
                std::sqrt(k.c_sigma * (2 - k.c_sigma) * k.mu_eff) * c_inv_sqrt_y;
      const double ps_norm = p_sigma.norm();
      const double h_sigma_threshold =
          (1.4 + 2 / (n + 1.0)) * k.chi_n *
          std::sqrt(1 - std::pow(1 - k.c_sigma, 2.0 * static_cast<double>(generation + 1)));
      const double h_sigma = ps_norm < h_sigma_threshold ? 1.0 : 0.0;

      // Covariance path (45) and rank-one + rank-mu update (47).
      p_c = (1 - k.c_c) * p_c + h_sigma * std::sqrt(k.c_c * (2 - k.c_c) * k.mu_eff) * y_w;
      MatrixXd rank_mu = MatrixXd::Zero(n, n);
      for (int i = 0; i < k.mu; ++i)
        rank_mu += k.weights[i] * ys[order[i]] * ys[order[i]].transpose();
      const double delta_h = (1 - h_sigma) * k.c_c * (2 - k.c_c);
      C = (1 + k.c_1 * delta_h - k.c_1 - k.c_mu) * C + k.c_1 * p_c * p_c.transpose() +
          k.c_mu * rank_mu;

      // Step size (44).
      sigma *= std::exp((k.c_sigma / k.d_sigma) * (ps_norm / k.chi_n - 1));

      // Decompose C = B D^2 B^T.
      C = C.triangularView<Eigen::Upper>();
      C = C.selfadjointView<Eigen::Upper>();
      eigen.compute(C);
      if (eigen.info() != Eigen::Success || eigen.eigenvalues().minCoeff() <= 0) break;
      B = eigen.eigenvectors();
      D = eigen.eigenvalues().cwiseSqrt();

      // Stop criteria: restart when the search has collapsed or degenerated.
      const double max_std = sigma * C.diagonal().cwiseSqrt().maxCoeff();
      const double condition = D.maxCoeff() / D.minCoeff();
      if (max_std < options_.tolx || condition > 1e7 || !std::isfinite(sigma)) break;
    }
    // Restart from a uniform random point, IPOP doubling lambda.
    if (options_.ipop) lambda_setting = 2 * ComputeCmaesConstants(n, lambda_setting).lambda;
    for (auto& v : start) v = unit(rng);
  }
  return {Termination::kBudgetExhausted, ""};
}

}  // namespace gaitopt::optimizers
