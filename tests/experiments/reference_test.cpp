// Reference fields: a campaign archived, materialized as run folders that the same reader reads,
// new optimizers placed among the field's without rerunning it, refusals naming the difference,
// and reruns of archived runs checked bit for bit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "experiments/campaign.hpp"
#include "experiments/reference_campaign.hpp"
#include "objective/input_error.hpp"
#include "results/best_so_far.hpp"
#include "results/manifest.hpp"
#include "results/ranked_table.hpp"
#include "results/record_json.hpp"
#include "results/reference_archive.hpp"
#include "results/run_folder.hpp"

namespace {

namespace fs = std::filesystem;
namespace experiments = gaitopt::experiments;
namespace results = gaitopt::results;
using gaitopt::objective::InputError;
using gaitopt::testing_util::FreshDir;
using nlohmann::json;

experiments::CampaignSpec Sphere(const std::string& out, std::vector<std::string> optimizers) {
  experiments::CampaignSpec spec;
  spec.optimizers = std::move(optimizers);
  spec.budget = 40;
  spec.seeds = 3;
  spec.objective = "sphere";
  spec.dimension = 4;
  spec.out = out;
  spec.threads = 2;
  spec.command = {"reference_test"};
  return spec;
}

// A finished two-optimizer field and its archive (written to FILE for the by-path lookup).
struct Field {
  std::string dir, file;
  json archive;
};

Field MakeField(const std::string& name) {
  Field f;
  f.dir = FreshDir(name);
  experiments::RunCampaign(Sphere(f.dir, {"cmaes", "random"}));
  f.archive = results::ArchiveCampaign(f.dir, name, "gaitopt compare ... (test)");
  f.file = f.dir + ".json";
  std::ofstream(f.file) << f.archive.dump();
  return f;
}

TEST(ReferenceArchive, MaterializedRunsReadAsTheCampaignsOwnBitForBit) {
  const Field field = MakeField("ref_field");
  EXPECT_EQ(field.archive["runs"].size(), 6u);
  const std::string copy = FreshDir("ref_copy");
  results::MaterializeArchive(field.archive, copy);
  const auto spec = results::ReadReportSpec(field.dir);
  const auto original = results::ReadRuns(field.dir, spec);
  const auto archived = results::ReadRuns(copy, results::ReadReportSpec(copy));
  ASSERT_EQ(original.size(), archived.size());
  for (size_t i = 0; i < original.size(); ++i) {
    ASSERT_EQ(original[i].best_feasible.size(), archived[i].best_feasible.size());
    for (size_t e = 0; e < original[i].best_feasible.size(); ++e) {
      const double a = original[i].best_feasible[e], b = archived[i].best_feasible[e];
      EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << i << " " << e;
    }
    EXPECT_EQ(original[i].final_best_feasible, archived[i].final_best_feasible);
  }
  EXPECT_EQ(results::RankedTable(spec, original), results::RankedTable(spec, archived));
  // An archived run's folder holds run.json, best.json and its best-so-far trace.
  const std::string run = results::RunFolder(copy, "cmaes", 1);
  for (const char* f : {"run.json", "best.json", "best_so_far.csv"})
    EXPECT_TRUE(fs::exists(run + "/" + f)) << f;
  EXPECT_EQ(results::ReadRecordJson(run + "/run.json")["trace"], "best_so_far");
  // Into a folder that holds files: refused, nothing overwritten.
  EXPECT_THROW(results::MaterializeArchive(field.archive, field.dir), InputError);
}

TEST(ReferenceCampaign, ANewOptimizerRunsAloneAndIsPlacedAmongTheField) {
  const Field field = MakeField("ref_field2");
  const std::string dir = FreshDir("ref_mine");
  const auto outcome =
      experiments::RunReferenceCampaign(field.file, Sphere(dir, {"xnes"}), nullptr);
  EXPECT_EQ(outcome.runs_executed, 3);  // xnes's 3 seeds only
  EXPECT_EQ(outcome.report.optimizers, (std::vector<std::string>{"cmaes", "random", "xnes"}));
  // xnes's runs are those of a campaign of xnes alone, bit for bit.
  const std::string alone = FreshDir("ref_alone");
  const auto solo = experiments::RunCampaign(Sphere(alone, {"xnes"}));
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const auto a =
        results::ReadRun(results::RunFolder(dir, "xnes", seed), outcome.report, "xnes", seed);
    const auto b =
        results::ReadRun(results::RunFolder(alone, "xnes", seed), solo.report, "xnes", seed);
    EXPECT_EQ(a.best_feasible, b.best_feasible) << seed;
  }
  // The field's rows are the field's own.
  const auto field_spec = results::ReadReportSpec(field.dir);
  std::vector<results::RunRecord> field_rows;
  for (const auto& r : outcome.runs)
    if (r.optimizer != "xnes") field_rows.push_back(r);
  EXPECT_EQ(results::RankedTable(field_spec, field_rows),
            results::RankedTable(field_spec, results::ReadRuns(field.dir, field_spec)));
  // The same command resumes: nothing is rerun.
  EXPECT_EQ(experiments::RunReferenceCampaign(field.file, Sphere(dir, {"xnes"})).runs_executed, 0);
}

