#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "cli_util.hpp"
#include "objective/input_error.hpp"
#include "optimizer_test_util.hpp"
#include "optimizers/nlopt_catalogue.hpp"

namespace gaitopt::optimizers {
namespace {

using testing_util::ConstrainedSphere;
using testing_util::EvaluationsToTarget;

TEST(Crs2, SolvesSphere10DWithin8000Evaluations) {
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 10);
  const auto hit = EvaluationsToTarget("crs2", sphere, 8000, 1, 1e-8);
  ASSERT_TRUE(hit.has_value());
  std::printf("crs2 sphere-10: %ld evaluations\n", *hit);
}

TEST(Isres, SolvesSphere10DWithin80000Evaluations) {
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 10);
  const auto hit = EvaluationsToTarget("isres", sphere, 80000, 1, 1e-8);
  ASSERT_TRUE(hit.has_value());
  std::printf("isres sphere-10: %ld evaluations\n", *hit);
}

TEST(Isres, HonoursAConstraintAndFindsTheConstrainedOptimum) {
  const ConstrainedSphere problem(3);
  objective::BudgetedProblem budgeted(problem, 60000);
  const RunResult r = MakeOptimizer("isres", {})->Run(budgeted, {1, std::nullopt});
  ASSERT_TRUE(r.best_feasible.has_value());
  EXPECT_NEAR(r.best_feasible->value, problem.Optimum(), 1e-3);
  for (double v : *r.best_feasible_x) EXPECT_NEAR(v, 0.5, 0.03);
}

TEST(Nlopt, DefaultPopulationsFitTheBudget) {
  auto sample = [](const std::string& name, int n, long budget) {
    return MakeOptimizer(name, {})->InitialSampleSize(n, budget);
  };
  EXPECT_EQ(sample("crs2", 65, 1000), 200);
  EXPECT_EQ(sample("crs2", 10, 8000), 110);  // NLopt's own 10(n+1)
  EXPECT_EQ(sample("isres", 65, 1000), 100);
  EXPECT_EQ(sample("isres", 10, 80000), 220);  // NLopt's own 20(n+1)
  EXPECT_EQ(sample("crs2", 65, 100), 66);      // never below n+1
  EXPECT_EQ(MakeOptimizer("isres", {{"isres.population", "7"}})->InitialSampleSize(65, 1000), 7);
}

// crs2 and isres are rows of the NLopt catalogue: the same algorithm as nlopt.GN_CRS2_LM and
// nlopt.GN_ISRES, run by the same adapter, given the same population, gives the same run.
TEST(Nlopt, Crs2AndIsresAreTheCatalogueRowsWithGaitoptPopulations) {
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 4);
  auto best = [&](const std::string& name, const OptionValues& settings) {
    objective::BudgetedProblem budgeted(sphere, 300);
    return MakeOptimizer(name, settings)->Run(budgeted, {4, std::nullopt}).best_x;
  };
  EXPECT_EQ(best("crs2", {{"crs2.population", "12"}}),
            best("nlopt.GN_CRS2_LM", {{"nlopt.GN_CRS2_LM.population", "12"}}));
  EXPECT_EQ(best("isres", {{"isres.population", "30"}}),
            best("nlopt.GN_ISRES", {{"nlopt.GN_ISRES.population", "30"}}));
}

