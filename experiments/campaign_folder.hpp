// A campaign's folder and its identity: whether a folder holds this campaign (resume), another
// (refused, or a fresh sibling) or this one with fewer optimizers (extend).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gaitopt::experiments {

// Decides where a campaign with this configuration is written: `*out` itself (new, empty, or
// holding the same configuration: resumed) or, with fresh, the first free DIR.1, DIR.2, ....
// Returns the existing manifest when resuming, null otherwise. The reporting settings (targets)
// are not part of the identity: a campaign resumed with other targets recomputes its reports.
// Throws objective::InputError naming the keys that differ, with their old and new values.
// With extend, a campaign that `config` extends (ExtendedOptimizers) is resumed as one of
// `config`, and the optimizers added are stored in *added (when not null); without it such a
// folder is refused, or with fresh left alone for DIR.1 (ResolveCampaign refuses the two
// together).
nlohmann::json PrepareCampaignFolder(std::string* out, const nlohmann::json& config, bool fresh,
                                     bool extend = false,
                                     std::vector<std::string>* added = nullptr);

// The optimizers that the identity `extended` adds to the identity `recorded`
// (CampaignIdentity), when `extended` is `recorded` with more optimizers: every other key
// equal, each recorded optimizer listed again with the same options. nullopt otherwise (also
// when they are equal).
std::optional<std::vector<std::string>> ExtendedOptimizers(const nlohmann::json& recorded,
                                                           const nlohmann::json& extended);

// The part of a configuration's JSON (CampaignConfig::ToJson) that identifies its records: all
// of it but the reporting settings (targets).
nlohmann::json CampaignIdentity(nlohmann::json config);

}  // namespace gaitopt::experiments