TEST(ReferenceCampaign, AnotherConfigurationIsRefusedNamingTheDifferenceAndNothingIsWritten) {
  const Field field = MakeField("ref_field3");
  const std::string dir = FreshDir("ref_refused");
  auto spec = Sphere(dir, {"xnes"});
  spec.budget = 50;
  try {
    experiments::RunReferenceCampaign(field.file, spec);
    FAIL() << "another budget was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "budget");
    EXPECT_EQ(e.value(), "50");
    EXPECT_EQ(e.expected(), "40");
    EXPECT_NE(std::string(e.what()).find("differs from reference 'ref_field3'"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));
  spec = Sphere(dir, {"xnes"});
  spec.seeds = 2;
  EXPECT_THROW(experiments::RunReferenceCampaign(field.file, spec), InputError);
  spec = Sphere(dir, {"cmaes"});
  spec.settings = {{"cmaes.sigma0", "0.2"}};  // a field optimizer with other options
  EXPECT_THROW(experiments::RunReferenceCampaign(field.file, spec), InputError);
  EXPECT_FALSE(fs::exists(dir));
  // A folder that holds another campaign is not this field's.
  const std::string other = FreshDir("ref_other");
  experiments::RunCampaign(Sphere(other, {"random"}));
  EXPECT_THROW(experiments::RunReferenceCampaign(field.file, Sphere(other, {"xnes"})), InputError);
  EXPECT_THROW(results::ReadReferenceField("no-such-field"), InputError);
}

TEST(ReferenceCheck, RerunsAreIdenticalAndAMovedNumberIsFound) {
  Field field = MakeField("ref_field4");
  const auto same = experiments::CheckReferenceRuns(field.archive, {"cmaes", "random"}, 2, 2,
                                                    FreshDir("ref_check"));
  ASSERT_EQ(same.size(), 4u);
  for (const auto& r : same) EXPECT_TRUE(r.identical) << r.optimizer << " " << r.difference;
  // One archived value moved by one unit in the last place: the check fails on that run alone.
  for (auto& run : field.archive["runs"]) {
    if (run["optimizer"] == "cmaes" && run["seed"] == 2) {
      const double v = run["best_so_far"].back()[1].get<double>();
      run["best_so_far"].back()[1] = std::nextafter(v, 1e300);
    }
  }
  const auto moved =
      experiments::CheckReferenceRuns(field.archive, {"cmaes"}, 2, 2, FreshDir("ref_check2"));
  ASSERT_EQ(moved.size(), 2u);
  EXPECT_TRUE(moved[0].identical);
  EXPECT_FALSE(moved[1].identical);
  EXPECT_NE(moved[1].difference.find("best-so-far"), std::string::npos) << moved[1].difference;
  EXPECT_THROW(experiments::CheckReferenceRuns(field.archive, {"xnes"}, 1, 1, FreshDir("c3")),
               InputError);
  EXPECT_THROW(experiments::CheckReferenceRuns(field.archive, {"cmaes"}, 4, 1, FreshDir("c4")),
               InputError);
}

TEST(BestSoFar, ADamagedTraceIsARecordErrorNamingTheLine) {
  const std::string dir = FreshDir("ref_trace");
  fs::create_directories(dir);
  const std::string path = dir + "/best_so_far.csv";
  std::ofstream(path) << results::BestSoFarCsv({{1, 0.5}, {4, 0.25}});
  const auto best = results::ReadBestSoFar(path, 6);
  ASSERT_EQ(best.size(), 6u);
  EXPECT_EQ(best[0], 0.5);
  EXPECT_EQ(best[2], 0.5);
  EXPECT_EQ(best[3], 0.25);
  EXPECT_EQ(best[5], 0.25);
  std::ofstream(path) << "evaluation,best_feasible\n3,0.5\n2,0.4\n";
  try {
    results::ReadBestSoFar(path, 6);
    FAIL() << "an evaluation out of order was read";
  } catch (const results::RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
  }
  EXPECT_EQ(results::BestSoFarChanges({std::nan(""), 0.1, 0.1, 0.3}),
            (std::vector<std::pair<long, double>>{{2, 0.1}, {4, 0.3}}));
}

}  // namespace
