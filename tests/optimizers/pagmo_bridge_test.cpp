// The pagmo2 bridge: a gaitopt Problem as a pagmo UDP, and pagmo's algorithms as optimizers.
#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <nlohmann/json.hpp>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/batch_evaluators/default_bfe.hpp>
#include <pagmo/batch_evaluators/thread_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <random>
#include <thread>

#include "cli_util.hpp"
#include "objective/gait_problem.hpp"
#include "objective/pagmo/udp.hpp"
#include "objective/test_functions.hpp"
#include "objective/thread_pool.hpp"
#include "optimizer_test_util.hpp"
#include "optimizers/registry.hpp"

namespace gaitopt::pagmo_bridge {
namespace {

using testing_util::RunGaitopt;
using testing_util::WriteTemp;

// A short walk (0.1 s steps, 0.1 s settling) keeps the test fast.
const char* kFastGait = " --set sim.step_time=0.1 --set sim.settle_time=0.1";

std::shared_ptr<const objective::GaitProblem> FastGait() {
  objective::GaitSettings settings;
  EXPECT_FALSE(objective::ApplySetting(settings, "sim.step_time", "0.1"));
  EXPECT_FALSE(objective::ApplySetting(settings, "sim.settle_time", "0.1"));
  return std::make_shared<const objective::GaitProblem>(settings);
}

// `gaitopt evaluate --genome` of x, as JSON.
nlohmann::json EvaluateWithCli(const std::vector<double>& x) {
  const std::string genome = WriteTemp("pagmo_genome.json", nlohmann::json{{"x", x}}.dump());
  const auto outcome = RunGaitopt("evaluate --json --genome " + genome + kFastGait);
  EXPECT_EQ(outcome.exit_code, 0) << outcome.err;
  return nlohmann::json::parse(outcome.out);
}

TEST(PagmoUdp, AnAlgorithmEvolvingTheGaitReportsTheFitnessOfGaitoptEvaluate) {
  const auto gait = FastGait();
  const pagmo::problem prob(Udp(gait, ConstraintMode::kNative));
  EXPECT_EQ(prob.get_nx(), 65u);
  EXPECT_EQ(prob.get_nic(), 1u);
  pagmo::population pop(prob, 4, 11);
  pop = pagmo::algorithm(pagmo::ihs(8, 0.85, 0.35, 0.99, 1e-5, 1.0, 12)).evolve(pop);
  EXPECT_EQ(prob.get_fevals(), 0u);  // the population holds its own copy of the problem
  EXPECT_EQ(pop.get_problem().get_fevals(), 12u);
  for (std::size_t i = 0; i < pop.size(); ++i) {
    const nlohmann::json cli = EvaluateWithCli(pop.get_x()[i]);
    // Maximized fitness, so pagmo minimizes its negative; the height constraint as c <= 0.
    ASSERT_TRUE(cli["fitness"].is_number()) << cli.dump();
    EXPECT_EQ(pop.get_f()[i][0], -cli["fitness"].get<double>()) << "individual " << i;
    EXPECT_EQ(pop.get_f()[i][1], cli["violation_m"].get<double>()) << "individual " << i;
  }
}

TEST(PagmoUdp, PenalizedModeHasNoConstraintsAndFoldsThePenaltyIn) {
  const auto gait = FastGait();
  const pagmo::problem prob(Udp(gait, ConstraintMode::kPenalized));
  EXPECT_EQ(prob.get_nic(), 0u);
  std::vector<double> x(65, 0.5);
  x[0] = 1.0;
  const objective::Evaluation e = gait->Evaluate(x);
  EXPECT_EQ(prob.fitness(x), pagmo::vector_double{-e.penalized});
}

TEST(PagmoUdp, BatchFitnessThroughBfeEqualsSerialFitness) {
  const auto gait = FastGait();
  auto pool = std::make_shared<objective::ThreadPool>(2);
  const pagmo::problem prob(Udp(gait, ConstraintMode::kNative, pool));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int points = 6;
  pagmo::vector_double dvs;
  for (int i = 0; i < points * 65; ++i) dvs.push_back(unit(rng));
  pagmo::vector_double serial;
  for (int i = 0; i < points; ++i) {
    const auto f =
        prob.fitness(pagmo::vector_double(dvs.begin() + i * 65, dvs.begin() + (i + 1) * 65));
    serial.insert(serial.end(), f.begin(), f.end());
  }
  EXPECT_EQ(pagmo::bfe{}(prob, dvs), serial);  // default_bfe: the UDP's batch_fitness
  EXPECT_EQ(pagmo::bfe{pagmo::thread_bfe{}}(prob, dvs), serial);
  EXPECT_EQ(serial.size(), 2u * points);
}

TEST(PagmoUdp, CountedModeSpendsExactlyTheBudgetAndStopsEvolveMidGeneration) {
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 10);
  objective::BudgetedProblem budgeted(sphere, 50);
  const pagmo::problem prob(Udp(&budgeted, ConstraintMode::kPenalized));
  pagmo::population pop(prob, pagmo::bfe{}, 20, 3);  // 20 of 50
  EXPECT_EQ(budgeted.Used(), 20);
  // sade's 20 offspring per generation: the budget ends inside the second generation.
  EXPECT_THROW(pagmo::algorithm(pagmo::sade(10, 2, 1, 1e-6, 1e-6, false, 4)).evolve(pop),
               objective::BudgetExhausted);
  EXPECT_EQ(budgeted.Used(), 50);
}

TEST(PagmoOptimizers, RegistryOffersTheNineteenAlgorithmsWithEveryOptionAndPopulation) {
  const std::vector<std::string> wanted = {
      "sga",        "de",   "sade",           "de1220", "pso",   "pso_gen",
      "bee_colony", "gaco", "xnes",           "cmaes",  "sea",   "simulated_annealing",
      "ihs",        "gwo",  "compass_search", "nsga2",  "moead", "nspso",
      "maco"};
  for (const auto& name : wanted) {
    const auto& registry = optimizers::Registry();
    const auto it = std::find_if(registry.begin(), registry.end(),
                                 [&](const auto& e) { return e.name == "pagmo." + name; });
    ASSERT_NE(it, registry.end()) << name;
    EXPECT_EQ(it->options.at(0).key, "population") << name;
    EXPECT_FALSE(it->options.at(0).default_value.empty()) << name;
  }
}

TEST(PagmoOptimizers, OptionsAreForwardedAndCheckedWithTheirRanges) {
  const auto sga = optimizers::MakeOptimizer("pagmo.sga", {{"pagmo.sga.cr", "0.5"}});
  const auto options = sga->Options();
  EXPECT_NE(std::find(options.begin(), options.end(),
                      std::make_pair(std::string("pagmo.sga.cr"), std::string("0.5"))),
            options.end());
  EXPECT_THROW(optimizers::MakeOptimizer("pagmo.sga", {{"pagmo.sga.cr", "1.5"}}),
               std::invalid_argument);
  EXPECT_THROW(optimizers::MakeOptimizer("pagmo.sga", {{"pagmo.sga.crossover", "zip"}}),
               std::invalid_argument);
  EXPECT_THROW(optimizers::MakeOptimizer("pagmo.gaco", {{"pagmo.gaco.population", "10"}}),
               std::invalid_argument);  // ker 63 > population 10
  try {
    optimizers::MakeOptimizer("pagmo.de", {{"pagmo.de.f", "0.5"}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("pagmo.de.F"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(optimizers::CheckOptimizerSettings({"pagmo.de"}, {{"pagmo.de.F", "0.5"}}));
  EXPECT_THROW(optimizers::CheckOptimizerSettings({"pagmo.de"}, {{"pagmo.sade.variant", "3"}}),
               std::invalid_argument);
}

// A problem whose evaluations wait (up to 10 s) until two are in progress at once.
class MeetingProblem : public objective::Problem {
 public:
  std::string Name() const override { return "meeting"; }
  int Dimension() const override { return 2; }
  objective::Sense GetSense() const override { return objective::Sense::kMinimize; }
  objective::Evaluation Evaluate(const std::vector<double>& x) const override {
    std::unique_lock<std::mutex> lock(mutex_);
    ++in_progress_;
    met_ = met_ || in_progress_ >= 2;
    changed_.notify_all();
    changed_.wait_for(lock, std::chrono::seconds(10), [&] { return met_; });
    --in_progress_;
    objective::Evaluation e;
    e.value = e.penalized = x[0] + x[1];
    return e;
  }
  bool Met() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return met_;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  mutable int in_progress_ = 0;
  mutable bool met_ = false;
};

// Two threads (two islands, a thread_bfe) calling batch_fitness at once share the evaluator:
// neither waits for the other's batch.
TEST(PagmoUdp, BatchesFromTwoThreadsRunAtOnceOnTheSharedEvaluator) {
  const auto meeting = std::make_shared<const MeetingProblem>();
  const Udp udp(meeting, ConstraintMode::kNative, std::make_shared<objective::ThreadPool>(2));
  const auto start = std::chrono::steady_clock::now();
  pagmo::vector_double a, b;
  std::thread other([&] { a = udp.batch_fitness({0.25, 0.5}); });
  b = udp.batch_fitness({0.5, 0.5});
  other.join();
  EXPECT_TRUE(meeting->Met());
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  EXPECT_EQ(a, pagmo::vector_double{0.75});
  EXPECT_EQ(b, pagmo::vector_double{1.0});
}

// The pagmo algorithms gaitopt lists as handling the constraint natively.
std::vector<std::string> NativePagmoNames() {
  std::vector<std::string> names;
  for (const auto& e : optimizers::Registry())
    if (e.name.rfind("pagmo.", 0) == 0 && e.summary.find("constraint native") != std::string::npos)
      names.push_back(e.name);
  return names;
}

TEST(PagmoUdp, CountedModeHasTheProblemsInequalityConstraintsOnlyWhenNative) {
  const testing_util::ConstrainedSphere constrained(3);
  objective::BudgetedProblem budgeted(constrained, 10);
  EXPECT_EQ(pagmo::problem(Udp(&budgeted, ConstraintMode::kNative)).get_nic(), 1u);
  EXPECT_EQ(pagmo::problem(Udp(&budgeted, ConstraintMode::kPenalized)).get_nic(), 0u);
  const objective::TestProblem sphere(objective::TestFunction::kSphere, 3);
  objective::BudgetedProblem unconstrained(sphere, 10);
  EXPECT_EQ(pagmo::problem(Udp(&unconstrained, ConstraintMode::kNative)).get_nic(), 0u);
}

// With no penalty in the penalized value, only an algorithm that gets the constraint itself
// (get_nic() == 1) can keep to x_0 <= 0.5 and find the constrained optimum of the 8-D sphere
// centred at 0.75 (x_0 = 0.5, f = 0.0625); one that sees the penalized value runs to the
// infeasible x = 0.75. Measured with 1,500 evaluations, seeds 1-3: gaco, ihs and compass_search
// end at most 0.023 above the optimum; sga 0.041-0.27, de 0.018-0.086, random 0.19-0.20 above.
TEST(PagmoOptimizers, NativelyConstrainedAlgorithmsFindTheFeasibleOptimumThePenaltyHides) {
  EXPECT_EQ(NativePagmoNames(),
            (std::vector<std::string>{"pagmo.gaco", "pagmo.ihs", "pagmo.compass_search"}));
  const testing_util::ConstrainedSphere problem(8, /*penalty=*/0, /*k=*/1);
  auto run = [&](const std::string& name) {
    objective::BudgetedProblem budgeted(problem, 1500);
    return optimizers::MakeOptimizer(name, {})->Run(budgeted, {3, std::nullopt});
  };
  const double slack = 0.03;
  for (const auto& name : NativePagmoNames()) {
    const auto r = run(name);
    EXPECT_EQ(r.evaluations, 1500) << name;
    ASSERT_TRUE(r.best_feasible.has_value()) << name;
    std::printf("%-22s best feasible %.5f (optimum %.5f)\n", name.c_str(), r.best_feasible->value,
                problem.Optimum());
    EXPECT_LT(r.best_feasible->value, problem.Optimum() + slack) << name;
    EXPECT_LE((*r.best_feasible_x)[0], 0.5) << name;
  }
  // The penalized path, for contrast: the best is the infeasible unconstrained optimum, and the
  // best feasible point is only what the search met on its way.
  for (const std::string name : {"pagmo.sga", "random"}) {
    const auto r = run(name);
    EXPECT_FALSE(r.best.feasible) << name;
    ASSERT_TRUE(r.best_feasible.has_value()) << name;
    EXPECT_GT(r.best_feasible->value, problem.Optimum() + slack) << name;
  }
}

TEST(PagmoOptimizers, ConstrainedAlgorithmsSpendTheBudgetOnTheGait) {
  // gaco, ihs and compass_search get the height constraint; sga would refuse a constrained
  // problem, so it sees the penalized value. Each spends the budget on the gait.
  const auto gait = FastGait();
  std::vector<std::string> names = NativePagmoNames();
  names.push_back("pagmo.sga");
  for (const auto& name : names) {
    objective::BudgetedProblem budgeted(*gait, 30);
    const auto r = optimizers::MakeOptimizer(name, {})->Run(budgeted, {2, std::nullopt});
    EXPECT_EQ(r.evaluations, 30) << name;
    EXPECT_EQ(r.termination, optimizers::Termination::kBudgetExhausted) << name << r.message;
  }
}

}  // namespace
}  // namespace gaitopt::pagmo_bridge
