// Fuzzes optimizer option values: first line an optimizer spec (name or A>B chain), then
// KEY=VALUE lines (ssga.pmutation=0.1, ...), as compare and optimize pass them on.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "app/cli.hpp"
#include "optimizers/registry.hpp"
#include "tests/fuzz/fuzz_util.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitopt;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::string spec, line;
  std::getline(in, spec);
  optimizers::OptionValues settings;
  while (std::getline(in, line)) {
    try {
      settings.push_back(app::ParseSetItem(line));
    } catch (const app::UsageError&) {
      return 0;
    }
  }
  fuzz::Expecting<std::invalid_argument>([&] {
    optimizers::CheckOptimizerSettings({spec}, settings);
    const auto optimizer = optimizers::MakeOptimizer(spec, settings);
    // The resolved options (what run.json records) are accepted again and resolve the same.
    optimizers::OptionValues recorded;
    for (const auto& [key, value] : optimizer->Options()) recorded.emplace_back(key, value);
    try {
      const auto again = optimizers::MakeOptimizer(spec, recorded);
      fuzz::Expect(again->Options() == optimizer->Options(), "recorded options do not round-trip");
    } catch (const std::invalid_argument& e) {
      fuzz::Fail(std::string("recorded options refused: ") + e.what());
    }
  });
  return 0;
}
