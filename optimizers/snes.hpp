// Separable natural evolution strategies (SNES), Schaul, Glasmachers & Schmidhuber, "High
// dimensions and heavy tails for natural evolution strategies", GECCO 2011; defaults of
// Wierstra et al., JMLR 15 (2014), Table 1.
#pragma once

#include "objective/input_error.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

struct SnesOptions {
  // Initial step size of every coordinate, in units of the [0,1] box, (0, 1].
  double sigma0 = 0.3;
  // Samples per generation; auto: 4 + floor(3 ln n) (16 at n = 65).
  std::optional<int> population;
  // Learning rate of the mean; auto: 1.
  std::optional<double> eta_mu;
  // Learning rate of the per-coordinate step sizes; auto: (3 + ln n) / (5 sqrt n) (0.18 at
  // n = 65: a diagonal is learnt about n times faster than xNES's full shape).
  std::optional<double> eta_sigma;
  // How a sample outside [0,1]^n is evaluated: "mirror" or "clamp" (BoxHandlings()). clamp by
  // default: on the gait at 1,000 evaluations it is worth +0.14 in median fitness to xnes
  // (docs: findings-optimizer-field.md, "Why the leader leads"), whose best gaits lie on the bounds
  // in most coordinates.
  std::string bounds = "clamp";
  // Mirrored sampling (z, -z pairs); on by default (the same table: +0.01 to +0.04).
  bool mirrored = true;
  // NES utilities shifted by -1/lambda so that they sum to zero (the paper's).
  bool negative_weights = true;
  // Restart from a uniform random point when the largest step size falls below this.
  double tolx = 1e-11;

  std::optional<objective::InputError> Validate() const;
};

const std::vector<OptionField<SnesOptions>>& SnesFields();

struct SnesRates {
  int population = 0;
  double eta_mu = 0, eta_sigma = 0;
};
SnesRates ComputeSnesRates(int n, const SnesOptions& options);

// The search distribution is N(mu, diag(sigma)^2) on R^n; a sample x is evaluated at T(x), its
// image in the box (`bounds`: mirror or clamp). Per generation: z_k ~ N(0, I),
// x_k = mu + sigma .* z_k; with utilities u_k by rank, mu += eta_mu sigma .* sum u_k z_k and
// sigma_i *= exp(eta_sigma/2 sum u_k (z_ki^2 - 1)). O(n) per sample: no matrix at all.
// x0: the problem's centre (the manual gait) or a chain's start; restarts from a uniform
// random point. Each generation is one parallel batch; the last one is truncated.
class Snes : public Optimizer {
 public:
  explicit Snes(SnesOptions options) : options_(CheckedOptions(options)) {}
  std::string Name() const override { return "snes"; }
  OptionValues Options() const override { return FieldValues("snes", SnesFields(), options_); }
  std::optional<long> InitialSampleSize(int dimension, long budget) const override {
    (void)budget;
    return ComputeSnesRates(dimension, options_).population;
  }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  SnesOptions options_;
};

}  // namespace gaitopt::optimizers
