// What every record writer shares: the context block, numbers as text, atomic writes and the
// refusal to write into a folder that holds results.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace gaitopt::results {

/// The context block of every record: command, version, git revision, build type, compiler,
/// host and date (UTC, ISO 8601).
nlohmann::json ContextBlock(const std::vector<std::string>& command_line);

/// A number as JSON: null when not finite.
nlohmann::json JsonNumber(double v);
/// Round-trip text for a double ("" when not finite).
std::string CsvNumber(double v);

/// Refuses an output folder that exists and is not empty (existing results are never
/// overwritten): throws objective::InputError.
void CheckFreshOutput(const std::string& out);

/// A record could not be written (disk full, no permission): names the file and the reason.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes text to path through a temporary file in the same folder (flushed to disk) and a
/// rename, so the file is either absent or complete; the temporary file is removed on failure.
/// Throws WriteError naming the path and the system's reason.
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace gaitopt::results
