// A decoded gait as JSON, as best.json, replay.json and evaluate --json record it.
#pragma once

#include <nlohmann/json.hpp>

#include "sim/spec.hpp"

namespace gaitopt::objective {

// {"ks", "kd", "angles_rad_joint_by_step": 9 rows (joints) x 16 steps}, angles in rad.
nlohmann::json GaitJson(const sim::Gait& gait);

}  // namespace gaitopt::objective
