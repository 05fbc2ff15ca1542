// Shared check of the settings fuzzers: accepted settings are valid and their text round-trips.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/cli.hpp"
#include "objective/gait_settings.hpp"
#include "tests/fuzz/fuzz_util.hpp"

namespace gaitopt::fuzz {

inline void CheckSettings(const std::vector<std::pair<std::string, std::string>>& kv) {
  std::vector<std::pair<std::string, std::string>> rest;
  const objective::GaitSettings settings = app::GaitSettingsFrom(kv, &rest);
  Expect(!settings.Validate(), "accepted settings fail Validate()");
  // Writing every key back as text and reading it again gives the same text (the records hold
  // this text and resume compares it).
  objective::GaitSettings again;
  for (const auto& k : objective::SettingKeys()) {
    if (auto problem = objective::ApplySetting(again, k.key, k.get(settings)))
      Fail("recorded value of " + k.key + " is refused: " + std::string(problem->what()));
  }
  for (const auto& k : objective::SettingKeys())
    Expect(k.get(again) == k.get(settings), "value of " + k.key + " does not round-trip");
  for (const auto& [key, value] : rest)
    Expect(key.rfind("sim.", 0) != 0 && key.rfind("objective.", 0) != 0, "own key passed on");
}

}  // namespace gaitopt::fuzz
