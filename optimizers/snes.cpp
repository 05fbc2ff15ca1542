#include "optimizers/snes.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "optimizers/evolution_strategy.hpp"

namespace gaitopt::optimizers {

std::optional<objective::InputError> SnesOptions::Validate() const {
  return ValidateFields("snes", SnesFields(), *this);
}

const std::vector<OptionField<SnesOptions>>& SnesFields() {
  static const std::vector<OptionField<SnesOptions>> fields =
      NesFields<SnesOptions>("initial step size of each coordinate (box units)",
                             "learning rate of the step sizes (auto: (3 + ln n)/(5 sqrt n))");
  return fields;
}

SnesRates ComputeSnesRates(int n, const SnesOptions& options) {
  const double dn = n;
  return {options.population.value_or(DefaultPopulation(n)), options.eta_mu.value_or(1.0),
          options.eta_sigma.value_or((3 + std::log(dn)) / (5 * std::sqrt(dn)))};
}

std::pair<Termination, std::string> Snes::DoRun(objective::BudgetedProblem& problem,
                                                const RunContext& context) const {
  std::mt19937_64 rng(context.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int n = problem.Dimension();
  const SnesRates rates = ComputeSnesRates(n, options_);
  const int lambda = rates.population;
  const std::vector<double> utilities = NesUtilities(lambda, options_.negative_weights);
  std::vector<double> mu = context.x0 ? *context.x0 : problem.Inner().Centre();

  while (problem.Remaining() > 0) {
    std::vector<double> sigma(n, options_.sigma0);
    while (problem.Remaining() > 0) {
      const auto z = StandardNormalSamples(rng, lambda, n, options_.mirrored);
      std::vector<std::vector<double>> xs(lambda, std::vector<double>(n));
      for (int k = 0; k < lambda; ++k) {
        for (int d = 0; d < n; ++d) xs[k][d] = mu[d] + sigma[d] * z[k][d];
        xs[k] = IntoBox(xs[k], options_.bounds);
      }
      const auto evaluated = problem.EvaluateBatch(xs);
      if (static_cast<int>(evaluated.size()) < lambda) break;  // budget met exactly
      const std::vector<int> order = RankByCost(problem, evaluated);

      for (int d = 0; d < n; ++d) {
        double g_mu = 0, g_sigma = 0;
        for (int r = 0; r < lambda; ++r) {
          const double zk = z[order[r]][d];
          g_mu += utilities[r] * zk;
          g_sigma += utilities[r] * (zk * zk - 1);
        }
        mu[d] += rates.eta_mu * sigma[d] * g_mu;
        sigma[d] *= std::exp(rates.eta_sigma / 2 * g_sigma);
      }
      const double max_sigma = *std::max_element(sigma.begin(), sigma.end());
      if (!std::isfinite(max_sigma) || max_sigma < options_.tolx) break;
    }
    for (auto& v : mu) v = unit(rng);
  }
  return {Termination::kBudgetExhausted, ""};
}

}  // namespace gaitopt::optimizers
