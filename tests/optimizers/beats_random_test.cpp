// Every registered optimizer against uniform random search on 10-D test functions, at 1,000
// evaluations (median best of seeds 1-5): a budget at which any working optimizer should win.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "objective/test_functions.hpp"
#include "optimizers/registry.hpp"

namespace gaitopt::optimizers {
namespace {

constexpr long kBudget = 1000;

double MedianBest(const std::string& name, objective::TestFunction f) {
  const objective::TestProblem problem(f, 10);
  std::vector<double> best;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    objective::BudgetedProblem budgeted(problem, kBudget);
    best.push_back(MakeOptimizer(name, {})->Run(budgeted, {seed, std::nullopt}).best.value);
  }
  std::sort(best.begin(), best.end());
  return best[2];
}

// Optimizers that do not beat random search here, with the reason (measured, not guessed).
const std::map<std::string, std::string>& KnownLosers(objective::TestFunction f) {
  static const std::map<std::string, std::string> sphere = {
      {"pagmo.xnes",
       "pagmo's xNES with its defaults (sigma0 auto = half the box width): median 3.75 against "
       "random's 2.71; seed 1 gives 3.43, the same with force_bounds=true, 3.33 with population "
       "20, and 0.035 with sigma0 = 0.1, so its default initial width is what fails here"},
  };
  static const std::map<std::string, std::string> none;
  return f == objective::TestFunction::kSphere ? sphere : none;
}

struct Case {
  std::string optimizer;
  objective::TestFunction function;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.optimizer << " on " << objective::TestFunctionName(c.function);
}

class EveryOptimizerAgainstRandom : public ::testing::TestWithParam<Case> {};

TEST_P(EveryOptimizerAgainstRandom, BeatsRandomSearchAtAThousandEvaluationsIn10D) {
  const Case c = GetParam();
  const double random = MedianBest("random", c.function);
  const double value = MedianBest(c.optimizer, c.function);
  const auto& losers = KnownLosers(c.function);
  const auto loser = losers.find(c.optimizer);
  if (loser != losers.end()) {
    // Still asserted, the other way round, so that a fix shows up here.
    EXPECT_GE(value, random) << c.optimizer << " now beats random: drop it from KnownLosers";
    GTEST_SKIP() << c.optimizer << " does not beat random search: " << loser->second;
  }
  EXPECT_LT(value, random) << c.optimizer << " on " << objective::TestFunctionName(c.function);
}

std::vector<Case> Cases() {
  std::vector<Case> cases;
  for (auto f : {objective::TestFunction::kSphere, objective::TestFunction::kEllipsoid}) {
    for (const auto& entry : Registry())
      if (entry.name != "random" && MakeOptimizer(entry.name, {})->HandlesObjectives(1))
        cases.push_back({entry.name, f});
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryOptimizerAgainstRandom, ::testing::ValuesIn(Cases()),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           std::string s =
                               std::string(objective::TestFunctionName(param_info.param.function)) +
                               "_" + param_info.param.optimizer;
                           std::replace(s.begin(), s.end(), '.', '_');
                           return s;
                         });

}  // namespace
}  // namespace gaitopt::optimizers
