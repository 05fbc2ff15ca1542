// Shared pieces of the command line: errors, settings from --config/--set, genome files, JSON.
#pragma once

#include <boost/program_options.hpp>
#include <istream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "objective/gait_problem.hpp"
#include "objective/gait_settings.hpp"
#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"
#include "results/config_file.hpp"

namespace gaitopt::app {

namespace po = boost::program_options;

// A problem with the user's input: printed as "gaitopt: error: ...", exit code 2. The libraries
// throw the same type for bad input.
using UsageError = objective::InputError;

// Adds --set and --config to a sub-command's options.
void AddSettingOptions(po::options_description& options);
// The KEY: value pairs of a --config file's text (results/config_file.hpp).
using results::ParseConfigText;
// One --set item KEY=VALUE split at the first '='; UsageError when malformed.
std::pair<std::string, std::string> ParseSetItem(const std::string& item);
// The "KEY=VALUE" pairs of --config FILE|PRESET (results::ReadConfig) then --set, in that order.
std::vector<std::pair<std::string, std::string>> CollectSettings(const po::variables_map& vm);
// Gait settings from defaults + collected pairs whose key starts with "sim." or "objective.";
// other keys are returned in `rest` (or rejected when rest is null). Validated.
using objective::GaitSettingsFrom;
// Help text listing every sim/objective setting with its default and unit.
std::string SettingsHelp();

// Parses argv for one sub-command; prints help and returns false on --help.
bool ParseCommandLine(int argc, char** argv, const po::options_description& options,
                      const std::string& usage, po::variables_map* vm,
                      const po::positional_options_description* positional = nullptr,
                      const std::string& extra_help = "");

// The numbers of a --targets list "a,b,..."; UsageError naming an item that is not a number.
std::vector<double> ParseTargetList(const std::string& text);
// Reads a whole file; UsageError naming the path when it cannot.
std::string ReadFile(const std::string& path);
// Parses JSON text; UsageError naming `what` on malformed JSON.
nlohmann::json ParseJson(const std::string& text, const std::string& what);
// What --optimizer accepts, for the help of optimize and calibrate: gaitopt's own optimizers by
// name (from the registry), pagmo.NAME, nlopt.NAME, or a chain A>B.
std::string OptimizerNameHelp();
// A library error as the command line says it: when the error's field() is filled by an option
// of the command being run (the option table ParseCommandLine read: "budget" by --budget,
// "first_seed" by --first-seed), its name at the start of the message becomes the flag
// ("--budget 0 is invalid ..."), and every other field the message names in backquotes becomes
// its flag too (or its bare name when no option of the command sets it); other errors are said
// as they are.
std::string ForCommandLine(const objective::InputError& error);
// Checks a genome: `dim` finite values in [0,1]; UsageError naming the bad value otherwise.
void CheckGenome(const std::vector<double>& x, int dim, const std::string& where);
// Parses and checks genome JSON text {"x": [...]}; UsageError naming `where` otherwise.
std::vector<double> ParseGenomeJson(const std::string& text, int dim, const std::string& where);
// Reads {"x": [...]} from a file and checks it.
std::vector<double> ReadGenomeFile(const std::string& path, int dim);

// The decoded gait as the paper's table: rows joints 1..9, columns steps 1..16, plus gains.
std::string FormatGaitTable(const sim::Gait& gait);

}  // namespace gaitopt::app
