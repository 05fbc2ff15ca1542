// Files every record writer shares (see files.hpp).
#include "results/files.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"

#ifndef GAITOPT_VERSION
#define GAITOPT_VERSION "unknown"
#endif
#ifndef GAITOPT_GIT_REVISION
#define GAITOPT_GIT_REVISION "unknown"
#endif
#ifndef GAITOPT_COMPILER
#define GAITOPT_COMPILER "unknown"
#endif
#ifndef GAITOPT_BUILD_TYPE
#define GAITOPT_BUILD_TYPE "unknown"
#endif

namespace gaitopt::results {

nlohmann::json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

std::string CsvNumber(double v) { return std::isfinite(v) ? objective::FormatNumber(v) : ""; }

nlohmann::json ContextBlock(const std::vector<std::string>& command_line) {
  char host[256] = "unknown";
  gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::tm utc{};
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", gmtime_r(&now, &utc));
  return {{"command", command_line},
          {"gaitopt_version", GAITOPT_VERSION},
          {"git_revision", GAITOPT_GIT_REVISION},
          {"build_type", GAITOPT_BUILD_TYPE},
          {"compiler", GAITOPT_COMPILER},
          {"host", host},
          {"date", date}};
}

void CheckFreshOutput(const std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec))
      throw objective::InputError("out", "", "", "out '" + out + "' exists and is not a folder");
    if (!fs::is_empty(out, ec)) {
      throw objective::InputError(
          "out", "", "",
          "out '" + out + "' already holds files" +
              (fs::exists(fs::path(out) / "run.json") ? " (another run)" : "") +
              ": choose a new folder; existing results are never overwritten");
    }
  }
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  std::FILE* out = std::fopen(tmp.c_str(), "wb");
  if (!out) throw WriteError("cannot write '" + path + "': " + std::strerror(errno));
  const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size() &&
                       std::fflush(out) == 0 && fsync(fileno(out)) == 0;
  const int write_errno = errno;
  const bool closed = std::fclose(out) == 0;
  if (!written || !closed) {
    const int e = written ? errno : write_errno;
    std::remove(tmp.c_str());  // nothing half-written is left behind
    throw WriteError("cannot write '" + path + "': " + std::strerror(e));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw WriteError("cannot rename into '" + path + "': " + ec.message());
  }
}

}  // namespace gaitopt::results
