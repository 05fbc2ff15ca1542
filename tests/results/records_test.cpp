// Campaign records never lose an update: external runs recorded while a campaign runs, failed
// sessions, temporary files of a killed session, the recorded compiler, and a sweep's identity.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <vector>

#include "cli_util.hpp"
#include "experiments/campaign.hpp"
#include "experiments/external_run.hpp"
#include "experiments/sweep.hpp"
#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"
#include "results/manifest.hpp"

namespace {

namespace fs = std::filesystem;
using gaitopt::objective::InputError;
using gaitopt::testing_util::FreshDir;
using gaitopt::testing_util::Slurp;
namespace results = gaitopt::results;
namespace experiments = gaitopt::experiments;
namespace objective = gaitopt::objective;

experiments::CampaignSpec SphereCampaign(const std::string& out) {
  experiments::CampaignSpec spec;
  spec.optimizers = {"random"};
  spec.budget = 20;
  spec.seeds = 3;
  spec.objective = "sphere";
  spec.dimension = 2;
  spec.out = out;
  spec.threads = 1;
  spec.command = {"records_test"};
  return spec;
}

nlohmann::json Manifest(const std::string& dir) {
  return nlohmann::json::parse(Slurp(dir + "/manifest.json"));
}

// Records an external run into the campaign from inside the campaign, after its first run.
struct ExternalRunMidway : experiments::CampaignObserver {
  std::string dir;
  const objective::Problem* problem = nullptr;
  int recorded = 0;
  void OnRunRecorded(const std::string&, std::uint64_t) override {
    if (++recorded != 1) return;
    experiments::ExternalRun run(dir, "mine", 1, *problem, 20);
    for (int i = 0; i < 20; ++i) run.Budgeted().Evaluate(std::vector<double>{0.1 * i / 20, 0.5});
    run.Record({}, {"records_test"});
  }
};

TEST(Records, ExternalRunRecordedWhileACampaignRunsSurvivesTheCampaignsEnd) {
  const experiments::CampaignSpec spec = SphereCampaign(FreshDir("rec_external"));
  const auto problem = objective::MakeProblem(experiments::ResolveCampaign(spec).objective);
  ExternalRunMidway observer;
  observer.dir = spec.out;
  observer.problem = problem.get();
  const experiments::CampaignOutcome outcome = experiments::RunCampaign(spec, &observer);
  EXPECT_EQ(observer.recorded, 3);
  const auto manifest = Manifest(spec.out);
  EXPECT_EQ(manifest["status"], "complete");
  ASSERT_TRUE(manifest.contains("external")) << manifest.dump(2);
  EXPECT_EQ(manifest["external"], nlohmann::json::array({"mine"}));
  EXPECT_EQ(outcome.runs.size(), 4u);  // 3 built-in runs and the external one
  EXPECT_NE(Slurp(spec.out + "/summary.csv").find("\nmine,1,"), std::string::npos);
}

TEST(Records, ConcurrentManifestUpdatesFromManyThreadsAreAllKept) {
  const std::string dir = FreshDir("rec_threads");
  fs::create_directories(dir);
  results::UpdateManifest(dir, [](nlohmann::json& m) { m = {{"items", nlohmann::json::array()}}; });
  std::vector<std::thread> threads;
  for (int t = 0; t < 6; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 25; ++i)
        results::UpdateManifest(dir, [&](nlohmann::json& m) { m["items"].push_back(t * 100 + i); });
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(Manifest(dir)["items"].size(), 150u);
}

TEST(Records, ConcurrentManifestUpdatesFromTwoProcessesAreAllKept) {
  // As gaitopt.record_run (one process) while compare (another) updates the same manifest.
  const std::string dir = FreshDir("rec_processes");
  fs::create_directories(dir);
  results::UpdateManifest(dir, [](nlohmann::json& m) { m = {{"items", nlohmann::json::array()}}; });
  auto append = [&](int base) {
    for (int i = 0; i < 40; ++i)
      results::UpdateManifest(dir, [&](nlohmann::json& m) { m["items"].push_back(base + i); });
  };
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    append(1000);
    _exit(0);
  }
  append(0);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  EXPECT_EQ(Manifest(dir)["items"].size(), 80u);
}

