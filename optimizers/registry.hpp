// The one explicit table of optimizers: names, summaries, options, factories.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "optimizers/entry.hpp"
#include "optimizers/optimizer.hpp"

namespace gaitopt::optimizers {

// Every optimizer, in a stable order: the nine built-ins (ssga, cmaes, xnes, snes, crs2, isres,
// ceres, random, corners), the 19 pagmo.* in the pagmo table's order (the last
// four, nsga2, moead, nspso and maco, multi-objective), then the nlopt.* of the NLopt
// catalogue that this NLopt was built with (21 with Debian's NLopt 2.7, which lacks GN_AGS: 49 in
// all), then those registered from outside (RegisterOptimizer) in their order. A copy: safe to
// hold while another thread registers.
std::vector<OptimizerEntry> Registry();
// Builds an optimizer from the settings of a campaign (every "NAME.KEY" setting and any others,
// which it ignores): what a registered optimizer is made with.
using OptimizerFactory = std::function<std::unique_ptr<Optimizer>(const OptionValues& settings)>;

// Registers an optimizer from outside gaitopt (an Optimizer subclass of another project, linked
// against the installed package): from then on MakeOptimizer, CheckOptimizerSettings, campaigns
// (experiments::RunCampaign, compare), chains and Registry() (gaitopt list) know it as
// `entry.name`, exactly as a built-in. `entry.options` documents and checks its "NAME.KEY"
// settings (a key it does not list is refused); `make` builds it from the settings (typically
// with objective::ApplyFields over its own fields). Throws objective::InputError when the name
// is taken or not letters, digits, '_', '-' and '.'.
void RegisterOptimizer(OptimizerEntry entry, OptimizerFactory make);

// Options of chains ("A>B").
std::vector<OptionDoc> ChainOptionDocs();

// Builds "name" or "A>B" with the settings whose key is "name.KEY" (or "chain.KEY" for a
// chain); throws std::invalid_argument naming an unknown optimizer (listing the known ones),
// an unknown key (listing the valid ones) or a bad value (with the expected range). Settings for
// other optimizers are ignored.
std::unique_ptr<Optimizer> MakeOptimizer(const std::string& spec, const OptionValues& settings);

// One item of an optimizer list: a registry name or chain A>B ("cmaes", "ssga>ceres"), or a
// named variant "NAME=BASE" that runs BASE (a registry name or a chain) under the name NAME with
// its own options, the settings "NAME.KEY" (for a chain base "NAME.A.KEY", "NAME.B.KEY" and
// "NAME.chain.KEY"), from BASE's defaults: the settings of BASE itself do not reach it. A
// campaign can so hold two configurations of one optimizer ("cmaes,small=cmaes" with
// "small.sigma0" = 0.1).
struct OptimizerSpec {
  // What the campaign calls it: its folder, its row in every table.
  std::string name;
  // What it runs; "" when it is no variant (it runs `name`).
  std::string base;
  bool IsVariant() const { return !base.empty(); }
  // What it runs: base, or name when it is no variant.
  const std::string& Runs() const { return base.empty() ? name : base; }
  // The item as written: "NAME=BASE", or NAME.
  std::string Text() const { return base.empty() ? name : name + "=" + base; }
};

// Parses one item of an optimizer list. Throws objective::InputError (field "optimizers") when a
// variant's name is empty, invalid (letters, digits, '_', '-' and '.', not first), a registered
// optimizer's, "chain", or the start of registered names ("pagmo"), or its base is empty or a
// variant itself; the base's existence is checked where it is built (MakeOptimizer).
OptimizerSpec ParseOptimizerSpec(const std::string& item);

// The names of a list's items (the part before '=' of a variant).
std::vector<std::string> OptimizerNames(const std::vector<std::string>& items);

// The settings that `spec`'s base is built with: for a variant its "NAME.KEY" settings with NAME
// replaced by the base's name (for a chain base "NAME.X" becomes "X"); `settings` as they are for
// an item that is no variant.
OptionValues SettingsFor(const OptimizerSpec& spec, const OptionValues& settings);

// The options of an optimizer built for `spec` (Optimizer::Options) as the settings that would
// rebuild it: for a variant each key renamed into the variant's ("cmaes.sigma0" is
// "small.sigma0"), so a campaign's records and a rerun of them name the variant's settings.
OptionValues RecordedOptions(const OptimizerSpec& spec, const OptionValues& options);

// Builds an item of an optimizer list (a name, a chain or a variant) with its settings; an error
// about one of a variant's options names the variant's key ("small.sigma0"), not the base's.
std::unique_ptr<Optimizer> MakeOptimizer(const OptimizerSpec& spec, const OptionValues& settings);

// Checks that every "X.KEY" setting names an optimizer of `specs` (items as ParseOptimizerSpec
// reads them; a variant's name owns its keys) (or "chain" when one is a chain) and one of its keys,
// with a valid value, and, when the problem's `dimension` is given, that each optimizer can run at
// that dimension (Optimizer::CheckDimension), and, when the objective's (name, number of
// objectives) is given, that each handles that many objectives (ObjectivesError); throws
// std::invalid_argument otherwise.
void CheckOptimizerSettings(const std::vector<std::string>& specs, const OptionValues& settings,
                            std::optional<int> dimension = std::nullopt,
                            std::optional<std::pair<std::string, int>> objective = std::nullopt);

}  // namespace gaitopt::optimizers
