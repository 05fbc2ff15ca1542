// The paper's optimizer: GALib's steady-state GA (GASteadyStateGA) on real genes in [0,1].
#pragma once

#include "objective/input_error.hpp"
#include "optimizers/optimizer.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {

// Defaults are the paper's (section 5): population 20, 10 replaced per generation, crossover
// 0.7, mutation 0.01, random initial population.
struct SsgaOptions {
  // Population size, >= 2.
  int population = 20;
  // Fraction of the population replaced per generation (GALib pReplacement): nReplacement =
  // max(1, floor(preplacement * population)). (0, 1].
  double preplacement = 0.5;
  // Probability that a pair of parents is crossed (else the children are copies), [0, 1].
  double pcrossover = 0.7;
  // Probability that each gene of a child is mutated, [0, 1].
  double pmutation = 0.01;
  // Standard deviation of the Gaussian mutation, in units of the [0,1] gene range, (0, 1].
  // GALib's default 1.0 sends most mutations to a bound of [0,1]; 0.1 keeps them local.
  double sigma = 0.1;
  // Linear fitness scaling multiplier (GALib GALinearScaling default 1.2), [1, 10].
  double scaling_multiplier = 1.2;
  // Put the centre point (the manual gait) into the initial population.
  bool include_centre = false;

  std::optional<objective::InputError> Validate() const;
};

const std::vector<OptionField<SsgaOptions>>& SsgaFields();

// One generation: roulette-wheel selection of parents on linearly scaled fitness (computed on
// fitness shifted so the worst member is 0, so negative raw fitness is handled), uniform
// crossover with complementary children, Gaussian mutation clipped to [0,1], children that are
// unmodified copies keep their parent's score (no evaluation); the modified children are
// evaluated as one parallel batch; parents + children are truncated to the best `population`.
class Ssga : public Optimizer {
 public:
  explicit Ssga(SsgaOptions options) : options_(CheckedOptions(options)) {}
  std::string Name() const override { return "ssga"; }
  OptionValues Options() const override { return FieldValues("ssga", SsgaFields(), options_); }
  std::optional<long> InitialSampleSize(int dimension, long budget) const override {
    (void)dimension;
    (void)budget;
    return options_.population;
  }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  SsgaOptions options_;
};

// Goldberg linear scaling of non-negative raw scores: mean preserved, best = multiplier * mean,
// no scaled value below 0. Exposed for tests.
std::vector<double> LinearScaling(const std::vector<double>& raw, double multiplier);

}  // namespace gaitopt::optimizers
