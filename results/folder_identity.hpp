// Where a campaign or a sweep is written: one rule for both. A folder records its identity
// (everything its results depend on) in one file; the same identity resumes it, another one is
// refused, or with fresh starts afresh in DIR.1, DIR.2, ....
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

namespace gaitopt::results {

// How one kind of result folder records its identity.
struct FolderKind {
  // "campaign" or "sweep" (for the messages).
  std::string what;
  // The file in the folder that holds the identity: "manifest.json", "sweep.json".
  std::string file;
  // The identity held by that file's JSON; throws objective::InputError naming `path` when the
  // JSON is not a record of this kind.
  std::function<nlohmann::json(const nlohmann::json& recorded, const std::string& path)>
      identity_of;
};

// Decides where results with this identity are written: `*out` itself (new, empty, or holding
// the same identity: resumed) or, with fresh, the first free DIR.1, DIR.2, ... (when `*out`
// holds another identity or other files). Creates the folder and checks that it is writable.
// Returns the recorded file's JSON when resuming, null otherwise. Throws objective::InputError
// naming the keys that differ, with their old and new values, or why the folder is unusable.
nlohmann::json PrepareResultFolder(std::string* out, const nlohmann::json& identity,
                                   const FolderKind& kind, bool fresh);

// The first free sibling folder DIR.1, DIR.2, ... of DIR.
std::string FreshSibling(const std::string& out);
// The top-level keys whose values differ, with old and new values ("budget was 60, now 61");
// within an object (a map of settings, of optimizers' options), the entries that differ
// ("objective_settings: objective.robust was mean, now worst"; "optimizer_options: xnes:
// xnes.sigma_final was absent, now auto"), each item with its whole path.
std::string ConfigDifference(const nlohmann::json& old_config, const nlohmann::json& new_config);

}  // namespace gaitopt::results
