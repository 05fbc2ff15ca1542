// Comparing against a reference field (results/reference_archive): `gaitopt compare --optimizers
// X --reference NAME --out DIR`. DIR starts as the field (its archived runs materialized as run
// folders), then only X's runs are run, on the field's seeds, budget, objective and settings, and
// every report places them among the field's optimizers.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/campaign.hpp"

namespace gaitopt::experiments {

// The campaign that adds spec's optimizers to the reference field `field` (an archive): the
// field's optimizers then spec's new ones, extend on, the field's targets unless spec gives its
// own. An optimizer of spec that the field holds with the same options (and the same base, for a
// variant) runs nothing: its name goes to *in_field (when not null). Throws
// objective::InputError naming the first difference when spec's configuration (its budget,
// seeds, first seed, objective, dimension, settings) is not the field's, or when spec gives an
// optimizer of the field other options or another base (a variant with a new name places another
// configuration).
CampaignSpec ReferenceCampaignSpec(const nlohmann::json& field, CampaignSpec spec,
                                   std::vector<std::string>* in_field = nullptr);

// The reference defaults: spec with the field's run shape: its budget, seeds, first seed,
// objective (with its dimension) and objective settings (every one the field records, before
// spec's own), each but those `keep` names ("budget", "seeds", "first_seed", "objective",
// "settings"), which stay spec's (and must then be the field's: ReferenceCampaignSpec checks).
// What compare --reference, suite and a rerun of archived runs start from.
CampaignSpec WithFieldShape(const nlohmann::json& field, CampaignSpec spec,
                            const std::vector<std::string>& keep = {});

// What `gaitopt reference list` says of a field: its objective and the settings in which it
// differs from the objective's defaults, budget, seeds, optimizers (those recorded from outside
// counted apart), runs, the archive's size and the command that regenerates it.
struct FieldSummary {
  std::string name, objective, command;
  objective::Settings settings;
  long budget = 0;
  int seeds = 0;
  std::uint64_t first_seed = 1;
  std::vector<std::string> optimizers;
  size_t external = 0, runs = 0;
  std::uintmax_t bytes = 0;
};
FieldSummary SummarizeField(const std::string& reference);

// Runs spec's optimizers against the reference field `reference` (a shipped field's name or an
// archive's path): materializes the field into spec.out when it holds no campaign yet (a folder
// that already holds this field's campaign is resumed), then RunCampaign with
// ReferenceCampaignSpec. The same resume, records, threads and reports as any campaign; the
// outcome names the field (reference) and spec's optimizers it already held (in_reference).
CampaignOutcome RunReferenceCampaign(const std::string& reference, const CampaignSpec& spec,
                                     CampaignObserver* observer = nullptr);

// One archived run rerun by CheckReferenceRuns, and whether it came out the same.
struct ReferenceRerun {
  std::string optimizer;
  std::uint64_t seed = 0;
  // Identical: the same evaluations, best-so-far trace (every change, bit for bit), best point
  // (x and value) and termination.
  bool identical = false;
  // The first difference, in words ("" when identical).
  std::string difference;
};

// Reruns the archived runs of `optimizers` on the field's first `seeds` seeds with the field's
// configuration (in a campaign under `scratch`, a new folder) and compares each with its archived
// record bit for bit. InputError when an optimizer is not in the field or seeds exceeds its.
std::vector<ReferenceRerun> CheckReferenceRuns(const nlohmann::json& field,
                                               const std::vector<std::string>& optimizers,
                                               int seeds, int threads, const std::string& scratch);

}  // namespace gaitopt::experiments
