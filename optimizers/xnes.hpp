// Exponential natural evolution strategies (xNES), Glasmachers et al., GECCO 2010; defaults of
// Wierstra et al., "Natural Evolution Strategies", JMLR 15 (2014), Table 1.
#pragma once

#include "objective/input_error.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

struct XnesOptions {
  // Initial step size sigma, in units of the [0,1] box, (0, 1].
  double sigma0 = 0.3;
  // Samples per generation; auto: 4 + floor(3 ln n) (16 at n = 65).
  std::optional<int> population;
  // Learning rate of the mean; auto: 1.
  std::optional<double> eta_mu;
  // Learning rates of the step size and of the shape B; auto: 3 (3 + ln n) / (5 n sqrt(n))
  // (0.0082 at n = 65).
  std::optional<double> eta_sigma;
  std::optional<double> eta_b;
  // How a sample outside [0,1]^n is evaluated: "mirror" or "clamp" (BoxHandlings()). clamp by
  // default: on the gait at 1,000 evaluations it is worth +0.14 in median fitness to xnes
  // (docs: findings-optimizer-field.md, "Why the leader leads"), whose best gaits lie on the bounds
  // in most coordinates.
  std::string bounds = "clamp";
  // Mirrored sampling (z, -z pairs); on by default (the same table: +0.01 to +0.04).
  bool mirrored = true;
  // NES utilities shifted by -1/lambda so that they sum to zero (the paper's); false: the
  // positive weights only.
  bool negative_weights = true;
  // Budget-aware annealing: the sampled step size is sigma * (sigma_final / sigma0)^(t / T) for
  // a run that has spent t of its T evaluations (on top of sigma's own adaptation); unset: none.
  // On the gait at 1,000 evaluations 0.1 and 0.05 lose 0.02 and 0.06 in median
  // (findings-optimizer-field.md).
  std::optional<double> sigma_final;
  // Restart from a uniform random point when sigma * max row norm of B falls below this.
  double tolx = 1e-11;

  std::optional<objective::InputError> Validate() const;
};

const std::vector<OptionField<XnesOptions>>& XnesFields();

// The learning rates xNES uses at dimension n (options' values where set).
struct XnesRates {
  int population = 0;
  double eta_mu = 0, eta_sigma = 0, eta_b = 0;
};
XnesRates ComputeXnesRates(int n, const XnesOptions& options);

// The search distribution is N(mu, sigma^2 B B^T) with det B = 1 on R^n; a sample x is evaluated
// at T(x), its image in the box (`bounds`: mirror or clamp). Per generation: z_k ~ N(0, I),
// x_k = mu + sigma B z_k; with utilities u_k by rank, G_delta = sum u_k z_k,
// G_M = sum u_k (z_k z_k^T - I), G_sigma = tr(G_M)/n, G_B = G_M - G_sigma I;
// mu += eta_mu sigma B G_delta, sigma *= exp(eta_sigma/2 G_sigma), B *= expm(eta_b/2 G_B).
// x0: the problem's centre (the manual gait) or a chain's start; restarts from a uniform
// random point. Each generation is one parallel batch; the last one is truncated.
class Xnes : public Optimizer {
 public:
  explicit Xnes(XnesOptions options) : options_(CheckedOptions(options)) {}
  std::string Name() const override { return "xnes"; }
  OptionValues Options() const override { return FieldValues("xnes", XnesFields(), options_); }
  std::optional<long> InitialSampleSize(int dimension, long budget) const override {
    (void)budget;
    return ComputeXnesRates(dimension, options_).population;
  }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  XnesOptions options_;
};

}  // namespace gaitopt::optimizers
