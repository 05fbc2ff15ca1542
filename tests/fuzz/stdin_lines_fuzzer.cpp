// Fuzzes the line parser of `gaitopt evaluate --stdin` (experiments::ParseGenomeLine): one genome
// of 65 numbers per line; a bad line is refused with std::invalid_argument (answered in its place).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "experiments/evaluation_stream.hpp"
#include "objective/gait_problem.hpp"
#include "tests/fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitopt;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::string line;
  while (std::getline(in, line)) {
    fuzz::Expecting<std::invalid_argument>([&] {
      const auto x = experiments::ParseGenomeLine(line, objective::kGaitDimension);
      if (x.empty()) return;  // a blank line is skipped
      fuzz::Expect(x.size() == static_cast<size_t>(objective::kGaitDimension), "wrong size");
      for (double v : x) fuzz::Expect(v >= 0.0 && v <= 1.0, "accepted value outside [0, 1]");
    });
  }
  return 0;
}
