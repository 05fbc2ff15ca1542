// A campaign's plot data: what its figures (and, later, a report page's charts) draw, read from
// its records through the library's readers (manifest, run_folder, transfer_records), ranked as
// the ranked table ranks. The fields are documented in docs/records.md ("Plot data").
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace gaitopt::results {

/// What a campaign's plot data covers beyond the campaign itself.
struct PlotDataOptions {
  /// A single-objective campaign whose runs' best points a two-objective campaign's data
  /// carries ("weighted"); nullopt: none.
  std::optional<std::string> weighted;
  /// Only these optimizers (each with finished runs, none twice); empty: every optimizer with
  /// finished runs.
  std::vector<std::string> only;
};

/// The plot data of the campaign in `dir` (kind "campaign"): its identity, its optimizers with
/// finished runs in the ranked table's order (RankedOptimizers), external runs included, each
/// run's best-so-far trace at its changes; for a two-objective campaign the fronts, the
/// reference point and front and the reference gaits; the transfer walks when transfer.csv is
/// there. Throws objective::InputError naming the damaged file (RecordError's message) or the
/// optimizer of `only` that has no finished runs.
nlohmann::json CampaignPlotData(const std::string& dir, const PlotDataOptions& options = {});

/// A best-so-far curve (value after evaluation i + 1 at index i; NaN: none yet) as
/// [evaluation, value] at each change (value null for none): the curve holds a point's value
/// from its evaluation up to the next point's, and none before the first.
nlohmann::json TracePoints(const std::vector<double>& curve);

/// True when the campaign in `dir` has at least one finished run (run.json) of a reported
/// optimizer. Throws objective::InputError for an unreadable manifest.
bool HasFinishedRuns(const std::string& dir);

}  // namespace gaitopt::results
