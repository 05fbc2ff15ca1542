// Fuzzes the reader of `gaitopt evaluate --stdin`: one genome of 65 numbers per line.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "app/cli.hpp"
#include "objective/gait_problem.hpp"
#include "tests/fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitopt;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  fuzz::Expecting<app::UsageError>([&] {
    for (const auto& x : app::ReadGenomeLines(in, objective::kGaitDimension)) {
      fuzz::Expect(x.size() == static_cast<size_t>(objective::kGaitDimension), "wrong size");
      for (double v : x) fuzz::Expect(v >= 0.0 && v <= 1.0, "accepted value outside [0, 1]");
    }
  });
  return 0;
}
