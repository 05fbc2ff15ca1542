// Named variants (NAME=BASE): a base run under another name with its own options, beside the base,
// in campaigns, on resume and against a reference field; names and options refused in words.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_util.hpp"
#include "experiments/campaign.hpp"
#include "experiments/reference_campaign.hpp"
#include "objective/input_error.hpp"
#include "optimizers/registry.hpp"
#include "results/manifest.hpp"
#include "results/record_json.hpp"
#include "results/reference_archive.hpp"
#include "results/run_folder.hpp"

namespace {

namespace fs = std::filesystem;
namespace experiments = gaitopt::experiments;
namespace optimizers = gaitopt::optimizers;
namespace results = gaitopt::results;
using gaitopt::objective::InputError;
using gaitopt::testing_util::FreshDir;
using nlohmann::json;

experiments::CampaignSpec Sphere(const std::string& out, std::vector<std::string> optimizers,
                                 gaitopt::objective::Settings settings = {}) {
  experiments::CampaignSpec spec;
  spec.optimizers = std::move(optimizers);
  spec.settings = std::move(settings);
  spec.budget = 40;
  spec.seeds = 2;
  spec.objective = "sphere";
  spec.dimension = 4;
  spec.out = out;
  spec.threads = 2;
  spec.command = {"variant_test"};
  return spec;
}

json RunJson(const std::string& out, const std::string& optimizer, int seed) {
  return results::ReadRecordJson(fs::path(results::RunFolder(out, optimizer, seed)) / "run.json");
}

// The message of the InputError that `f` throws ("" when it throws none).
template <typename F>
std::string Refusal(F f, std::string* field = nullptr) {
  try {
    f();
  } catch (const InputError& e) {
    if (field) *field = e.field();
    return e.what();
  }
  return "";
}

TEST(OptimizerSpec, ParsesNameAndBaseAndRefusesBadNamesInWords) {
  const auto plain = optimizers::ParseOptimizerSpec("cmaes");
  EXPECT_EQ(plain.name, "cmaes");
  EXPECT_FALSE(plain.IsVariant());
  const auto variant = optimizers::ParseOptimizerSpec("tuned=pagmo.de");
  EXPECT_EQ(variant.name, "tuned");
  EXPECT_EQ(variant.base, "pagmo.de");
  EXPECT_EQ(variant.Text(), "tuned=pagmo.de");
  EXPECT_EQ(optimizers::ParseOptimizerSpec("v=ssga>ceres").base, "ssga>ceres");
  for (const std::string bad : {"=cmaes", "small=", "cmaes=xnes", "pagmo=cmaes", "chain=cmaes",
                                "a/b=cmaes", "a=b=cmaes", ".x=cmaes"}) {
    std::string field;
    const std::string message = Refusal([&] { optimizers::ParseOptimizerSpec(bad); }, &field);
    EXPECT_NE(message.find("'" + bad + "'"), std::string::npos) << bad << ": " << message;
    EXPECT_NE(message.find("expected"), std::string::npos) << message;
    EXPECT_EQ(field, "optimizers") << bad;
  }
}

TEST(OptimizerSpec, SettingsOfAVariantReachItsBaseOnlyAndAreRecordedUnderItsName) {
  const optimizers::OptionValues settings = {
      {"small.sigma0", "0.1"}, {"cmaes.sigma0", "0.4"}, {"v.chain.split", "0.25"}};
  const auto small = optimizers::ParseOptimizerSpec("small=cmaes");
  EXPECT_EQ(optimizers::SettingsFor(small, settings),
            (optimizers::OptionValues{{"cmaes.sigma0", "0.1"}}));
  const auto chain = optimizers::ParseOptimizerSpec("v=ssga>ceres");
  EXPECT_EQ(optimizers::SettingsFor(chain, settings),
            (optimizers::OptionValues{{"chain.split", "0.25"}}));
  EXPECT_EQ(optimizers::RecordedOptions(small, {{"cmaes.sigma0", "0.1"}}),
            (optimizers::OptionValues{{"small.sigma0", "0.1"}}));
  EXPECT_EQ(optimizers::RecordedOptions(chain, {{"chain.split", "0.25"}, {"ssga.population", "9"}}),
            (optimizers::OptionValues{{"v.chain.split", "0.25"}, {"v.ssga.population", "9"}}));
  // A bad option of a variant is said with the variant's key.
  std::string field;
  const std::string message = Refusal(
      [&] {
        optimizers::MakeOptimizer(small, {{"small.sigma0", "-1"}});
      },
      &field);
  EXPECT_EQ(field, "small.sigma0");
  EXPECT_EQ(message.rfind("small.sigma0", 0), 0u) << message;
  EXPECT_EQ(message.find("cmaes.sigma0"), std::string::npos) << message;
  EXPECT_NE(Refusal([&] {
              optimizers::MakeOptimizer(small, {{"small.nope", "1"}});
            }).find("small.nope"),
            std::string::npos);
}

TEST(Variant, RunsItsBaseWithItsOptionsBesideTheBaseAndEqualsTheBaseSoConfigured) {
  const std::string out = FreshDir("variant_campaign");
  const auto outcome =
      experiments::RunCampaign(Sphere(out, {"cmaes", "small=cmaes"}, {{"small.sigma0", "0.05"}}));
  EXPECT_EQ(outcome.runs_executed, 4);
  const json config = results::ReadManifest(out)["config"];
  EXPECT_EQ(config["optimizers"], json({"cmaes", "small"}));
  EXPECT_EQ(config["variants"], json({{"small", "cmaes"}}));
  EXPECT_EQ(config["optimizer_options"]["small"]["small.sigma0"], "0.05");
  EXPECT_NE(config["optimizer_options"]["cmaes"]["cmaes.sigma0"], "0.05");
  const json run = RunJson(out, "small", 1);
  EXPECT_EQ(run["optimizer"], "small");
  EXPECT_EQ(run["base"], "cmaes");
  EXPECT_EQ(run["options"]["small.sigma0"], "0.05");
  EXPECT_FALSE(RunJson(out, "cmaes", 1).contains("base"));
  EXPECT_EQ(results::ReadReportSpec(out).variants.at("small"), "cmaes");

  // The variant's runs are cmaes' runs at sigma0 0.05, bit for bit; the plain cmaes' are not.
  const std::string alone = FreshDir("variant_alone");
  experiments::RunCampaign(Sphere(alone, {"cmaes"}, {{"cmaes.sigma0", "0.05"}}));
  for (int seed : {1, 2}) {
    EXPECT_EQ(RunJson(out, "small", seed)["best_value"],
              RunJson(alone, "cmaes", seed)["best_value"]);
    EXPECT_NE(RunJson(out, "cmaes", seed)["best_value"],
              RunJson(alone, "cmaes", seed)["best_value"]);
  }
}

TEST(Variant, ResumesAndRefusesAChangedOptionOrBaseNamingIt) {
  const std::string out = FreshDir("variant_resume");
  const auto spec = Sphere(out, {"cmaes", "small=cmaes"}, {{"small.sigma0", "0.05"}});
  experiments::RunCampaign(spec);
  const auto again = experiments::RunCampaign(spec);
  EXPECT_TRUE(again.resumed);
  EXPECT_EQ(again.runs_executed, 0);

  const std::string option = Refusal([&] {
    experiments::RunCampaign(Sphere(out, {"cmaes", "small=cmaes"}, {{"small.sigma0", "0.2"}}));
  });
  EXPECT_NE(option.find("small.sigma0"), std::string::npos) << option;
  const std::string base = Refusal([&] {
    experiments::RunCampaign(Sphere(out, {"cmaes", "small=xnes"}));
  });
  EXPECT_NE(base.find("small"), std::string::npos) << base;
  EXPECT_NE(base.find("xnes"), std::string::npos) << base;

  // Extending the campaign with a second variant keeps every recorded run.
  auto extended = Sphere(out, {"cmaes", "small=cmaes", "big=cmaes"},
                         {{"small.sigma0", "0.05"}, {"big.sigma0", "0.6"}});
  extended.extend = true;
  const auto outcome = experiments::RunCampaign(extended);
  EXPECT_EQ(outcome.runs_executed, 2);
  EXPECT_EQ(outcome.extended_with, std::vector<std::string>{"big"});
}

TEST(Variant, AChainIsABaseAndAVariantsOptionsAreItsAlone) {
  const std::string out = FreshDir("variant_chain");
  experiments::RunCampaign(Sphere(out, {"random>cmaes", "v=random>cmaes"},
                                  {{"v.chain.split", "0.25"}, {"chain.split", "0.75"}}));
  const json options = results::ReadManifest(out)["config"]["optimizer_options"];
  EXPECT_EQ(options["v"]["v.chain.split"], "0.25");
  EXPECT_EQ(options["random>cmaes"]["chain.split"], "0.75");
  // A setting for a name that is not in the list is refused.
  const std::string message = Refusal([&] {
    experiments::ResolveCampaign(
        Sphere(FreshDir("variant_unused"), {"cmaes", "small=cmaes"}, {{"big.sigma0", "0.1"}}));
  });
  EXPECT_NE(message.find("big.sigma0"), std::string::npos) << message;
}

TEST(Variant, AgainstAReferenceFieldAVariantJoinsAndAFieldOptimizerIsSaidToBeThere) {
  const std::string field_dir = FreshDir("variant_field");
  experiments::RunCampaign(Sphere(field_dir, {"cmaes", "random"}));
  const std::string file = field_dir + ".json";
  { std::ofstream(file) << results::ArchiveCampaign(field_dir, "vfield", "test").dump(); }
  // A variant of a field optimizer: a new entry, its runs alone.
  const std::string out = FreshDir("variant_against");
  const auto placed = experiments::RunReferenceCampaign(
      file, Sphere(out, {"small=cmaes"}, {{"small.sigma0", "0.05"}}));
  EXPECT_EQ(placed.runs_executed, 2);
  EXPECT_EQ(placed.report.optimizers, (std::vector<std::string>{"cmaes", "random", "small"}));
  EXPECT_TRUE(placed.in_reference.empty());
  EXPECT_EQ(placed.reference, "vfield");
  const auto spec = results::ReadReportSpec(out);
  EXPECT_EQ(spec.reference, "vfield");
  EXPECT_EQ(spec.reference_optimizers, (std::vector<std::string>{"cmaes", "random"}));
  EXPECT_EQ(spec.reference_runs, 4);

  // The field's own optimizer with its options: nothing runs, and the outcome says so.
  const auto there =
      experiments::RunReferenceCampaign(file, Sphere(FreshDir("variant_there"), {"cmaes"}));
  EXPECT_EQ(there.runs_executed, 0);
  EXPECT_EQ(there.in_reference, std::vector<std::string>{"cmaes"});

  // With other options: refused, pointing at a variant.
  const std::string other = FreshDir("variant_other");
  std::string field;
  const std::string message = Refusal(
      [&] {
        experiments::RunReferenceCampaign(file,
                                          Sphere(other, {"cmaes"}, {{"cmaes.sigma0", "0.05"}}));
      },
      &field);
  EXPECT_EQ(field, "optimizers");
  EXPECT_NE(message.find("variant"), std::string::npos) << message;
  EXPECT_NE(message.find("NAME=cmaes"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(results::ManifestPath(other)));
}

// The registry under concurrent registration (run under ThreadSanitizer by the `parallel`
// label): one thread registers 40 optimizers while another lists the registry, parses variants
// and builds optimizers; every registration is then listed once and a listing taken before it
// is unchanged by it.
TEST(Registry, RegistrationOnAnotherThreadRacesWithNoLookup) {
  std::atomic<bool> done{false};
  std::atomic<long> lookups{0};
  std::thread reader([&] {
    while (!done) {
      const std::vector<optimizers::OptimizerEntry> listed = optimizers::Registry();
      const size_t before = listed.size();
      optimizers::MakeOptimizer(optimizers::ParseOptimizerSpec("v=random"), {});
      EXPECT_EQ(listed.size(), before);
      ++lookups;
    }
  });
  while (lookups == 0) std::this_thread::yield();  // the reader is running
  for (int i = 0; i < 40; ++i) {
    optimizers::RegisterOptimizer(
        {"race_" + std::to_string(i), "a registration race", {}},
        [](const optimizers::OptionValues&) { return optimizers::MakeOptimizer("random", {}); });
  }
  done = true;
  reader.join();
  EXPECT_GT(lookups.load(), 0);
  int listed = 0;
  for (const auto& entry : optimizers::Registry()) listed += entry.name.rfind("race_", 0) == 0;
  EXPECT_EQ(listed, 40);
  EXPECT_NE(optimizers::MakeOptimizer(optimizers::ParseOptimizerSpec("race_7"), {}), nullptr);
}

}  // namespace
