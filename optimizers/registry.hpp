// The one explicit table of optimizers: names, summaries, options, factories.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "optimizers/optimizer.hpp"

namespace gaitopt::optimizers {

// One option as documented by `gaitopt list`.
struct OptionDoc {
  std::string key, default_value, range, description;
};

// One registered optimizer.
struct OptimizerEntry {
  std::string name;
  // What it does, in one line.
  std::string summary;
  std::vector<OptionDoc> options;
};

// Every optimizer, in a stable order (ssga, cmaes, crs2, isres, ceres, random).
const std::vector<OptimizerEntry>& Registry();
// Options of chains ("A>B").
std::vector<OptionDoc> ChainOptionDocs();

// Builds "name" or "A>B" with the settings whose key is "name.KEY" (or "chain.KEY" for a
// chain); throws std::invalid_argument naming an unknown optimizer (listing the known ones),
// an unknown key (listing the valid ones) or a bad value (with the expected range). Settings for
// other optimizers are ignored.
std::unique_ptr<Optimizer> MakeOptimizer(const std::string& spec, const OptionValues& settings);

// Checks that every "X.KEY" setting names an optimizer of `specs` (or "chain" when one is a
// chain) and one of its keys; throws std::invalid_argument otherwise.
void CheckOptimizerSettings(const std::vector<std::string>& specs, const OptionValues& settings);

}  // namespace gaitopt::optimizers