// Fails the campaign after its first recorded run (as a full disk or a bug would).
struct FailingObserver : experiments::CampaignObserver {
  void OnRunRecorded(const std::string&, std::uint64_t) override {
    throw std::runtime_error("the observer broke");
  }
};

TEST(Records, FailedCampaignIsMarkedFailedWithItsErrorAndTheResumeSaysSo) {
  const experiments::CampaignSpec spec = SphereCampaign(FreshDir("rec_failed"));
  FailingObserver failing;
  EXPECT_THROW(experiments::RunCampaign(spec, &failing), std::runtime_error);
  const auto failed = Manifest(spec.out);
  EXPECT_EQ(failed["status"], "failed");
  EXPECT_EQ(failed["error"], "the observer broke");
  EXPECT_EQ(failed["sessions"][0]["error"], "the observer broke");

  const experiments::CampaignOutcome resumed = experiments::RunCampaign(spec);
  EXPECT_TRUE(resumed.resumed);
  EXPECT_EQ(resumed.previous_failure, "the observer broke");
  EXPECT_EQ(resumed.runs.size(), 3u);
  const auto done = Manifest(spec.out);
  EXPECT_EQ(done["status"], "complete");
  EXPECT_FALSE(done.contains("error"));
  EXPECT_EQ(done["sessions"].size(), 2u);
}

TEST(Records, TemporaryFilesOfADeadProcessAreRemovedOnResumeAndALiveOnesKept) {
  const experiments::CampaignSpec spec = SphereCampaign(FreshDir("rec_tmp"));
  experiments::RunCampaign(spec);
  // Linux pids are below 4194304 (the largest pid_max): no process has 4194305.
  const std::string dead = spec.out + "/runs/random/1/trace.csv.tmp.4194305";
  const std::string alive = spec.out + "/runs/random/2/trace.csv.tmp." + std::to_string(getpid());
  std::ofstream(dead) << "half";
  std::ofstream(alive) << "being written";
  const experiments::CampaignOutcome again = experiments::RunCampaign(spec);
  EXPECT_TRUE(again.resumed);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(alive));
}

TEST(Records, ContextNamesTheCompilerThatBuiltIt) {
#if defined(__clang__)
  const std::string expected = "Clang " + std::to_string(__clang_major__) + "." +
                               std::to_string(__clang_minor__) + "." +
                               std::to_string(__clang_patchlevel__);
#elif defined(__GNUC__)
  const std::string expected = "GNU " + std::to_string(__GNUC__) + "." +
                               std::to_string(__GNUC_MINOR__) + "." +
                               std::to_string(__GNUC_PATCHLEVEL__);
#else
  GTEST_SKIP() << "unknown compiler";
  const std::string expected;
#endif
  EXPECT_EQ(results::ContextBlock({})["compiler"], expected);
}

TEST(Records, SweepWithAnotherBudgetIsRefusedOrWithFreshWrittenNextToTheOldOne) {
  experiments::SweepSpec spec;
  spec.param = "random.batch";
  spec.values = {"1", "2"};
  spec.campaign = SphereCampaign(FreshDir("rec_sweep"));
  spec.campaign.seeds = 1;
  experiments::RunSweep(spec);
  spec.campaign.budget = 21;
  try {
    experiments::RunSweep(spec);
    ADD_FAILURE() << "a sweep with another budget was resumed";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("budget was 20, now 21"), std::string::npos) << e.what();
  }
  spec.campaign.fresh = true;
  const experiments::SweepOutcome fresh = experiments::RunSweep(spec);
  EXPECT_EQ(fresh.out, spec.campaign.out + ".1");
  EXPECT_TRUE(fs::exists(spec.campaign.out + ".1/1_1/manifest.json"));
  EXPECT_FALSE(fs::exists(spec.campaign.out + "/1_1.1"));
  EXPECT_EQ(Manifest(spec.campaign.out + "/1_1")["config"]["budget"], 20);
  fs::remove_all(spec.campaign.out + ".1");
}

}  // namespace
