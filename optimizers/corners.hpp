// The corner search: a (1+lambda) evolutionary algorithm on the corners of the box, then
// clamped Gaussian refinement. A baseline built for what the gait's landscape shows (the best
// gaits sit on the bounds in most coordinates: docs/findings-landscape.md), not a method of the
// literature: its first phase is the (1+lambda) EA with standard bit mutation on {0,1}^n
// (Droste, Jansen & Wegener, TCS 276 (2002) for the (1+1) EA), its second a (1+lambda)
// evolution strategy with a fixed step.
#pragma once

#include "objective/input_error.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

struct CornersOptions {
  // Random corners evaluated first (one batch); the best is the first parent, >= 1.
  int starts = 16;
  // Offspring per generation (one batch), >= 1.
  int lambda = 8;
  // Probability that a coordinate of the parent flips (0 <-> 1) in an offspring; auto: 1/n. An
  // offspring that would flip none flips one coordinate drawn uniformly.
  std::optional<double> flip_rate;
  // Share of the budget after which offspring are Gaussian steps instead of flips, (0, 1]; 1:
  // never.
  double refine_after = 0.6;
  // Standard deviation of a refinement step per coordinate (box units), the point clamped onto
  // [0,1]^n, (0, 1].
  double sigma = 0.1;

  std::optional<objective::InputError> Validate() const;
};

const std::vector<OptionField<CornersOptions>>& CornersFields();

// Starts from the best of `starts` uniformly drawn corners (or a chain's x0, rounded to the
// nearest corner); each generation makes lambda offspring of the parent and keeps the best
// offspring when its cost (the penalized value, sense folded in) is no worse than the parent's
// (plus selection, neutral moves accepted). Up to refine_after of the budget an offspring flips
// coordinates; after it, it adds N(0, sigma^2) to each and is clamped onto the box.
class Corners : public Optimizer {
 public:
  explicit Corners(CornersOptions options) : options_(CheckedOptions(options)) {}
  std::string Name() const override { return "corners"; }
  OptionValues Options() const override {
    return FieldValues("corners", CornersFields(), options_);
  }
  std::optional<long> InitialSampleSize(int dimension, long budget) const override {
    (void)dimension;
    (void)budget;
    return options_.starts;
  }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  CornersOptions options_;
};

}  // namespace gaitopt::optimizers
