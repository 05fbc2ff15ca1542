// Fuzzes the genome JSON reader of --genome FILE: {"x": [65 numbers in [0, 1]]}.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/cli.hpp"
#include "objective/gait_encoding.hpp"
#include "objective/gait_problem.hpp"
#include "tests/fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitopt;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::Expecting<app::UsageError>([&] {
    const auto x = app::ParseGenomeJson(text, objective::kGaitDimension, "genome");
    // An accepted genome is 65 values in [0, 1] and decodes to angles within the hinge stops.
    fuzz::Expect(x.size() == static_cast<size_t>(objective::kGaitDimension), "wrong size");
    for (double v : x) fuzz::Expect(v >= 0.0 && v <= 1.0, "accepted value outside [0, 1]");
    const double limit = sim::RobotSpec{}.joint_limit;
    const sim::Gait gait = objective::Decode(x, objective::EncodingSettings{}, limit);
    fuzz::Expect(std::isfinite(gait.ks) && std::isfinite(gait.kd), "gains not finite");
    for (const auto& step : gait.angles)
      for (double a : step) fuzz::Expect(std::fabs(a) <= limit, "angle past the stops");
  });
  return 0;
}
