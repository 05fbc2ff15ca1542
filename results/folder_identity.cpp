#include "results/folder_identity.hpp"

#include <filesystem>
#include <fstream>

#include "objective/input_error.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;
using objective::InputError;

std::string FreshSibling(const std::string& out) {
  for (int i = 1;; ++i) {
    const std::string candidate = out + "." + std::to_string(i);
    if (!fs::exists(candidate)) return candidate;
  }
}

namespace {

// The differences below `path` ("" or "key: " or "key: sub: "), appended to *diff.
void AppendDifferences(const nlohmann::json& old_config, const nlohmann::json& new_config,
                       const std::string& path, std::string* diff) {
  auto text = [](const nlohmann::json& v) {
    std::string s = v.is_string() ? v.get<std::string>() : v.dump();
    return s.size() > 80 ? s.substr(0, 77) + "..." : s;
  };
  auto add = [&](const std::string& item) { *diff += (diff->empty() ? "" : "; ") + path + item; };
  for (const auto& [key, value] : old_config.items()) {
    if (!new_config.contains(key)) {
      add(key + " was " + text(value) + ", now absent");
    } else if (new_config[key] != value) {
      if (value.is_object() && new_config[key].is_object()) {
        // A map of settings (objective_settings), or of maps (optimizer_options): name the
        // entries that differ, each with its path.
        AppendDifferences(value, new_config[key], path + key + ": ", diff);
      } else {
        add(key + " was " + text(value) + ", now " + text(new_config[key]));
      }
    }
  }
  for (const auto& [key, value] : new_config.items()) {
    if (!old_config.contains(key)) add(key + " was absent, now " + text(value));
  }
}

}  // namespace

std::string ConfigDifference(const nlohmann::json& old_config, const nlohmann::json& new_config) {
  std::string diff;
  AppendDifferences(old_config, new_config, "", &diff);
  return diff;
}

nlohmann::json PrepareResultFolder(std::string* out, const nlohmann::json& identity,
                                   const FolderKind& kind, bool fresh) {
  std::error_code ec;
  if (fs::exists(*out, ec)) {
    if (!fs::is_directory(*out, ec))
      throw InputError("out", "", "", "out '" + *out + "' exists and is not a folder");
    const fs::path path = fs::path(*out) / kind.file;
    if (fs::exists(path)) {
      std::ifstream in(path);
      nlohmann::json recorded;
      try {
        recorded = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception&) {
        throw InputError(path.string() + " is not valid JSON: the folder is not a readable " +
                         kind.what);
      }
      const nlohmann::json old_identity = kind.identity_of(recorded, path.string());
      if (old_identity == identity) return recorded;  // resume
      if (!fresh) {
        throw InputError("out", "", "",
                         "out '" + *out + "' holds a " + kind.what +
                             " with a different configuration in " + path.string() + " (" +
                             ConfigDifference(old_identity, identity) +
                             "): give the same configuration to resume it, another `out`, or "
                             "set `fresh` to start afresh in a new folder next to it");
      }
      *out = FreshSibling(*out);
    } else if (!fs::is_empty(*out, ec)) {
      if (!fresh) {
        throw InputError("out", "", "",
                         "out '" + *out + "' is not empty and holds no " + kind.what +
                             ": expected a new folder (or set `fresh`)");
      }
      *out = FreshSibling(*out);
    }
  }
  fs::create_directories(*out, ec);
  const std::string probe = *out + "/.write_test";
  if (ec || !std::ofstream(probe)) {
    throw InputError("out", *out, "a writable folder",
                     "out '" + *out + "' cannot be written" + (ec ? ": " + ec.message() : ""));
  }
  fs::remove(probe, ec);
  return nlohmann::json();
}

}  // namespace gaitopt::results