TEST(NloptOptions, ValidateNamesEveryBadFieldWithItsValueAndRange) {
  EXPECT_EQ(NloptOptions().Validate(), std::nullopt);
  auto problem = [](auto change) {
    NloptOptions o;
    change(o);
    return o.Validate() ? std::string(o.Validate()->what()) : std::string("(accepted)");
  };
  EXPECT_EQ(problem([](NloptOptions& o) { o.population = 0; }),
            "population = '0' is out of range: expected auto or integer in [1, 10000000]");
  EXPECT_EQ(problem([](NloptOptions& o) { o.xtol_rel = 1; }),
            "xtol_rel = '1' is out of range: expected a number in [0, 1)");
  EXPECT_EQ(problem([](NloptOptions& o) { o.xtol_rel = -1e-3; }),
            "xtol_rel = '-0.001' is out of range: expected a number in [0, 1)");
  EXPECT_EQ(problem([](NloptOptions& o) { o.local = "GN_DIRECT"; }),
            "local = 'GN_DIRECT' is invalid: expected one of LN_COBYLA, LN_BOBYQA, LN_NEWUOA, "
            "LN_NEWUOA_BOUND, LN_PRAXIS, LN_NELDERMEAD, LN_SBPLX");
  EXPECT_EQ(problem([](NloptOptions& o) { o.local_xtol_rel = 0; }),
            "local_xtol_rel = '0' is out of range: expected a number in (0, 1)");
  EXPECT_EQ(
      problem([](NloptOptions& o) { o.local_xtol_rel = std::numeric_limits<double>::quiet_NaN(); }),
      "local_xtol_rel = 'nan' is out of range: expected a number in (0, 1)");
}

// CRS2 needs n + 1 points for its simplex: an explicit smaller population used to be raised
// silently (crs2) or to end in NLopt's exception (nlopt.GN_CRS2_LM) while run.json recorded the
// requested value. It is refused, naming the population, n + 1 and what was expected.
TEST(Nlopt, Crs2RefusesAPopulationBelowDimensionPlusOne) {
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 4);
  for (const std::string name : {"crs2", "nlopt.GN_CRS2_LM"}) {
    const auto optimizer = MakeOptimizer(name, {{name + ".population", "4"}});
    const std::string expected = name +
                                 ".population = 4 < n + 1 = 5 (n = 4, the problem's dimension): "
                                 "expected auto or an integer >= 5, the simplex CRS2 needs";
    EXPECT_EQ(optimizer->CheckDimension(4), expected);
    EXPECT_EQ(optimizer->CheckDimension(3), std::nullopt);
    objective::BudgetedProblem budgeted(sphere, 50);
    try {
      optimizer->Run(budgeted, {1, std::nullopt});
      ADD_FAILURE() << name << " ran with a population below n + 1";
    } catch (const objective::InputError& e) {
      EXPECT_EQ(e.what(), expected);
    }
    EXPECT_EQ(budgeted.Used(), 0) << name;
    EXPECT_THROW(CheckOptimizerSettings({name}, {{name + ".population", "4"}}, 4),
                 std::invalid_argument);
    EXPECT_THROW(CheckOptimizerSettings({"random>" + name}, {{name + ".population", "4"}}, 4),
                 std::invalid_argument);
    EXPECT_NO_THROW(CheckOptimizerSettings({name}, {{name + ".population", "5"}}, 4));
    // At n + 1 it runs with exactly that population.
    objective::BudgetedProblem enough(sphere, 50);
    const auto r = MakeOptimizer(name, {{name + ".population", "5"}})->Run(enough, {1, {}});
    EXPECT_EQ(r.evaluations, 50) << name;
  }
  // ISRES takes any population >= 1.
  EXPECT_EQ(MakeOptimizer("isres", {{"isres.population", "2"}})->CheckDimension(65), std::nullopt);
}

TEST(Nlopt, CommandLineRefusesACrs2PopulationBelowDimensionPlusOneAndWritesNothing) {
  const std::string out =
      ::testing::TempDir() + "/crs2_small_population_" + std::to_string(getpid());
  for (const std::string command : {"optimize --optimizer crs2", "compare --optimizers crs2"}) {
    const auto outcome = testing_util::RunGaitopt(
        command + " --objective sphere --dim 4 --budget 30 --set crs2.population=3 --quiet --out " +
        out);
    EXPECT_EQ(outcome.exit_code, 2) << command << "\n" << outcome.err;
    EXPECT_NE(outcome.err.find("crs2.population = 3 < n + 1 = 5"), std::string::npos)
        << outcome.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << command;
  }
}

}  // namespace
}  // namespace gaitopt::optimizers
