// The MPI pool's wire format: every message round-trips exactly, a damaged one is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mpi/mpi_wire.hpp"
#include "objective/gait_encoding.hpp"
#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"

namespace gaitopt::mpi {
namespace {

std::vector<char> Bytes(const Buffer& b) { return b.Bytes(); }

objective::Evaluation SomeEvaluation() {
  objective::Evaluation e;
  e.value = std::numeric_limits<double>::quiet_NaN();
  e.penalized = -0.125;
  e.feasible = false;
  e.constraints = {0.5, -1e-300};
  e.metrics = {1, 2, 3.25};
  e.failure = "exploded";
  e.infeasible_reason = "min height 0.01 < 0.02";
  return e;
}

TEST(MpiCodecTest, TaskRoundTripsEveryBit) {
  const TaskMessage task{0x0123456789abcdefull, 7, {0, 0.1, 1, 5e-324}};
  const TaskMessage back = DecodeTask(Bytes(EncodeTask(task)));
  EXPECT_EQ(back.key, task.key);
  EXPECT_EQ(back.problem, 7);
  EXPECT_EQ(back.x, task.x);
  EXPECT_TRUE(DecodeTask(Bytes(EncodeTask({1, 2, {}}))).x.empty());
}

TEST(MpiCodecTest, ResultAndErrorRoundTrip) {
  const objective::Evaluation e = SomeEvaluation();
  const Answer a = DecodeAnswer(kResult, Bytes(EncodeResult(42, e)));
  EXPECT_EQ(a.key, 42u);
  ASSERT_TRUE(a.ok);
  EXPECT_TRUE(std::isnan(a.evaluation.value));
  EXPECT_EQ(a.evaluation.penalized, -0.125);
  EXPECT_FALSE(a.evaluation.feasible);
  EXPECT_EQ(a.evaluation.constraints, e.constraints);
  EXPECT_EQ(a.evaluation.metrics, e.metrics);
  EXPECT_EQ(a.evaluation.failure, "exploded");
  EXPECT_EQ(a.evaluation.infeasible_reason, e.infeasible_reason);
  const Answer error = DecodeAnswer(kError, Bytes(EncodeError(9, "no such problem")));
  EXPECT_EQ(error.key, 9u);
  EXPECT_FALSE(error.ok);
  EXPECT_EQ(error.error, "no such problem");
}

TEST(MpiCodecTest, StartForgetAndProblemRoundTrip) {
  EXPECT_EQ(DecodeStart(Bytes(EncodeStart(3))), 3);
  EXPECT_EQ(DecodeForget(Bytes(EncodeForget(11))), 11);
  objective::Settings rest;
  const objective::ObjectiveSpec gait = objective::ResolveObjective(
      "gait", std::nullopt, {{"sim.friction", "0.8"}, {"objective.angle_range", "0.5"}}, &rest);
  const ProblemMessage m = DecodeProblem(Bytes(EncodeProblem(5, gait)));
  EXPECT_EQ(m.id, 5);
  EXPECT_EQ(m.name, "gait");
  EXPECT_EQ(m.dimension, 65);
  EXPECT_EQ(m.settings, gait.settings_text);
}

TEST(MpiCodecTest, ProblemIsRebuiltWithTheSameValues) {
  objective::Settings rest;
  const objective::ObjectiveSpec spec = objective::ResolveObjective("rastrigin", 4, {}, &rest);
  const auto original = objective::MakeProblem(spec);
  const auto rebuilt = ProblemBuilder().Build(DecodeProblem(Bytes(EncodeProblem(0, spec))));
  ASSERT_EQ(rebuilt->Name(), "rastrigin");
  ASSERT_EQ(rebuilt->Dimension(), 4);
  const std::vector<double> x{0.1, 0.2, 0.3, 0.9};
  EXPECT_EQ(rebuilt->Evaluate(x).value, original->Evaluate(x).value);
}

// Equal entry by entry, NaN equal to NaN.
bool Same(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  return true;
}

// Fast walks: the values are compared bit for bit, not judged.
const objective::Settings kFast = {{"sim.step_time", "0.1"}, {"sim.settle_time", "0.1"}};

TEST(MpiCodecTest, CalibrationIsRebuiltWithTheSameValues) {
  objective::ObjectiveSpec spec;
  spec.name = "calibration";
  spec.dimension = 2;
  spec.gait = objective::GaitSettingsFrom(kFast, nullptr);
  spec.settings_text = kFast;
  objective::Targets targets;
  objective::TargetQuantity distance{"distance_m", 0.1, std::nullopt, std::nullopt, 0.01, 1};
  objective::TargetQuantity sway{"sway_m", std::nullopt, std::nullopt, 0.05, 0.01, 0.5};
  targets.gaits.push_back({"manual", objective::ManualGait(), {}, {distance, sway}});
  std::vector<double> genome = objective::ManualGenome(spec.gait.encoding);
  genome[3] = 0.3;
  targets.gaits.push_back({"g.json", std::nullopt, genome, {distance}});
  targets.robot.push_back({"total_mass_kg", std::nullopt, 0.5, 2.0, 0.1, 1});
  targets.source = {{"gaits", nlohmann::json::array()}};
  // A step check other than the default, so the rebuilt loss must carry it.
  targets.step_check.divisor = 2;
  targets.step_check.tolerance = 0.1;
  targets.step_check.weight = 0.5;
  targets.step_check.floor_m = 0.02;
  spec.calibration = objective::CalibrationObjective{
      {{"sim.friction", 0.5, 1.5, false}, {"sim.servo_max_torque", 0.1, 1.0, true}}, targets};
  const auto original = objective::MakeProblem(spec);
  const ProblemMessage m = DecodeProblem(Bytes(EncodeProblem(3, spec)));
  const auto rebuilt = ProblemBuilder().Build(m);
  ASSERT_EQ(rebuilt->Name(), "calibration");
  ASSERT_EQ(rebuilt->Dimension(), 2);
  EXPECT_EQ(rebuilt->MetricNames(), original->MetricNames());
  const std::vector<double> x{0.3, 0.7};
  const objective::Evaluation a = original->Evaluate(x), b = rebuilt->Evaluate(x);
  EXPECT_EQ(a.value, b.value);
  EXPECT_TRUE(Same(a.metrics, b.metrics));
  // Without its description the calibration is refused, not guessed.
  ProblemMessage bare = m;
  bare.calibration = "{}";
  EXPECT_THROW(ProblemBuilder().Build(bare), objective::InputError);
}

TEST(MpiCodecTest, HeldOutRobotsShareOneManualWalkAndKeepTheirValues) {
  ProblemBuilder builder;
  const std::vector<double> x(65, 0.45);
  for (const char* instance : {"0", "1000000001", "1000000002"}) {
    objective::Settings kv = kFast;
    kv.emplace_back("objective.instance", instance);
    const objective::ObjectiveSpec spec =
        objective::ResolveObjective("gait", std::nullopt, kv, nullptr);
    const auto alone = objective::MakeProblem(spec);
    const auto rebuilt = builder.Build(DecodeProblem(Bytes(EncodeProblem(1, spec))));
    const objective::Evaluation a = alone->Evaluate(x), b = rebuilt->Evaluate(x);
    EXPECT_EQ(a.value, b.value) << instance;
    EXPECT_TRUE(Same(a.metrics, b.metrics)) << instance;
  }
}

TEST(MpiCodecTest, TruncatedMessagesAreRefused) {
  const std::vector<char> task = Bytes(EncodeTask({1, 2, {0.5, 0.25}}));
  for (std::size_t n = 0; n < task.size(); ++n) {
    EXPECT_THROW(DecodeTask(std::vector<char>(task.begin(), task.begin() + n)), std::runtime_error)
        << n << " bytes";
  }
  const std::vector<char> result = Bytes(EncodeResult(3, SomeEvaluation()));
  for (std::size_t n = 0; n < result.size(); ++n) {
    EXPECT_THROW(DecodeAnswer(kResult, std::vector<char>(result.begin(), result.begin() + n)),
                 std::runtime_error)
        << n << " bytes";
  }
  EXPECT_THROW(DecodeStart({}), std::runtime_error);
}

TEST(MpiCodecTest, ExtraBytesHugeLengthsAndBadFieldsAreRefused) {
  std::vector<char> task = Bytes(EncodeTask({1, 2, {0.5}}));
  task.push_back(0);
  EXPECT_THROW(DecodeTask(task), std::runtime_error);
  // A length field claiming 2^61 doubles: refused, not allocated.
  Buffer huge;
  huge.Put<std::uint64_t>(1);
  huge.Put<std::int32_t>(2);
  huge.Put<std::uint64_t>(std::uint64_t{1} << 61);
  EXPECT_THROW(DecodeTask(Bytes(huge)), std::runtime_error);
  Buffer long_string;
  long_string.Put<std::uint64_t>(1);
  long_string.Put<std::uint64_t>(~std::uint64_t{0});
  EXPECT_THROW(DecodeAnswer(kError, Bytes(long_string)), std::runtime_error);
  // The feasible flag is 0 or 1.
  std::vector<char> result = Bytes(EncodeResult(3, SomeEvaluation()));
  result[sizeof(std::uint64_t) + 2 * sizeof(double)] = 7;
  EXPECT_THROW(DecodeAnswer(kResult, result), std::runtime_error);
  // A problem whose spec is not JSON, and an answer under another tag.
  Buffer bad_spec;
  bad_spec.Put<std::int32_t>(0);
  bad_spec.PutString("{\"name\": ");
  EXPECT_THROW(DecodeProblem(Bytes(bad_spec)), std::runtime_error);
  EXPECT_THROW(DecodeAnswer(kTask, Bytes(EncodeResult(3, SomeEvaluation()))), std::runtime_error);
}

TEST(MpiCodecTest, AProblemMessageOfNoValidObjectiveIsRefusedByName) {
  Buffer b;
  b.Put<std::int32_t>(0);
  b.PutString(R"({"name": "nosuch", "dimension": 3, "settings": []})");
  EXPECT_THROW(ProblemBuilder().Build(DecodeProblem(Bytes(b))), std::invalid_argument);
}

}  // namespace
}  // namespace gaitopt::mpi
