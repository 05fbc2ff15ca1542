// CMA-ES with Hansen's tutorial defaults, optional IPOP restarts, on the box [0,1]^n.
#pragma once

#include "objective/input_error.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

struct CmaesOptions {
  // Initial step size, in units of the [0,1] box, (0, 1].
  double sigma0 = 0.3;
  // Offspring per generation; auto: 4 + floor(3 ln n).
  std::optional<int> lambda;
  // Restart with a doubled population whenever a stop criterion fires (IPOP-CMA-ES); when
  // false, restarts keep lambda.
  bool ipop = false;
  // How a sample outside [0,1]^n is evaluated: "mirror" or "clamp" (BoxHandlings()).
  std::string bounds = "mirror";
  // Stop criterion (then restart): sigma * max(sqrt(diag C)) below this, (0, 1).
  double tolx = 1e-11;

  // The first option out of its range, in words, or nullopt.
  std::optional<objective::InputError> Validate() const;
};

const std::vector<OptionField<CmaesOptions>>& CmaesFields();

// The strategy constants of Hansen's tutorial (as in libcmaes / pagmo) for dimension n.
struct CmaesConstants {
  int lambda = 0, mu = 0;
  std::vector<double> weights;
  double mu_eff = 0, c_sigma = 0, d_sigma = 0, c_c = 0, c_1 = 0, c_mu = 0, chi_n = 0;
};
// lambda_override: nullopt for the default 4 + floor(3 ln n).
CmaesConstants ComputeCmaesConstants(int n, std::optional<int> lambda_override = std::nullopt);

// Samples are mirrored into [0,1] (periodic reflection, like pycma's BoundTransform outside its
// identity zone) and the mirrored points are used in the update. x0: the problem's centre (the
// manual gait) or a chain's start point; restarts start from a uniform random point. Each
// generation is one parallel batch; the last one is truncated so the budget is met exactly.
class Cmaes : public Optimizer {
 public:
  explicit Cmaes(CmaesOptions options) : options_(CheckedOptions(options)) {}
  std::string Name() const override { return "cmaes"; }
  OptionValues Options() const override { return FieldValues("cmaes", CmaesFields(), options_); }
  // The first generation (lambda offspring): a budget within it never updates the mean.
  std::optional<long> InitialSampleSize(int dimension, long budget) const override {
    (void)budget;
    return ComputeCmaesConstants(dimension, options_.lambda).lambda;
  }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  CmaesOptions options_;
};

}  // namespace gaitopt::optimizers
