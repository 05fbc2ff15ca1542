// Fuzzes sweep's --values v1,v2,... and --range a:b:n [--log]. First byte: 'v' values, 'r'
// range, 'l' logarithmic range; the rest is the option's text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "experiments/sweep_values.hpp"
#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "tests/fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitopt;
  if (size < 1) return 0;
  const char mode = static_cast<char>(data[0]);
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const bool range = mode != 'v';
  fuzz::Expecting<objective::InputError>([&] {
    const auto values =
        experiments::ParseSweepValues(range ? std::nullopt : std::optional(text),
                                      range ? std::optional(text) : std::nullopt, mode == 'l');
    fuzz::Expect(!values.empty(), "no values");
    for (const auto& v : values) {
      fuzz::Expect(!v.empty(), "empty value");
      // A range gives numbers that the settings and options parsers accept.
      if (range) fuzz::Expect(objective::ParseReal(v).has_value(), "range value '" + v + "'");
    }
  });
  return 0;
}
