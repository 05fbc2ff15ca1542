// Parameter sensitivity of a Problem: one-at-a-time profiles and Morris elementary effects.
#pragma once

#include <cstdint>
#include <vector>

#include "objective/problem.hpp"
#include "objective/thread_pool.hpp"

namespace gaitopt::results {

// One evaluated point of a one-at-a-time sweep.
struct OatPoint {
  int parameter = 0;
  double value = 0;
  objective::Evaluation evaluation;
};

// Sweeps each of `parameters` across [0,1] on `points` evenly spaced values (0 and 1 included)
// with the others fixed at `base`; evaluates the whole design in parallel on `pool`.
// Preconditions: points >= 2, base in [0,1]^n, parameters valid indices.
std::vector<OatPoint> OneAtATime(const objective::Problem& problem, const std::vector<double>& base,
                                 const std::vector<int>& parameters, int points,
                                 objective::ThreadPool& pool);

// Morris screening statistics per parameter, in units of the problem's value per unit of x.
struct MorrisEffects {
  // Mean of |EE| (mu*, Campolongo et al. 2007), mean of EE (mu), standard deviation of EE.
  std::vector<double> mu_star, mu, sigma;
  // Evaluations used: trajectories * (n + 1).
  long evaluations = 0;
};

// Morris (1991) trajectories on a `levels`-level grid over the box [base - radius, base + radius]
// clipped to [0,1] (radius 0.5 around the centre is the whole box), step Delta = levels /
// (2 (levels - 1)) of the box width, factors moved one at a time in a random order, each up or
// down so as to stay in the box. The value of a point is `value`, or `penalized` when that is
// not finite. Seeded, evaluated in parallel; the result does not depend on the thread count.
// Preconditions: trajectories >= 1, levels >= 2 and even, radius in (0, 0.5].
MorrisEffects Morris(const objective::Problem& problem, const std::vector<double>& base,
                     double radius, int trajectories, int levels, std::uint64_t seed,
                     objective::ThreadPool& pool);

}  // namespace gaitopt::results
