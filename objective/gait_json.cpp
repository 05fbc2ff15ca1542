#include "objective/gait_json.hpp"

namespace gaitopt::objective {

nlohmann::json GaitJson(const sim::Gait& gait) {
  nlohmann::json rows = nlohmann::json::array();
  for (int j = 0; j < sim::kJoints; ++j) {
    nlohmann::json row = nlohmann::json::array();
    for (int s = 0; s < sim::kSteps; ++s) row.push_back(gait.angles[s][j]);
    rows.push_back(row);
  }
  return {{"ks", gait.ks}, {"kd", gait.kd}, {"angles_rad_joint_by_step", rows}};
}

}  // namespace gaitopt::objective
