// Fuzzes --set KEY=VALUE: one item per input line, applied in order and validated.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "tests/fuzz/settings_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitopt;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  fuzz::Expecting<app::UsageError>([&] {
    std::vector<std::pair<std::string, std::string>> kv;
    std::string line;
    while (std::getline(in, line)) kv.push_back(app::ParseSetItem(line));
    fuzz::CheckSettings(kv);
  });
  return 0;
}
