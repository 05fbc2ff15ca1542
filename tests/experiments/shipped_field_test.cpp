// The reference field that ships (data/reference/field.json.gz: the 15-seed field at budget 1,000
// on the default gait) is still what the code computes. Outside the `parallel` label: three
// full gait runs are seconds in a Release build but minutes under ThreadSanitizer.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"
#include "experiments/reference_campaign.hpp"
#include "experiments/suite.hpp"
#include "results/reference_archive.hpp"

namespace {

namespace experiments = gaitopt::experiments;
namespace results = gaitopt::results;
using gaitopt::testing_util::FreshDir;

// The leader's, the paper GA's and CMA-ES's runs of the first seed, rerun from scratch, equal
// their archived records bit for bit (evaluations, best-so-far trace, best.json, termination).
// A change to the model or to one of these optimizers that moves a number fails here until the
// archive is regenerated (docs/analysis.md, "The shipped field", says how).
TEST(ShippedField, ASampleOfItsArchivedRunsRerunsBitForBit) {
  const nlohmann::json field = results::ReadReferenceField("field");
  EXPECT_EQ(field["manifest"]["config"]["budget"], 1000);
  EXPECT_EQ(field["manifest"]["config"]["seeds"], 15);
  EXPECT_EQ(field["manifest"]["config"]["objective"], "gait");
  const auto reruns = experiments::CheckReferenceRuns(field, {"xnes", "ssga", "cmaes"}, 1, 2,
                                                      FreshDir("shipped_field_check"));
  ASSERT_EQ(reruns.size(), 3u);
  for (const auto& r : reruns) EXPECT_TRUE(r.identical) << r.optimizer << ": " << r.difference;
}

// Every other field of the shipped suite: xnes' first run reruns bit for bit (one run per field,
// seconds in a Release build), and each problem says why it is in the suite.
TEST(ShippedSuite, EveryFieldReadsAndASampleOfItsRunsRerunsBitForBit) {
  const experiments::SuiteDefinition suite = experiments::ReadSuite("gait");
  ASSERT_GE(suite.problems.size(), 2u);
  EXPECT_EQ(suite.problems[0].reference, "field");
  for (const auto& problem : suite.problems) {
    if (problem.reference == "field") continue;  // above
    const nlohmann::json field = results::ReadReferenceField(problem.reference);
    EXPECT_EQ(field["manifest"]["config"]["seeds"], 15) << problem.name;
    EXPECT_FALSE(problem.reason.empty()) << problem.name;
    const long budget = field["manifest"]["config"]["budget"].get<long>();
#if defined(__SANITIZE_ADDRESS__)
    // A longer field's run takes about 45 s here and ten times that under AddressSanitizer: the
    // release suite reruns it, the sanitizer stage checks the 1,000-evaluation fields.
    if (budget > 1000) continue;
#endif
    EXPECT_GE(budget, 1000) << problem.name;
    const auto reruns = experiments::CheckReferenceRuns(field, {"xnes"}, 1, 2,
                                                        FreshDir("shipped_suite_" + problem.name));
    ASSERT_EQ(reruns.size(), 1u) << problem.name;
    for (const auto& r : reruns)
      EXPECT_TRUE(r.identical) << problem.name << ": " << r.optimizer << ": " << r.difference;
  }
}

}  // namespace
