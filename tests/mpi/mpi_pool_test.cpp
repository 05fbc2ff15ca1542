// The MPI pool under mpirun -n 2 (or more): what goes wrong on a worker outside an evaluation
// becomes an error of the run that sent the point, with the worker's reason, and the pool goes
// on serving. Rank 0 runs the tests; the other ranks serve as workers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "experiments/campaign.hpp"
#include "experiments/optimize.hpp"
#include "mpi/mpi_session.hpp"
#include "objective/evaluator.hpp"
#include "objective/objective_factory.hpp"

namespace gaitopt {
namespace {

objective::Evaluator* Pool() {
  mpi::Session* session = mpi::Session::Current();
  if (!session || session->Size() < 2) return nullptr;
  return session->ProcessEvaluator(1);
}

// The sleep objective (20 ms per evaluation on rank 0's one thread), so that the messenger hands
// points to the worker ranks; they are told it is an objective none of them can build.
struct Unbuildable {
  objective::ObjectiveSpec spec = objective::ResolveObjective("sleep", 2, {}, nullptr);
  std::unique_ptr<objective::Problem> problem = objective::MakeProblem(spec);
  objective::ObjectiveSpec told = [this] {
    objective::ObjectiveSpec s = spec;
    s.name = "nosuch";
    return s;
  }();
};

TEST(MpiPool, AProblemAWorkerCannotBuildFailsItsRunWithTheReasonThenThePoolGoesOn) {
  objective::Evaluator* pool = Pool();
  ASSERT_NE(pool, nullptr) << "run under mpirun -n 2 or more";
  Unbuildable u;
  experiments::OptimizeSpec run;
  run.optimizer = "random";
  run.budget = 8;
  run.evaluator = pool;
  {
    objective::DeclaredProblem declared(*pool, *u.problem, u.told);
    try {
      experiments::RunOptimize(run, *u.problem);
      FAIL() << "the run ended although no worker could build its problem";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("could not build problem"), std::string::npos) << what;
      EXPECT_NE(what.find("objective 'nosuch' is unknown"), std::string::npos) << what;
      EXPECT_EQ(what.rfind("rank ", 0), 0u) << what;
    }
  }
  // The same pool then serves a problem every rank can build, with the values of rank 0.
  objective::DeclaredProblem declared(*pool, *u.problem, u.spec);
  std::vector<std::vector<double>> xs;
  for (int i = 0; i < 6; ++i) xs.push_back({0.1 * i, 0.5});
  const auto values = pool->EvaluateBatch(*u.problem, xs);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(values[i].value, u.problem->Evaluate(xs[i]).value) << i;
}

TEST(MpiPool, ACampaignWhoseWorkersCannotBuildItsProblemIsMarkedFailedWithTheReason) {
  objective::Evaluator* pool = Pool();
  ASSERT_NE(pool, nullptr) << "run under mpirun -n 2 or more";
  Unbuildable u;
  const std::string out =
      (std::filesystem::temp_directory_path() / "gaitopt_mpi_pool_test_campaign").string();
  std::filesystem::remove_all(out);
  experiments::CampaignSpec spec;
  spec.optimizers = {"random"};
  spec.objective = "sleep";
  spec.dimension = 2;
  spec.budget = 6;
  spec.seeds = 1;
  spec.out = out;
  spec.evaluator = pool;
  const experiments::ResolvedCampaign campaign = experiments::ResolveCampaign(spec);
  objective::DeclaredProblem declared(*pool, *u.problem, u.told);
  EXPECT_THROW(experiments::RunCampaign(campaign, *u.problem, nullptr), std::runtime_error);
  std::ifstream in(out + "/manifest.json");
  const nlohmann::json manifest = nlohmann::json::parse(in);
  EXPECT_EQ(manifest.value("status", ""), "failed");
  const std::string error = manifest.value("error", "");
  EXPECT_NE(error.find("could not build problem"), std::string::npos) << error;
  std::filesystem::remove_all(out);
}

}  // namespace
}  // namespace gaitopt

int main(int argc, char** argv) {
  gaitopt::mpi::Session session(argc, argv);
  if (session.Rank() != 0) return session.ServeAsWorker();
  ::testing::InitGoogleTest(&argc, argv);
  const int code = RUN_ALL_TESTS();
  session.Stop();
  return code;
}
