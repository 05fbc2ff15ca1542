// Reference fields: a campaign archived into one compact JSON file that ships with gaitopt
// (share/gaitopt/data/reference/NAME.json), so that a new optimizer can be placed among the field's
// optimizers without rerunning them (`gaitopt compare --reference NAME`). An archive holds the
// campaign's manifest (its configuration and identity: objective, settings, optimizer options,
// budget, seeds, targets, version and commit) and, for every run, its run.json (without the
// settings and context the manifest already holds), its best.json and its best-so-far trace at
// each change. Archived runs are runs: materialized, each is a run folder that ReadRun reads.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace gaitopt::results {

// The archive format's name and version (the archive's "format").
inline constexpr const char* kReferenceFormat = "gaitopt-reference-1";

// The archive of the finished campaign in `dir`: every reported optimizer's finished runs (the
// configured ones and the external ones of record_run), each read and checked with ReadRun.
// `name` names the field; `command` is the command that regenerates the campaign (recorded).
// InputError when `dir` is not a campaign, RecordError naming a damaged record.
nlohmann::json ArchiveCampaign(const std::string& dir, const std::string& name,
                               const std::string& command);

// Writes the archive as a campaign into `out` (a new or empty folder): manifest.json (status
// complete, "reference": the field's name) and one run folder per archived run, holding
// run.json (with "trace": "best_so_far"), best.json and best_so_far.csv. InputError when `out`
// holds files, or when `archive` is not a reference archive.
void MaterializeArchive(const nlohmann::json& archive, const std::string& out);

// The commands that made the campaign in `campaign`, as its manifest's sessions recorded them
// (joined with " && "), and the optimizers recorded from outside ("; deap_ga recorded with
// record_run"): what an archive names as the way to regenerate it. The folder each wrote (--out's
// value) is written DIR: it was the build machine's.
std::string SessionCommands(const std::string& campaign);

// The reference fields that ship (share/gaitopt/data/reference/*.json), by name, sorted.
std::vector<std::string> ReferenceFieldNames();
// Reads and checks the shipped reference field `name` (or, when `name` holds a '/' or ends in
// ".json", the archive file at that path). InputError naming the shipped fields when there is no
// such field.
nlohmann::json ReadReferenceField(const std::string& name);
// Checks an archive's shape: InputError naming `what` and the first problem.
void CheckArchive(const nlohmann::json& archive, const std::string& what);

// The file of the shipped field `name`: share/gaitopt/data/reference/NAME.json.gz, else NAME.json.
std::string ShippedFieldPath(const std::string& name);

// Writes an archive (ArchiveCampaign's) atomically, gzip-compressed when `path` ends in ".gz"
// (IsGzip; ReadRecordJson reads it back either way).
void WriteArchive(const std::string& path, const nlohmann::json& archive);

}  // namespace gaitopt::results
