#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "objective/gait_encoding.hpp"

namespace gaitopt::objective {
namespace {

constexpr double kPiOver3 = 1.0471975511965976;

TEST(Encoding, ManualGenomeDecodesExactlyToTable1AndManualGains) {
  const sim::Gait gait = Decode(std::vector<double>(kGaitDimension, 0.5), {}, kPiOver3);
  EXPECT_EQ(gait.ks, 10.0);
  EXPECT_EQ(gait.kd, 0.8);
  for (int s = 0; s < sim::kSteps; ++s)
    for (int j = 0; j < sim::kJoints; ++j) EXPECT_EQ(gait.angles[s][j], ManualGait().angles[s][j]);
  // Spot checks against the paper's Table 1 (joint, step).
  EXPECT_EQ(gait.angles[1][1], -1.04);  // joint 2, step 2
  EXPECT_EQ(gait.angles[4][4], 1.04);   // joint 5, step 5
  EXPECT_EQ(gait.angles[8][8], -0.19);  // joint 9, step 9
}

TEST(Encoding, ManualGenomeDecodesToTable1UnderAnyGainRange) {
  EncodingSettings wide;
  wide.ks_max = 30;  // x = 0.5 would be ks = 15, not the manual 10
  wide.kd_min = 0.2;
  const std::vector<double> x = ManualGenome(wide);
  EXPECT_NEAR(x[0], 1.0 / 3.0, 1e-15);
  const sim::Gait gait = Decode(x, wide, kPiOver3);
  EXPECT_NEAR(gait.ks, 10.0, 1e-12);
  EXPECT_NEAR(gait.kd, 0.8, 1e-12);
  for (int s = 0; s < sim::kSteps; ++s)
    for (int j = 0; j < sim::kJoints; ++j) EXPECT_EQ(gait.angles[s][j], ManualGait().angles[s][j]);
  EXPECT_EQ(ManualGenome({}), std::vector<double>(kGaitDimension, 0.5));
}

TEST(Encoding, ShippedTable2GenomeDecodesToTable2Within5Milliradians) {
  std::ifstream in(std::string(GAITOPT_SOURCE_DIR) + "/data/paper_optimized_genome.json");
  ASSERT_TRUE(in);
  const auto j = nlohmann::json::parse(in);
  const std::vector<double> x = j.at("x").get<std::vector<double>>();
  ASSERT_EQ(static_cast<int>(x.size()), kGaitDimension);
  const sim::Gait gait = Decode(x, {}, kPiOver3);
  EXPECT_NEAR(gait.ks, 5.036, 1e-9);
  EXPECT_NEAR(gait.kd, 0.045, 1e-9);
  for (int s = 0; s < sim::kSteps; ++s)
    for (int j2 = 0; j2 < sim::kJoints; ++j2)
      EXPECT_NEAR(gait.angles[s][j2], PaperOptimizedGait().angles[s][j2], 0.005)
          << "step " << s + 1 << " joint " << j2 + 1;
  // The file holds exactly what Encode computes.
  const std::vector<double> encoded = Encode(PaperOptimizedGait(), {});
  for (int i = 0; i < kGaitDimension; ++i) EXPECT_DOUBLE_EQ(x[i], encoded[i]);
}

TEST(Encoding, BothPaperTablesObeyTheMirrorRuleExactly) {
  for (const sim::Gait* gait : {&ManualGait(), &PaperOptimizedGait()}) {
    for (int s = 0; s < 7; ++s) {
      const auto mirrored = MirrorStep(gait->angles[s]);
      for (int j = 0; j < sim::kJoints; ++j) EXPECT_EQ(gait->angles[s + 8][j], mirrored[j]);
    }
    for (int j = 0; j < sim::kJoints; ++j) {
      EXPECT_EQ(gait->angles[7][j], 0.0);
      EXPECT_EQ(gait->angles[15][j], 0.0);
    }
  }
}

TEST(Encoding, MirrorSwapsLegs1And3NegatesAndIsAnInvolution) {
  std::array<double, sim::kJoints> a{1, 2, 3, 4, 5, 6, 7, 8, 9};
  const auto m = MirrorStep(a);
  const std::array<double, sim::kJoints> expected{-7, -8, -9, -4, -5, -6, -1, -2, -3};
  EXPECT_EQ(m, expected);
  EXPECT_EQ(MirrorStep(m), a);
}

TEST(Encoding, RandomGenomeDecodesWithinRangeAndMirrored) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<double> x(kGaitDimension);
  for (auto& v : x) v = u(rng);
  EncodingSettings enc;
  const sim::Gait gait = Decode(x, enc, kPiOver3);
  EXPECT_DOUBLE_EQ(gait.ks, 20 * x[0]);
  EXPECT_DOUBLE_EQ(gait.kd, 1.6 * x[1]);
  for (int s = 0; s < 7; ++s) {
    for (int j = 0; j < sim::kJoints; ++j) {
      const double expected = std::clamp(
          ManualGait().angles[s][j] + (2 * x[2 + 9 * s + j] - 1) * 0.1, -kPiOver3, kPiOver3);
      EXPECT_DOUBLE_EQ(gait.angles[s][j], expected);
      EXPECT_LE(std::abs(gait.angles[s][j]), kPiOver3);
    }
    EXPECT_EQ(gait.angles[s + 8], MirrorStep(gait.angles[s]));
  }
}

TEST(Encoding, AnglesClampAtTheHingeStops) {
  std::vector<double> x(kGaitDimension, 0.5);
  x[2 + 9 * 1 + 1] = 0.0;  // step 2, joint 2: -1.04 - 0.1 -> -pi/3
  const sim::Gait gait = Decode(x, {}, kPiOver3);
  EXPECT_EQ(gait.angles[1][1], -kPiOver3);
  EXPECT_EQ(gait.angles[9][7], kPiOver3);  // its mirror: step 10, joint 8
}

TEST(Encoding, GeneNamesFollowTheLayout) {
  EXPECT_EQ(GeneName(0), "ks");
  EXPECT_EQ(GeneName(1), "kd");
  EXPECT_EQ(GeneName(2), "step1.joint1");
  EXPECT_EQ(GeneName(2 + 9 * 2 + 4), "step3.joint5");
  EXPECT_EQ(GeneName(64), "step7.joint9");
}

}  // namespace
}  // namespace gaitopt::objective
