// Reading what a run needs from the command line: the objective, the genome, common checks.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "experiments/sweep_values.hpp"
#include "objective/objective_factory.hpp"
#include "objective/parse.hpp"
#include "optimizers/optimizer.hpp"
#include "results/run_files.hpp"

namespace gaitopt::app {

// The objective of a run, resolved and validated (objective/objective_factory.hpp).
using ObjectiveChoice = objective::ObjectiveSpec;
using objective::CheckThreads;
using objective::MakeGaitProblem;
using objective::MakeProblem;
using results::CheckFreshOutput;

// Adds --objective and --dim.
void AddObjectiveOptions(po::options_description& options);
// Reads --objective/--dim and the sim./objective. settings; the remaining (optimizer) settings
// go to `optimizer_settings`. Throws UsageError on bad input.
ObjectiveChoice ResolveObjective(const po::variables_map& vm,
                                 optimizers::OptionValues* optimizer_settings);
// The same from explicit KEY=VALUE pairs (in place of those of --config/--set).
ObjectiveChoice ResolveObjective(const po::variables_map& vm,
                                 const std::vector<std::pair<std::string, std::string>>& kv,
                                 optimizers::OptionValues* optimizer_settings);

// Adds --manual, --paper-optimized, --genome FILE and --run DIR.
void AddGenomeChoice(po::options_description& options);
// True when one of the genome options was given.
bool GenomeChosen(const po::variables_map& vm);
// The genome they choose (exactly one must be given); `source` describes it in words.
std::vector<double> ChooseGenome(const po::variables_map& vm,
                                 const objective::GaitSettings& settings, std::string* source);

// Splits "a,b,c" into names (no empty items): the library's rule.
using objective::SplitList;
// The command line as a list of words (for the records).
std::vector<std::string> CommandLine(int argc, char** argv, const std::string& command);

}  // namespace gaitopt::app
