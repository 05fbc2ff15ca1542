// Resolving what a run needs from the command line: the objective, the optimizer settings.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cli.hpp"
#include "objective/gait_problem.hpp"
#include "objective/problem.hpp"
#include "optimizers/optimizer.hpp"

namespace gaitopt::app {

// The objective of a run, resolved and validated.
struct ObjectiveChoice {
  // "gait" or a test function name.
  std::string name = "gait";
  int dimension = 65;
  objective::GaitSettings gait;
  // Every gait setting as text (for the records); empty for test functions.
  std::vector<std::pair<std::string, std::string>> settings_text;
};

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
// Builds the Problem (simulating the manual gait once for the gait).
std::unique_ptr<objective::Problem> MakeProblem(const ObjectiveChoice& choice);
// Builds the gait Problem; UsageError when the settings leave no d_m, s_m to normalize by.
objective::GaitProblem MakeGaitProblem(const objective::GaitSettings& settings);

// Adds --manual, --paper-optimized, --genome FILE and --run DIR.
void AddGenomeChoice(po::options_description& options);
// True when one of the genome options was given.
bool GenomeChosen(const po::variables_map& vm);
// The genome they choose (exactly one must be given); `source` describes it in words.
std::vector<double> ChooseGenome(const po::variables_map& vm,
                                 const objective::GaitSettings& settings, std::string* source);
// The best point of a gait run folder (its best.json, as --run DIR reads it), checked;
// UsageError naming the file otherwise.
std::vector<double> ReadBestGenome(const std::string& run);

// Refuses an --out folder that exists and is not empty (existing results are never overwritten).
void CheckFreshOutput(const std::string& out);
// Checks --threads (1..256).
int CheckThreads(int threads);
// Splits "a,b,c" into names (no empty items).
std::vector<std::string> SplitList(const std::string& text, const std::string& what);
// The values of sweep: exactly one of --values v1,v2,... and --range a:b:n (n values from a to b,
// logarithmic with `log`), as text; UsageError naming the malformed item.
std::vector<std::string> ParseSweepValues(const std::optional<std::string>& values,
                                          const std::optional<std::string>& range, bool log);
// The command line as a list of words (for the records).
std::vector<std::string> CommandLine(int argc, char** argv, const std::string& command);

}  // namespace gaitopt::app
