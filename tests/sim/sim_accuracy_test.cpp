#include <gtest/gtest.h>

#include <cmath>

#include "objective/gait_encoding.hpp"
#include "sim/walk.hpp"

namespace gaitopt::sim {
namespace {

// The default step (solver, dt) must agree with the exact solver at a 4x smaller step on the
// distance and sway of `gait` within 5 % (the servo loop period stays the same).
void ExpectDefaultStepWithin5PercentOfQuarterStep(const Gait& gait) {
  const SimSettings fast;
  SimSettings reference = fast;
  reference.solver = Solver::kExact;
  reference.dt = fast.dt / 4;
  const WalkResult a = SimulateWalk(RobotSpec{}, fast, gait);
  const WalkResult b = SimulateWalk(RobotSpec{}, reference, gait);
  ASSERT_EQ(a.failure, Failure::kNone);
  ASSERT_EQ(b.failure, Failure::kNone);
  std::printf("distance %.5f vs %.5f m, sway %.5f vs %.5f m\n", a.distance_m, b.distance_m,
              a.sway_m, b.sway_m);
  EXPECT_LT(std::abs(a.distance_m - b.distance_m), 0.05 * std::abs(b.distance_m));
  EXPECT_LT(std::abs(a.sway_m - b.sway_m), 0.05 * b.sway_m);
}

TEST(SimAccuracy, DefaultStepWithin5PercentOfExactSolverAtQuarterStepOnManualGait) {
  ExpectDefaultStepWithin5PercentOfQuarterStep(objective::ManualGait());
}

TEST(SimAccuracy, DefaultStepWithin5PercentOfExactSolverAtQuarterStepOnTable2Gait) {
  ExpectDefaultStepWithin5PercentOfQuarterStep(objective::PaperOptimizedGait());
}

}  // namespace
}  // namespace gaitopt::sim
