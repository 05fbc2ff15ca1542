#include "optimizers/evolution_strategy.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace gaitopt::optimizers {

double MirrorIntoUnit(double v) {
  double t = std::fmod(v, 2.0);
  if (t < 0) t += 2.0;
  return t > 1.0 ? 2.0 - t : t;
}

std::vector<double> IntoBox(const std::vector<double>& x, const std::string& bounds) {
  std::vector<double> out(x.size());
  const bool clamp = bounds == "clamp";
  for (size_t d = 0; d < x.size(); ++d)
    out[d] = clamp ? std::clamp(x[d], 0.0, 1.0) : MirrorIntoUnit(x[d]);
  return out;
}

int DefaultPopulation(int n) { return 4 + static_cast<int>(std::floor(3 * std::log(double(n)))); }

std::vector<int> RankByCost(const objective::BudgetedProblem& problem,
                            const std::vector<objective::Evaluation>& evaluated) {
  std::vector<int> order(evaluated.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return problem.Cost(evaluated[a]) < problem.Cost(evaluated[b]);
  });
  return order;
}

std::vector<double> NesUtilities(int lambda, bool negative) {
  std::vector<double> u(lambda);
  const double top = std::log(lambda / 2.0 + 1);
  for (int k = 1; k <= lambda; ++k) u[k - 1] = std::max(0.0, top - std::log(double(k)));
  const double sum = std::accumulate(u.begin(), u.end(), 0.0);
  for (auto& v : u) v = v / sum - (negative ? 1.0 / lambda : 0.0);
  return u;
}

std::vector<std::vector<double>> StandardNormalSamples(std::mt19937_64& rng, int lambda, int n,
                                                       bool mirrored) {
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<std::vector<double>> z(lambda, std::vector<double>(n));
  for (int i = 0; i < lambda; ++i) {
    if (mirrored && i % 2 == 1) {
      for (int d = 0; d < n; ++d) z[i][d] = -z[i - 1][d];
    } else {
      for (auto& v : z[i]) v = normal(rng);
    }
  }
  return z;
}

}  // namespace gaitopt::optimizers
