// A campaign's manifest.json: read back, and updated by every writer (the campaign, external
// runs) through one locked read-merge-write, so that no writer's update is lost.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "results/run_folder.hpp"

namespace gaitopt::results {

// DIR/manifest.json.
std::string ManifestPath(const std::string& dir);

// Reads DIR/manifest.json as JSON. Throws objective::InputError when DIR holds none or it is
// not JSON (the folder is not a readable campaign).
nlohmann::json ReadManifest(const std::string& dir);

// Changes DIR/manifest.json under an exclusive lock (flock on DIR/manifest.json.lock): re-reads
// the manifest (null when there is none yet), applies `change` to it and writes it atomically
// (WriteFileAtomically). Concurrent updates from threads or processes are applied one after
// the other, each to the result of the previous. Throws RecordError naming the file when the
// manifest is not JSON, WriteError when the lock or the file cannot be written.
void UpdateManifest(const std::string& dir, const std::function<void(nlohmann::json&)>& change);

// The optimizers a campaign's reports cover: the configured ones, then the external ones
// (manifest "external"), each once. Throws RecordError naming `path` when "external" is not a
// list of valid names (see IsValidRunName).
std::vector<std::string> ReportedOptimizers(const nlohmann::json& manifest,
                                            const std::string& path = "manifest.json");

// True for a name usable as an external run's folder: letters, digits, '_', '-', '.' (not first).
bool IsValidRunName(const std::string& name);

// Reads DIR/manifest.json's configuration. Throws RecordError naming the file when it is
// missing, not JSON, or lacks a field.
ReportSpec ReadReportSpec(const std::string& out);

}  // namespace gaitopt::results
