#include "optimizers/xnes.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "optimizers/evolution_strategy.hpp"

namespace gaitopt::optimizers {

std::optional<objective::InputError> XnesOptions::Validate() const {
  return ValidateFields("xnes", XnesFields(), *this);
}

const std::vector<OptionField<XnesOptions>>& XnesFields() {
  using O = XnesOptions;
  static const std::vector<OptionField<O>> fields = [] {
    auto f = NesFields<O>("initial step size (box units)",
                          "learning rate of sigma (auto: 3(3 + ln n)/(5 n sqrt n))");
    // eta_b after eta_sigma.
    f.insert(f.begin() + 4,
             AutoRealField<O>("eta_b", "learning rate of the shape B (auto: as eta_sigma)",
                              &O::eta_b, 0, 1, true));
    f.insert(f.end() - 1,
             AutoRealField<O>("sigma_final",
                              "step size at the budget's end, reached geometrically from sigma0 "
                              "(auto: no annealing)",
                              &O::sigma_final, 0, 1, true));
    return f;
  }();
  return fields;
}

XnesRates ComputeXnesRates(int n, const XnesOptions& options) {
  const double dn = n;
  const double rate = 3 * (3 + std::log(dn)) / (5 * dn * std::sqrt(dn));
  return {options.population.value_or(DefaultPopulation(n)), options.eta_mu.value_or(1.0),
          options.eta_sigma.value_or(rate), options.eta_b.value_or(rate)};
}

namespace {

// expm of a symmetric matrix through its eigendecomposition.
Eigen::MatrixXd SymmetricExp(const Eigen::MatrixXd& m) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(m);
  return eigen.eigenvectors() * eigen.eigenvalues().array().exp().matrix().asDiagonal() *
         eigen.eigenvectors().transpose();
}

}  // namespace

std::pair<Termination, std::string> Xnes::DoRun(objective::BudgetedProblem& problem,
                                                const RunContext& context) const {
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  std::mt19937_64 rng(context.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = problem.Dimension();
  const XnesRates rates = ComputeXnesRates(n, options_);
  const int lambda = rates.population;
  const std::vector<double> utilities = NesUtilities(lambda, options_.negative_weights);
  std::vector<double> start = context.x0 ? *context.x0 : problem.Inner().Centre();

  while (problem.Remaining() > 0) {
    VectorXd mu = Eigen::Map<const VectorXd>(start.data(), n);
    double sigma = options_.sigma0;
    MatrixXd B = MatrixXd::Identity(n, n);

    while (problem.Remaining() > 0) {
      const double spent = static_cast<double>(problem.Budget() - problem.Remaining()) /
                           static_cast<double>(problem.Budget());
      const double scale =
          options_.sigma_final ? std::pow(*options_.sigma_final / options_.sigma0, spent) : 1.0;
      const double step = sigma * scale;
      const auto z0 = StandardNormalSamples(rng, lambda, n, options_.mirrored);
      std::vector<std::vector<double>> xs(lambda, std::vector<double>(n));
      std::vector<VectorXd> z(lambda);
      for (int k = 0; k < lambda; ++k) {
        z[k] = Eigen::Map<const VectorXd>(z0[k].data(), n);
        const VectorXd x = mu + step * (B * z[k]);
        xs[k] = IntoBox(std::vector<double>(x.data(), x.data() + n), options_.bounds);
      }
      const auto evaluated = problem.EvaluateBatch(xs);
      if (static_cast<int>(evaluated.size()) < lambda) break;  // budget met exactly
      const std::vector<int> order = RankByCost(problem, evaluated);

      VectorXd g_delta = VectorXd::Zero(n);
      MatrixXd g_m = MatrixXd::Zero(n, n);
      double utility_sum = 0;
      for (int r = 0; r < lambda; ++r) {
        const VectorXd& zk = z[order[r]];
        g_delta += utilities[r] * zk;
        g_m.noalias() += utilities[r] * zk * zk.transpose();
        utility_sum += utilities[r];
      }
      g_m -= utility_sum * MatrixXd::Identity(n, n);
      const double g_sigma = g_m.trace() / n;
      const MatrixXd g_b = g_m - g_sigma * MatrixXd::Identity(n, n);

      mu += rates.eta_mu * step * (B * g_delta);
      sigma *= std::exp(rates.eta_sigma / 2 * g_sigma);
      B = B * SymmetricExp(rates.eta_b / 2 * g_b);

      const double max_std = sigma * B.rowwise().norm().maxCoeff();
      if (!std::isfinite(sigma) || !B.allFinite() || max_std < options_.tolx) break;
    }
    for (auto& v : start) v = unit(rng);
  }
  return {Termination::kBudgetExhausted, ""};
}

}  // namespace gaitopt::optimizers
