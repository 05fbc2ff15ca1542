#include "optimizers/pagmo/algorithms.hpp"

#include <algorithm>
#include <cmath>
#include <pagmo/algorithm.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <stdexcept>

#include "objective/input_error.hpp"
#include "objective/pagmo/udp.hpp"
#include "optimizers/options.hpp"
#include "optimizers/pagmo/table.hpp"

namespace gaitopt::optimizers {
namespace {

using pagmo_table::GenerationCost;
using pagmo_table::kMaxUnsigned;
using pagmo_table::PagmoOptions;
using pagmo_table::PagmoRow;

// One adapter for every row: population, seeds, budget and restarts.
class PagmoOptimizer : public Optimizer {
 public:
  PagmoOptimizer(const PagmoRow& row, PagmoOptions options)
      : row_(row), fields_(pagmo_table::Fields(row)), options_(std::move(options)) {}
  std::string Name() const override { return "pagmo." + row_.name; }
  OptionValues Options() const override { return FieldValues(Name(), fields_, options_); }
  bool HandlesObjectives(int objectives) const override {
    switch (row_.objectives) {
      case pagmo_table::RowObjectives::kOne:
        return objectives == 1;
      case pagmo_table::RowObjectives::kTwo:
        return objectives == 2;
      case pagmo_table::RowObjectives::kOneOrTwo:
        return objectives == 1 || objectives == 2;
    }
    return false;
  }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  int Population(int n) const {
    if (row_.population) return static_cast<int>(options_.Unsigned("population"));
    const auto& population = options_.Get<std::optional<unsigned>>("population");
    if (population) return static_cast<int>(*population);
    return std::max(row_.min_population, 4 + static_cast<int>(std::floor(3.0 * std::log(n))));
  }
  // The generations (or evaluations) of one evolve call when set; nullopt when auto.
  std::optional<unsigned> FixedGenerations() const {
    return options_.Get<std::optional<unsigned>>(row_.gen_key);
  }
  // Generations (or evaluations) for one evolve call over `remaining` evaluations.
  unsigned Generations(long remaining, int population) const {
    if (row_.gen_key.empty()) return 0;
    if (const auto fixed = FixedGenerations()) return *fixed;
    long per = 1;
    if (row_.cost == GenerationCost::kPopulation) per = population;
    if (row_.cost == GenerationCost::kTwicePopulation) per = 2L * population;
    return static_cast<unsigned>(std::min(kMaxUnsigned, remaining / per + 2));
  }

  const PagmoRow& row_;
  std::vector<OptionField<PagmoOptions>> fields_;
  PagmoOptions options_;
};

std::pair<Termination, std::string> PagmoOptimizer::DoRun(objective::BudgetedProblem& problem,
                                                          const RunContext& context) const {
  const pagmo::problem prob(pagmo_bridge::Udp(
      &problem, row_.native_constraints ? pagmo_bridge::ConstraintMode::kNative
                                        : pagmo_bridge::ConstraintMode::kPenalized));
  const int population = Population(problem.Dimension());
  const bool auto_gen = !row_.gen_key.empty() && !FixedGenerations();
  long restarts = 0, evolves = 0;
  for (std::uint64_t attempt = 0; problem.Remaining() > 0; ++attempt) {
    // A fresh population (the first one holds the chain's start point when given), evaluated as
    // one batch; the budget may end inside it.
    const auto pop_seed = static_cast<unsigned>(DeriveSeed(context.seed, 2 * attempt));
    const auto algo_seed = static_cast<unsigned>(DeriveSeed(context.seed, 2 * attempt + 1));
    const bool with_x0 = attempt == 0 && context.x0.has_value();
    pagmo::population pop(prob, pagmo::bfe(pagmo::member_bfe{}),
                          static_cast<pagmo::population::size_type>(population - (with_x0 ? 1 : 0)),
                          pop_seed);
    if (with_x0) pop.push_back(*context.x0);
    if (attempt > 0) ++restarts;
    pagmo::algorithm algo =
        row_.make(options_, algo_seed, Generations(problem.Remaining(), population));
    // Evolve until the budget ends (BudgetExhausted leaves evolve mid-generation). An evolve that
    // returns with budget left stopped on its own criterion (auto gen) or ran its gen: restart
    // from a fresh population in the first case, continue in the second, restart if it stalled.
    while (problem.Remaining() > 0) {
      const long before = problem.Used();
      pop = algo.evolve(pop);
      ++evolves;
      if (auto_gen || problem.Used() == before) break;
    }
  }
  return {Termination::kBudgetExhausted, "pagmo " + row_.name + ": " + std::to_string(evolves) +
                                             " evolve calls, " + std::to_string(restarts) +
                                             " restarts from a fresh population"};
}

const PagmoRow& FindRow(const std::string& name) {
  for (const auto& row : pagmo_table::Table())
    if ("pagmo." + row.name == name) return row;
  throw objective::InputError("unknown optimizer '" + name + "'");
}

}  // namespace

const std::vector<OptimizerEntry>& PagmoEntries() {
  static const std::vector<OptimizerEntry> entries = [] {
    std::vector<OptimizerEntry> out;
    for (const auto& row : pagmo_table::Table()) {
      OptimizerEntry e;
      e.name = "pagmo." + row.name;
      e.summary = row.summary + (row.native_constraints ? "; height constraint native"
                                                        : "; penalized constraint");
      if (row.objectives == pagmo_table::RowObjectives::kTwo)
        e.summary += "; two objectives (gait2), penalized objectives";
      if (row.objectives == pagmo_table::RowObjectives::kOneOrTwo)
        e.summary += "; also two objectives (gait2), penalized objectives";
      const PagmoOptions defaults = pagmo_table::Defaults(row);
      for (const auto& f : pagmo_table::Fields(row))
        e.options.push_back({f.key, f.get(defaults), f.range, f.description});
      out.push_back(std::move(e));
    }
    return out;
  }();
  return entries;
}

std::unique_ptr<Optimizer> MakePagmoOptimizer(const std::string& name,
                                              const OptionValues& settings) {
  const PagmoRow& row = FindRow(name);
  return std::make_unique<PagmoOptimizer>(
      row, ApplyFields(name, pagmo_table::Fields(row), settings, pagmo_table::Defaults(row)));
}

}  // namespace gaitopt::optimizers
