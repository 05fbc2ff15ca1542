// The fairness contract for every registered optimizer: exact budget, reproducible, seeded.
#include <gtest/gtest.h>

#include "objective/input_error.hpp"
#include "objective/test_functions.hpp"
#include "optimizer_test_util.hpp"
#include "optimizers/nlopt_catalogue.hpp"
#include "optimizers/registry.hpp"
#include "results/run_files.hpp"

namespace gaitopt::optimizers {
namespace {

struct Traced {
  std::string csv;
  RunResult result;
};

// A problem of the optimizer's kind: the 6-D Rastrigin function, or for a multi-objective one the
// 6-D ZDT1 (whose trace then carries the hypervolume too).
Traced RunTraced(const std::string& name, std::uint64_t seed, long budget, int threads) {
  const objective::TestProblem rastrigin(objective::TestFunction::kRastrigin, 6);
  const testing_util::Zdt1 zdt1(6);
  const bool single = MakeOptimizer(name, {})->HandlesObjectives(1);
  const objective::Problem& problem =
      single ? static_cast<const objective::Problem&>(rastrigin) : zdt1;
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

// The multi-objective pagmo algorithms and what each refuses: the other kind of problem, with exit
// code 2's InputError naming the optimizer and the objective.
TEST(MultiObjective, EachOptimizerRefusesTheOtherKindOfProblemNamingBoth) {
  const std::vector<std::string> multi = {"pagmo.nsga2", "pagmo.moead", "pagmo.nspso",
                                          "pagmo.maco"};
  std::vector<std::string> found;
  for (const auto& e : Registry())
    if (!MakeOptimizer(e.name, {})->HandlesObjectives(1)) found.push_back(e.name);
  EXPECT_EQ(found, multi);
  EXPECT_TRUE(MakeOptimizer("pagmo.ihs", {})->HandlesObjectives(2));
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 4);
  const testing_util::Zdt1 zdt1(4);
  for (const auto& [name, problem] : std::vector<std::pair<std::string, const objective::Problem*>>{
           {"pagmo.nsga2", &sphere}, {"cmaes", &zdt1}, {"ssga>ceres", &zdt1}}) {
    objective::BudgetedProblem budgeted(*problem, 10);
    try {
      MakeOptimizer(name, {})->Run(budgeted, {1, std::nullopt});
      FAIL() << name;
    } catch (const objective::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("optimizer " + name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("objective " + problem->Name()), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(budgeted.Used(), 0) << name;
  }
}

// Every evaluation a run made, in order.
class EvaluationLog : public objective::EvaluationSink {
 public:
  void OnEvaluation(const objective::BudgetedProblem&, long index, const std::vector<double>& x,
                    const objective::Evaluation& e) override {
    indices.push_back(index);
    points.push_back({x, e});
  }
  std::vector<long> indices;
  std::vector<objective::Scored> points;
};

// The optimizers that pass the problem's constraint natively (gaitopt list says so).
std::vector<std::string> NativeNames() {
  std::vector<std::string> names;
  for (const auto& e : Registry())
    if (e.summary.find("native") != std::string::npos) names.push_back(e.name);
  return names;
}

TEST(NativeConstraints, TheNativePathsOfNloptAndPagmoAreAllCovered) {
  const auto names = NativeNames();
  for (const char* name :
       {"isres", "pagmo.gaco", "pagmo.ihs", "pagmo.compass_search", "nlopt.GN_ISRES",
        "nlopt.LN_COBYLA", "nlopt.AUGLAG", "nlopt.GN_ORIG_DIRECT", "nlopt.GN_ORIG_DIRECT_L"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
}

class NativeConstraint : public ::testing::TestWithParam<std::string> {};

// The budget ends in the middle of the run (inside a generation, a local search, a DIRECT
// division) of a constrained problem whose penalty is 0, so the best by the penalized value is
// infeasible and the best feasible must be tracked apart: the run uses exactly the budget, the
// recorder sees each evaluation once, and the best feasible is the trace's.
TEST_P(NativeConstraint, BudgetEndingMidRunIsExactAndTheBestFeasibleIsTheTraces) {
  const testing_util::ConstrainedSphere problem(5, /*penalty=*/0);
  const long budget = 173;
  EvaluationLog log;
  objective::BudgetedProblem budgeted(problem, budget, nullptr, &log);
  const RunResult r = MakeOptimizer(GetParam(), {})->Run(budgeted, {5, std::nullopt});
  EXPECT_EQ(r.evaluations, budget);
  EXPECT_EQ(r.termination, Termination::kBudgetExhausted) << r.message;
  ASSERT_EQ(log.indices.size(), static_cast<size_t>(budget));
  for (long i = 0; i < budget; ++i) EXPECT_EQ(log.indices[i], i + 1);
  const objective::Scored* best_feasible = nullptr;
  for (const auto& p : log.points)
    if (p.evaluation.feasible &&
        (!best_feasible || p.evaluation.value < best_feasible->evaluation.value))
      best_feasible = &p;
  ASSERT_NE(best_feasible, nullptr);
  ASSERT_TRUE(r.best_feasible.has_value());
  EXPECT_EQ(r.best_feasible->value, best_feasible->evaluation.value);
  EXPECT_EQ(*r.best_feasible_x, best_feasible->x);
  EXPECT_TRUE(problem.Evaluate(*r.best_feasible_x).feasible);
  EXPECT_GE(r.best_feasible->value, problem.Optimum() - 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Registry, NativeConstraint, ::testing::ValuesIn(NativeNames()), TestName);

// The order registry.hpp states: nine built-ins, 19 pagmo.*, then the NLopt catalogue as built.
TEST(Registry, ListsTheNineBuiltInsThenNineteenPagmoThenTheBuiltNloptCatalogue) {
  const auto& registry = Registry();
  ASSERT_EQ(registry.size(), 9 + 19 + NloptEntries().size());
  const std::vector<std::string> built_in = {"ssga",  "cmaes", "xnes",   "snes",   "crs2",
                                             "isres", "ceres", "random", "corners"};
  for (size_t i = 0; i < registry.size(); ++i) {
    const std::string& name = registry[i].name;
    if (i < 9) {
      EXPECT_EQ(name, built_in[i]);
    } else if (i < 28) {
      EXPECT_EQ(name.rfind("pagmo.", 0), 0u) << name;
    } else {
      EXPECT_EQ(name, NloptEntries()[i - 28].name);
    }
  }
}

TEST(Registry, UnknownNamesKeysAndValuesAreRejectedWithTheValidOnes) {
  try {
    MakeOptimizer("nope", {});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ssga, cmaes, xnes, snes, crs2, isres, ceres, random"),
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
