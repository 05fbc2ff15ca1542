#include "results/share.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "objective/input_error.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMarker = "data/viewer/walk.html";

// The file this code was loaded from: the shared object (the Python module) or the executable.
fs::path LoadedFrom() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ShareCandidates), &info) && info.dli_fname &&
      std::string(info.dli_fname).find(".so") != std::string::npos)
    return fs::path(info.dli_fname);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe;
}

bool Holds(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / kMarker, ec);
}

}  // namespace

std::vector<std::string> ShareCandidates() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("GAITOPT_DATA_DIR"); env && *env) {
    candidates.push_back(env);
    return candidates;
  }
  const fs::path from = LoadedFrom();
  if (from.empty()) return candidates;
  std::error_code ec;
  fs::path dir = fs::weakly_canonical(from, ec).parent_path();
  for (int up = 0; up <= 3; ++up) {
    candidates.push_back((dir / "share" / "gaitopt").lexically_normal().string());
    dir = dir.parent_path();
  }
  return candidates;
}

std::string ShareDir() {
  const std::vector<std::string> candidates = ShareCandidates();
  for (const auto& c : candidates)
    if (Holds(c)) return c;
  std::string tried;
  for (const auto& c : candidates) tried += (tried.empty() ? "" : ", ") + c;
  if (std::getenv("GAITOPT_DATA_DIR") && *std::getenv("GAITOPT_DATA_DIR"))
    throw objective::InputError("GAITOPT_DATA_DIR '" + tried + "' does not hold gaitopt's files (" +
                                kMarker + "): expected the share/gaitopt folder of an install");
  throw objective::InputError("gaitopt's shipped files (" + std::string(kMarker) + ") are not in " +
                              (tried.empty() ? "any folder" : tried) +
                              ": expected an install's share/gaitopt next to the program, or "
                              "GAITOPT_DATA_DIR naming one");
}

std::string SharePath(const std::string& relative) {
  const fs::path path = fs::path(ShareDir()) / relative;
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw objective::InputError("'" + path.string() + "' is missing from gaitopt's shipped files");
  return path.string();
}

std::vector<std::string> ShippedJsonNames(const std::string& folder) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(fs::path(ShareDir()) / "data" / folder, ec)) {
    const std::string file = entry.path().filename().string();
    for (const std::string suffix : {".json", ".json.gz"})
      if (file.size() > suffix.size() &&
          file.compare(file.size() - suffix.size(), suffix.size(), suffix) == 0)
        names.push_back(file.substr(0, file.size() - suffix.size()));
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

bool NamesAPath(const std::string& argument) {
  const auto ends = [&](const std::string& suffix) {
    return argument.size() > suffix.size() &&
           argument.compare(argument.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return argument.find('/') != std::string::npos || ends(".json") || ends(".json.gz");
}

}  // namespace gaitopt::results
