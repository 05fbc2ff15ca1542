#include "objective/gait_encoding.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace gaitopt::objective {
namespace {

using Table = std::array<std::array<double, sim::kJoints>, sim::kSteps>;

// Transposes the paper's layout (rows = joints 1..9, columns = steps 1..16) into angles[step].
Table FromPaperLayout(const double rows[sim::kJoints][sim::kSteps]) {
  Table t{};
  for (int j = 0; j < sim::kJoints; ++j)
    for (int s = 0; s < sim::kSteps; ++s) t[s][j] = rows[j][s];
  return t;
}

// Table 1 of the paper, radians.
constexpr double kTable1[sim::kJoints][sim::kSteps] = {
    {0.41, 0.58, -0.39, -0.39, -0.39, -0.39, -0.39, 0.00, 0.59, 0.59, 0.59, 0.59, 0.59, 0.59, 0.59,
     0.00},
    {-0.51, -1.04, 0.53, 0.53, 0.53, 0.53, 0.53, 0.00, -0.86, -0.86, -0.86, -0.86, -0.86, -1.04,
     -0.39, 0.00},
    {0.19, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00, -1.04, -1.04, -1.04, -1.04, -1.04, -1.04,
     -1.04, 0.00},
    {-0.42, -0.42, -0.42, -0.42, -0.42, 0.39, -0.18, 0.00, 0.42, 0.42, 0.42, 0.42, 0.42, -0.39,
     0.18, 0.00},
    {0.51, 0.51, 0.51, 0.80, 1.04, -0.53, -0.07, 0.00, -0.51, -0.51, -0.51, -0.80, -1.04, 0.53,
     0.07, 0.00},
    {-1.04, -1.04, -1.04, -1.04, -1.04, -1.04, -1.04, 0.00, 1.04, 1.04, 1.04, 1.04, 1.04, 1.04,
     1.04, 0.00},
    {-0.59, -0.59, -0.59, -0.59, -0.59, -0.59, -0.59, 0.00, -0.41, -0.58, 0.39, 0.39, 0.39, 0.39,
     0.39, 0.00},
    {0.86, 0.86, 0.86, 0.86, 0.86, 1.04, 0.39, 0.00, 0.51, 1.04, -0.53, -0.53, -0.53, -0.53, -0.53,
     0.00},
    {1.04, 1.04, 1.04, 1.04, 1.04, 1.04, 1.04, 0.00, -0.19, 0.00, 0.00, 0.00, 0.00, 0.00, 0.00,
     0.00},
};

// Table 2 of the paper, radians.
constexpr double kTable2[sim::kJoints][sim::kSteps] = {
    {0.43, 0.61, -0.40, -0.46, -0.31, -0.44, -0.48, 0.00, 0.62, 0.58, 0.56, 0.62, 0.52, 0.68, 0.58,
     0.00},
    {-0.54, -0.95, 0.47, 0.50, 0.52, 0.57, 0.62, 0.00, -0.90, -0.89, -0.78, -0.89, -0.82, -1.04,
     -0.31, 0.00},
    {0.27, -0.01, 0.02, 0.06, 0.08, 0.04, 0.04, 0.00, -1.02, -1.04, -1.00, -1.04, -0.95, -0.97,
     -0.95, 0.00},
    {-0.51, -0.35, -0.46, -0.51, -0.36, 0.31, -0.10, 0.00, 0.51, 0.35, 0.46, 0.51, 0.36, -0.31,
     0.10, 0.00},
    {0.42, 0.51, 0.47, 0.88, 0.96, -0.52, -0.16, 0.00, -0.42, -0.51, -0.47, -0.88, -0.96, 0.52,
     0.16, 0.00},
    {-0.96, -0.99, -1.04, -1.04, -1.02, -1.04, -1.00, 0.00, 0.96, 0.99, 1.04, 1.04, 1.02, 1.04,
     1.00, 0.00},
    {-0.62, -0.58, -0.56, -0.62, -0.52, -0.68, -0.58, 0.00, -0.43, -0.61, 0.40, 0.46, 0.31, 0.44,
     0.48, 0.00},
    {0.90, 0.89, 0.78, 0.89, 0.82, 1.04, 0.31, 0.00, 0.54, 0.95, -0.47, -0.50, -0.52, -0.57, -0.62,
     0.00},
    {1.02, 1.04, 1.00, 1.04, 0.95, 0.97, 0.95, 0.00, -0.27, 0.01, -0.02, -0.06, -0.08, -0.04, -0.04,
     0.00},
};

}  // namespace

const sim::Gait& ManualGait() {
  static const sim::Gait gait{FromPaperLayout(kTable1), 10.0, 0.8};
  return gait;
}

const sim::Gait& PaperOptimizedGait() {
  static const sim::Gait gait{FromPaperLayout(kTable2), 5.036, 0.045};
  return gait;
}

int MirrorLeg(int leg) { return sim::kLegs - 1 - leg; }

std::array<double, sim::kJoints> MirrorStep(const std::array<double, sim::kJoints>& angles) {
  std::array<double, sim::kJoints> out{};
  for (int leg = 0; leg < sim::kLegs; ++leg)
    for (int k = 0; k < sim::kJointsPerLeg; ++k)
      out[leg * sim::kJointsPerLeg + k] = -angles[MirrorLeg(leg) * sim::kJointsPerLeg + k];
  return out;
}

sim::Gait Decode(const std::vector<double>& x, const EncodingSettings& settings,
                 double joint_limit) {
  const sim::Gait& manual = ManualGait();
  sim::Gait gait;
  gait.ks = settings.ks_min + x[0] * (settings.ks_max - settings.ks_min);
  gait.kd = settings.kd_min + x[1] * (settings.kd_max - settings.kd_min);
  const double lim = joint_limit;
  for (int s = 0; s < kFreeSteps; ++s) {
    for (int j = 0; j < sim::kJoints; ++j) {
      const double gene = x[2 + sim::kJoints * s + j];
      gait.angles[s][j] =
          std::clamp(manual.angles[s][j] + (2 * gene - 1) * settings.angle_range, -lim, lim);
    }
    gait.angles[s + 8] = MirrorStep(gait.angles[s]);
  }
  gait.angles[7].fill(0.0);
  gait.angles[15].fill(0.0);
  return gait;
}

std::vector<double> Encode(const sim::Gait& gait, const EncodingSettings& settings) {
  const sim::Gait& manual = ManualGait();
  std::vector<double> x(kGaitDimension);
  auto unit = [](double v) { return std::clamp(v, 0.0, 1.0); };
  x[0] = unit((gait.ks - settings.ks_min) / (settings.ks_max - settings.ks_min));
  x[1] = unit((gait.kd - settings.kd_min) / (settings.kd_max - settings.kd_min));
  for (int s = 0; s < kFreeSteps; ++s)
    for (int j = 0; j < sim::kJoints; ++j)
      x[2 + sim::kJoints * s + j] =
          unit(((gait.angles[s][j] - manual.angles[s][j]) / settings.angle_range + 1) / 2);
  return x;
}

std::vector<double> ManualGenome(const EncodingSettings& settings) {
  return Encode(ManualGait(), settings);
}

std::string GeneName(int i) {
  if (i == 0) return "ks";
  if (i == 1) return "kd";
  const int s = (i - 2) / sim::kJoints, j = (i - 2) % sim::kJoints;
  return "step" + std::to_string(s + 1) + ".joint" + std::to_string(j + 1);
}

}  // namespace gaitopt::objective
