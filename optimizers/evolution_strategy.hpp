// Pieces shared by the evolution strategies (cmaes, xnes, snes): the box, ranks, utilities.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "objective/budgeted_problem.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

// Periodic reflection into [0,1]: ... 1 -> 0 -> 1 ... (a mirror at each bound), as pycma's
// BoundTransform outside its identity zone.
double MirrorIntoUnit(double v);

// How an ES maps a sample x outside [0,1]^n to the point T(x) it evaluates (the `bounds`
// option): "mirror", periodic reflection (MirrorIntoUnit); "clamp", projection onto the box
// (each coordinate clipped), so a coordinate whose mean lies beyond a bound is evaluated at that
// bound. xnes and snes (and cmaes with clamp) update with the sample as drawn: they optimize
// f(T(x)) over all of R^n, as pycma's BoundTransform does. cmaes with mirror updates with the
// reflected point instead (its behaviour since gaitopt 0.1).
inline const std::vector<std::string>& BoxHandlings() {
  static const std::vector<std::string> names = {"mirror", "clamp"};
  return names;
}

// The point evaluated for sample x under `bounds` ("mirror" or "clamp").
std::vector<double> IntoBox(const std::vector<double>& x, const std::string& bounds);

// The population size of Hansen's CMA-ES and of xNES/SNES (Wierstra et al. 2014, Table 1):
// 4 + floor(3 ln n).
int DefaultPopulation(int n);

// Indices of `evaluated` from best to worst by the problem's cost (a stable sort: ties keep
// sampling order, so a run is reproducible).
std::vector<int> RankByCost(const objective::BudgetedProblem& problem,
                            const std::vector<objective::Evaluation>& evaluated);

// The fitness shaping of NES (Wierstra et al., JMLR 15, 2014, eq. (7)): for rank k = 1..lambda,
// u_k = max(0, ln(lambda/2 + 1) - ln k) / sum_j max(0, ln(lambda/2 + 1) - ln j) - 1/lambda.
// They sum to zero, so the worst samples get the negative weight -1/lambda (they push the
// mean and the shape away from themselves, like active CMA-ES's negative weights). With
// `negative` false the -1/lambda is left out (weights >= 0 summing to 1, CMA-ES-like).
std::vector<double> NesUtilities(int lambda, bool negative = true);

// lambda standard normal vectors of dimension n; with `mirrored`, every second one is the
// negation of the one before it (mirrored sampling, Brockhoff et al., PPSN 2010), which cancels
// the sampling noise of the mean's update to first order.
std::vector<std::vector<double>> StandardNormalSamples(std::mt19937_64& rng, int lambda, int n,
                                                       bool mirrored);

// The options xnes and snes share, in `gaitopt list` order (sigma0, population, eta_mu,
// eta_sigma, bounds, mirrored, negative_weights, tolx), for an options struct O with those
// members; each states what its sigma0 and eta_sigma mean.
template <typename O>
std::vector<OptionField<O>> NesFields(const std::string& sigma0_meaning,
                                      const std::string& eta_sigma_meaning) {
  return {
      RealField<O>("sigma0", sigma0_meaning, &O::sigma0, 0, 1, true),
      AutoIntField<O>("population", "samples per generation (auto: 4 + floor(3 ln n))",
                      &O::population, 2, 100000),
      AutoRealField<O>("eta_mu", "learning rate of the mean (auto: 1)", &O::eta_mu, 0, 1, true),
      AutoRealField<O>("eta_sigma", eta_sigma_meaning, &O::eta_sigma, 0, 1, true),
      ChoiceField<O>("bounds", "a sample outside the box: mirror (reflect) or clamp (project)",
                     &O::bounds, BoxHandlings()),
      BoolField<O>("mirrored", "mirrored sampling (z, -z pairs)", &O::mirrored),
      BoolField<O>("negative_weights", "utilities sum to zero (worst samples weigh -1/lambda)",
                   &O::negative_weights),
      RealField<O>("tolx", "restart when the step size falls below this", &O::tolx, 0, 1, true,
                   true),
  };
}

}  // namespace gaitopt::optimizers
