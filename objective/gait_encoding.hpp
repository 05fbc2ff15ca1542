// The one mapping from x in [0,1]^65 to a gait (section 5 of the paper) and the paper's tables.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sim/spec.hpp"

namespace gaitopt::objective {

// Genome length: 2 gains + 9 joints x 7 free steps.
inline constexpr int kGaitDimension = 65;
// Steps 1..7 are free; 9..15 mirror them; 8 and 16 are all zeros.
inline constexpr int kFreeSteps = 7;

// How genes map to gains and angles.
struct EncodingSettings {
  // Range of k_s mapped linearly from x[0], 1/s. x = 0.5 gives the manual 10.0.
  double ks_min = 0.0, ks_max = 20.0;
  // Range of k_d mapped linearly from x[1]. x = 0.5 gives the manual 0.8.
  double kd_min = 0.0, kd_max = 1.6;
  // Largest adjustment of a joint angle around the manual gait (x = 0 or 1), rad, (0, 2].
  double angle_range = 0.1;
  // The ranges are checked by GaitSettings::Validate() (objective/gait_settings.hpp).
};

// Table 1: the manually designed gait, ks = 10.0, kd = 0.8.
const sim::Gait& ManualGait();
// Table 2: the paper's GA-optimized gait, ks = 5.036, kd = 0.045.
const sim::Gait& PaperOptimizedGait();

// Index of leg L's mirror image (0-based): legs 1 and 3 swap, leg 2 stays.
int MirrorLeg(int leg);
// Mirror image of the 9 angles of one step: angle(L, k) -> -angle(mirror(L), k).
std::array<double, sim::kJoints> MirrorStep(const std::array<double, sim::kJoints>& angles);

// Decodes x (65 values in [0,1], unchecked) into a gait; angles are clamped to +-joint_limit
// (the hinge stops, rad).
sim::Gait Decode(const std::vector<double>& x, const EncodingSettings& settings,
                 double joint_limit);
// The genome whose decoding is closest to `gait` (gains and steps 1..7, clamped to [0,1]).
std::vector<double> Encode(const sim::Gait& gait, const EncodingSettings& settings);
// The genome of the manual gait (Table 1) under `settings`: Encode(ManualGait(), settings). It is
// all 0.5 only when the gain ranges are centred on ks = 10.0 and kd = 0.8 (the defaults).
std::vector<double> ManualGenome(const EncodingSettings& settings);
// Name of gene i: "ks", "kd", "step3.joint5", ...
std::string GeneName(int i);

}  // namespace gaitopt::objective
