// The objective registry: every listed objective builds the problem its entry describes, and
// what an objective supports is read from the entry, not from its name.
#include <gtest/gtest.h>

#include <set>

#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"
#include "objective/registry.hpp"

namespace gaitopt::objective {
namespace {

// Short walks: the registry's facts do not depend on the walk's length.
const Settings kShortWalk{{"sim.step_time", "0.1"}, {"sim.settle_time", "0.1"}};

TEST(ObjectiveRegistry, EveryListedObjectiveBuildsTheProblemItsEntryDescribes) {
  std::set<std::string> names;
  for (const ObjectiveEntry& entry : Objectives()) {
    EXPECT_TRUE(names.insert(entry.name).second) << entry.name << " is listed twice";
    EXPECT_FALSE(entry.summary.empty()) << entry.name;
    if (!entry.listed) continue;
    const ObjectiveSpec spec =
        ResolveObjective(entry.name, std::nullopt, entry.walks ? kShortWalk : Settings{}, nullptr);
    const auto problem = MakeProblem(spec);
    EXPECT_EQ(problem->Name(), entry.name);
    EXPECT_EQ(problem->Dimension(), entry.dimension ? entry.dimension : kDefaultTestDimension);
    EXPECT_EQ(problem->NumObjectives(), entry.objectives) << entry.name;
    EXPECT_EQ(spec.objectives, entry.objectives) << entry.name;
    // A walking objective records its settings and decodes its points; a test function neither.
    EXPECT_EQ(!problem->RecordedSettings().empty(), entry.walks) << entry.name;
    EXPECT_EQ(!problem->Decoded(problem->Centre()).is_null(), entry.walks) << entry.name;
    EXPECT_FALSE(entry.default_targets.empty()) << entry.name;
  }
  EXPECT_EQ(names.size(), 8u);
}

TEST(ObjectiveRegistry, AnUnknownNameIsRefusedWithTheListedNames) {
  try {
    ObjectiveNamed("gate");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "objective 'gate' is unknown: expected gait, gait2, sphere, ellipsoid, "
                 "rosenbrock, rastrigin or sleep");
  }
  // calibration is built by RunCalibrate, never named on a command line.
  ASSERT_NE(FindObjective("calibration"), nullptr);
  EXPECT_FALSE(FindObjective("calibration")->listed);
  EXPECT_THROW(ResolveObjective("calibration", std::nullopt, {}, nullptr), InputError);
}

TEST(ObjectiveRegistry, CapabilitiesDecideWhatASettingMayAskFor) {
  // gait and gait2 take a robust mode (gait2 folds each objective over the instances).
  EXPECT_TRUE(ObjectiveNamed("gait").robust);
  EXPECT_TRUE(ObjectiveNamed("gait2").robust);
  Settings robust = kShortWalk;
  robust.emplace_back("objective.robust", "mean");
  robust.emplace_back("objective.instances", "2");
  EXPECT_NO_THROW(ResolveObjective("gait", std::nullopt, robust, nullptr));
  const auto two =
      ObjectiveNamed("gait2").make(ResolveObjective("gait2", std::nullopt, robust, nullptr));
  EXPECT_EQ(two->Name(), "gait2");
  EXPECT_EQ(two->ObjectiveNames(),
            (std::vector<std::string>{"robust_distance_m", "robust_sway_m"}));
  // A test function's dimension is the caller's, at least its entry's minimum.
  EXPECT_EQ(ObjectiveNamed("rosenbrock").min_dimension, 2);
  EXPECT_THROW(ResolveObjective("rosenbrock", 1, {}, nullptr), InputError);
  EXPECT_EQ(ResolveObjective("sphere", 3, {}, nullptr).dimension, 3);
  // A walking objective's dimension is fixed.
  EXPECT_THROW(ResolveObjective("gait", 10, {}, nullptr), InputError);
  EXPECT_EQ(ObjectiveNamed("gait").default_targets, (std::vector<double>{0.25, 0.3, 0.35, 0.4}));
  EXPECT_EQ(ObjectiveNamed("rastrigin").default_targets,
            (std::vector<double>{1, 1e-2, 1e-4, 1e-8}));
}

}  // namespace
TEST(ReferenceLines, TheManualGaitsValueWhereItNormalizesAndNoLineElsewhere) {
  // The manual walk is eq. (2)'s normalizer: f_d = (1 - k_dl) / (k_du - k_dl) = 0 and
  // f_s = 1 - (1 - k_sl) / (k_su - k_sl) = 2/3 at the paper's scales, so f = 0.3 * 2/3 = 0.2.
  const auto paper = ReferenceLines("gait", kShortWalk);
  ASSERT_EQ(paper.size(), 1u);
  EXPECT_EQ(paper[0].label, "manual gait (Table 1)");
  EXPECT_NEAR(paper[0].value, 0.2, 1e-15);
  // Another weight moves it: w = 0.5 gives 0.5 * 2/3.
  const auto weighted = ReferenceLines("gait", {{"objective.distance_weight", "0.5"}});
  ASSERT_EQ(weighted.size(), 1u);
  EXPECT_NEAR(weighted[0].value, 1.0 / 3.0, 1e-15);
  // Another robot, a robust fold, two objectives, a test function: no record holds the value.
  EXPECT_TRUE(ReferenceLines("gait", {{"objective.instance", "3"}}).empty());
  EXPECT_TRUE(ReferenceLines("gait", {{"objective.robust", "mean"}}).empty());
  EXPECT_TRUE(ReferenceLines("gait2", {}).empty());
  EXPECT_TRUE(ReferenceLines("sphere", {}).empty());
  EXPECT_THROW(ReferenceLines("gait", {{"objective.distance_weight", "2"}}), InputError);
}

}  // namespace gaitopt::objective
