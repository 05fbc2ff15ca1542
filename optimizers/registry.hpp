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
// all).
const std::vector<OptimizerEntry>& Registry();
// Builds an optimizer from the settings of a campaign (every "NAME.KEY" setting and any others,
// which it ignores): what a registered optimizer is made with.
using OptimizerFactory = std::function<std::unique_ptr<Optimizer>(const OptionValues& settings)>;

// Registers an optimizer from outside gaitopt (an Optimizer subclass of another project, linked
// against the installed package): from then on MakeOptimizer, CheckOptimizerSettings, campaigns
// (experiments::RunCampaign, compare), chains and Registry() (gaitopt list) know it as
// `entry.name`, exactly as a built-in. `entry.options` documents and checks its "NAME.KEY"
// settings (a key it does not list is refused); `make` builds it from the settings (typically
// with objective::ApplyFields over its own fields). Register before using it: Registry()'s
// references are valid until the next registration. Throws objective::InputError when the name
// is taken or not letters, digits, '_', '-' and '.'.
void RegisterOptimizer(OptimizerEntry entry, OptimizerFactory make);

// Options of chains ("A>B").
std::vector<OptionDoc> ChainOptionDocs();

// Builds "name" or "A>B" with the settings whose key is "name.KEY" (or "chain.KEY" for a
// chain); throws std::invalid_argument naming an unknown optimizer (listing the known ones),
// an unknown key (listing the valid ones) or a bad value (with the expected range). Settings for
// other optimizers are ignored.
std::unique_ptr<Optimizer> MakeOptimizer(const std::string& spec, const OptionValues& settings);

// Checks that every "X.KEY" setting names an optimizer of `specs` (or "chain" when one is a
// chain) and one of its keys, with a valid value, and, when the problem's `dimension` is given,
// that each optimizer can run at that dimension (Optimizer::CheckDimension), and, when the
// objective's (name, number of objectives) is given, that each handles that many objectives
// (ObjectivesError); throws std::invalid_argument otherwise.
void CheckOptimizerSettings(const std::vector<std::string>& specs, const OptionValues& settings,
                            std::optional<int> dimension = std::nullopt,
                            std::optional<std::pair<std::string, int>> objective = std::nullopt);

}  // namespace gaitopt::optimizers
