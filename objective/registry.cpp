#include "objective/registry.hpp"

#include <stdexcept>

#include "objective/gait2_problem.hpp"
#include "objective/input_error.hpp"
#include "objective/robust_gait2_problem.hpp"
#include "objective/robust_problem.hpp"
#include "objective/test_functions.hpp"

namespace gaitopt::objective {

namespace {

// Targets of the gait's fitness (the manual gait scores 0.2 on the nominal robot, the paper's
// Table 2 gait 0.171) and of the test functions' distance to the optimum.
const std::vector<double> kGaitTargets{0.25, 0.3, 0.35, 0.4};
const std::vector<double> kTestTargets{1, 1e-2, 1e-4, 1e-8};

std::unique_ptr<Problem> MakeGait2(const ObjectiveSpec& spec) {
  try {
    // With objective.robust: the objectives folded over the instances.
    if (spec.gait.suite.robust != RobustMode::kNone)
      return std::make_unique<RobustGait2Problem>(spec.gait);
    return std::make_unique<Gait2Problem>(spec.gait);
  } catch (const InputError&) {
    throw;
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());
  }
}

std::unique_ptr<Problem> MakeCalibration(const ObjectiveSpec& spec) {
  if (!spec.calibration)
    throw InputError("objective", "", "", "objective calibration without its fit and targets");
  return std::make_unique<CalibrationProblem>(spec.gait, spec.calibration->fit,
                                              spec.calibration->targets);
}

ObjectiveEntry TestEntry(TestFunction function, std::string summary) {
  ObjectiveEntry e;
  e.name = TestFunctionName(function);
  e.summary = std::move(summary);
  e.min_dimension = function == TestFunction::kRosenbrock ? 2 : 1;
  e.default_targets = kTestTargets;
  e.make = [function](const ObjectiveSpec& spec) {
    return std::make_unique<TestProblem>(function, spec.dimension);
  };
  return e;
}

std::vector<ObjectiveEntry> MakeTable() {
  std::vector<ObjectiveEntry> table;
  ObjectiveEntry gait;
  gait.name = "gait";
  gait.summary = "the paper's gait fitness (eqs. 2-4) with the height constraint, maximized";
  gait.dimension = kGaitDimension;
  gait.walks = gait.instances = gait.robust = true;
  gait.default_targets = kGaitTargets;
  gait.make = [](const ObjectiveSpec& spec) -> std::unique_ptr<Problem> {
    return MakeGaitObjective(spec.gait);
  };
  table.push_back(gait);
  ObjectiveEntry gait2 = gait;
  gait2.name = "gait2";
  gait2.summary = "distance (maximized) against sway (minimized), with the height constraint";
  gait2.objectives = 2;
  gait2.make = MakeGait2;
  table.push_back(gait2);
  table.push_back(TestEntry(TestFunction::kSphere, "sum of squares, optimum at x = 0.75"));
  table.push_back(TestEntry(TestFunction::kEllipsoid, "ill-conditioned ellipsoid (1e6)"));
  table.push_back(TestEntry(TestFunction::kRosenbrock, "Rosenbrock's valley"));
  table.push_back(TestEntry(TestFunction::kRastrigin, "Rastrigin's multimodal function"));
  table.push_back(TestEntry(TestFunction::kSleep, "sphere that sleeps 20 ms per evaluation"));
  ObjectiveEntry calibration;
  calibration.name = "calibration";
  calibration.summary = "the loss of sim.* settings against measured walks (system identification)";
  calibration.listed = false;
  calibration.make = MakeCalibration;
  table.push_back(calibration);
  return table;
}

}  // namespace

const std::vector<ObjectiveEntry>& Objectives() {
  static const std::vector<ObjectiveEntry> table = MakeTable();
  return table;
}

const ObjectiveEntry* FindObjective(const std::string& name) {
  for (const auto& e : Objectives())
    if (e.name == name) return &e;
  return nullptr;
}

std::string ListedObjectives() {
  std::vector<std::string> names;
  for (const auto& e : Objectives())
    if (e.listed) names.push_back(e.name);
  std::string text;
  for (size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text;
}

const ObjectiveEntry& ObjectiveNamed(const std::string& name) {
  const ObjectiveEntry* e = FindObjective(name);
  if (!e || !e->listed)
    throw InputError("objective", "", "",
                     "objective '" + name + "' is unknown: expected " + ListedObjectives());
  return *e;
}

}  // namespace gaitopt::objective
