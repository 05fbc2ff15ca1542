// The fairness contract for every registered optimizer: exact budget, reproducible, seeded.
#include <gtest/gtest.h>

#include "objective/test_functions.hpp"
#include "optimizers/registry.hpp"
#include "results/run_files.hpp"

namespace gaitopt::optimizers {
namespace {

struct Traced {
  std::string csv;
  RunResult result;
};

Traced RunTraced(const std::string& name, std::uint64_t seed, long budget, int threads) {
  const objective::TestProblem problem(objective::TestFunction::kRastrigin, 6);
  results::TraceRecorder trace(problem);
  objective::ThreadPool pool(threads);
  objective::BudgetedProblem budgeted(problem, budget, &pool, &trace);
  Traced t;
  t.result = MakeOptimizer(name, {})->Run(budgeted, {seed, std::nullopt});
  t.csv = trace.Csv();
  return t;
}

class EveryOptimizer : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryOptimizer, UsesExactlyTheBudget) {
  const Traced t = RunTraced(GetParam(), 1, 777, 1);
  EXPECT_EQ(t.result.evaluations, 777);
  EXPECT_EQ(std::count(t.csv.begin(), t.csv.end(), '\n'), 778);  // header + 777 rows
  EXPECT_EQ(t.result.termination, Termination::kBudgetExhausted);
}

TEST_P(EveryOptimizer, SameSeedReproducesTheRunBitForBitOnAnyThreadCount) {
  const Traced a = RunTraced(GetParam(), 7, 300, 1);
  const Traced b = RunTraced(GetParam(), 7, 300, 2);
  EXPECT_EQ(a.csv, b.csv);
  EXPECT_EQ(a.result.best_x, b.result.best_x);
}

// Algorithms the seed cannot change within 777 evaluations of this problem, and why.
const char* WhySeedFree(const std::string& name) {
  if (name == "nlopt.GN_DIRECT" || name == "nlopt.GN_DIRECT_L" ||
      name == "nlopt.GN_DIRECT_NOSCAL" || name == "nlopt.GN_DIRECT_L_NOSCAL" ||
      name == "nlopt.GN_ORIG_DIRECT" || name == "nlopt.GN_ORIG_DIRECT_L") {
    return "DIRECT divides the box by a fixed rule and never returns before the budget ends";
  }
  if (name == "nlopt.GN_DIRECT_L_RAND_NOSCAL") {
    return "its randomized tie-breaking meets no tie here (traces equal up to 3,000 evaluations)";
  }
  if (name == "nlopt.GN_MLSL_LDS") {
    return "Sobol starts and COBYLA local searches are both deterministic";
  }
  return nullptr;
}

// 777 evaluations: local NLopt algorithms start from the centre, so the seed shows from their
// first restart on (Nelder-Mead's comes at evaluation 310 here).
TEST_P(EveryOptimizer, AnotherSeedGivesAnotherRun) {
  const bool differ = RunTraced(GetParam(), 7, 777, 1).csv != RunTraced(GetParam(), 8, 777, 1).csv;
  if (const char* why = WhySeedFree(GetParam())) {
    EXPECT_FALSE(differ) << GetParam() << " now depends on the seed: update WhySeedFree";
    GTEST_SKIP() << GetParam() << " is deterministic here: " << why;
  }
  EXPECT_TRUE(differ);
}

// Every registered optimizer (built-ins, pagmo.*, nlopt.*) and two chains.
std::vector<std::string> EveryName() {
  std::vector<std::string> names;
  for (const auto& entry : Registry()) names.push_back(entry.name);
  names.push_back("ssga>ceres");
  names.push_back("cmaes>ceres");
  names.push_back("pagmo.sade>nlopt.LN_BOBYQA");
  return names;
}

std::string TestName(const ::testing::TestParamInfo<std::string>& param_info) {
  std::string s = param_info.param;
  std::replace(s.begin(), s.end(), '>', '_');
  std::replace(s.begin(), s.end(), '.', '_');
  return s;
}

INSTANTIATE_TEST_SUITE_P(Registry, EveryOptimizer, ::testing::ValuesIn(EveryName()), TestName);

TEST(Registry, UnknownNamesKeysAndValuesAreRejectedWithTheValidOnes) {
  try {
    MakeOptimizer("nope", {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ssga, cmaes, crs2, isres, ceres, random"),
              std::string::npos);
  }
  try {
    MakeOptimizer("ssga", {{"ssga.mutation", "0.1"}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ssga.pmutation"), std::string::npos) << e.what();
  }
  EXPECT_THROW(MakeOptimizer("ssga", {{"ssga.pmutation", "1.5"}}), std::invalid_argument);
  EXPECT_THROW(MakeOptimizer("cmaes", {{"cmaes.lambda", "x"}}), std::invalid_argument);
  EXPECT_THROW(CheckOptimizerSettings({"cmaes"}, {{"ssga.pmutation", "0.1"}}),
               std::invalid_argument);
  EXPECT_NO_THROW(
      CheckOptimizerSettings({"ssga>ceres"}, {{"ssga.pmutation", "0.1"}, {"chain.split", "0.5"}}));
}

TEST(Chain, SplitsTheBudgetAndStartsTheSecondFromTheFirstsBest) {
  const objective::TestProblem problem(objective::TestFunction::kSphere, 5);
  objective::BudgetedProblem budgeted(problem, 1000);
  const auto chain = MakeOptimizer("random>ceres", {{"chain.split", "0.3"}});
  const RunResult r = chain->Run(budgeted, {3, std::nullopt});
  EXPECT_EQ(r.evaluations, 1000);
  EXPECT_NE(r.message.find("random used 300"), std::string::npos) << r.message;
  EXPECT_LT(r.best.value, 1e-8);  // ceres polishes random's best
}

}  // namespace
}  // namespace gaitopt::optimizers
