// Fuzzes --config FILE: a JSON object of settings, applied and validated.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/settings_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitopt;
  const std::string text(reinterpret_cast<const char*>(data), size);
  fuzz::Expecting<app::UsageError>(
      [&] { fuzz::CheckSettings(app::ParseConfigText(text, "config.json")); });
  return 0;
}
