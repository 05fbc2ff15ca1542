#include "app/cli.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "objective/checks.hpp"
#include "objective/parse.hpp"
#include "optimizers/registry.hpp"
#include "results/config_file.hpp"

namespace gaitopt::app {

void AddSettingOptions(po::options_description& options) {
  options.add_options()("set", po::value<std::vector<std::string>>()->composing(),
                        "KEY=VALUE: override one setting (repeatable); keys listed below")(
      "config", po::value<std::string>(),
      "FILE|PRESET: JSON object of settings {\"KEY\": value, ...}, or a shipped preset's name "
      "(gaitopt list), applied before --set");
}

std::pair<std::string, std::string> ParseSetItem(const std::string& item) {
  const auto eq = item.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw UsageError("--set '" + item + "' is malformed: expected KEY=VALUE");
  }
  return {item.substr(0, eq), item.substr(eq + 1)};
}

std::vector<std::pair<std::string, std::string>> CollectSettings(const po::variables_map& vm) {
  std::vector<std::pair<std::string, std::string>> out;
  if (vm.count("config")) {
    out = results::ReadConfig(vm["config"].as<std::string>());
  }
  if (vm.count("set")) {
    for (const auto& item : vm["set"].as<std::vector<std::string>>())
      out.push_back(ParseSetItem(item));
  }
  return out;
}

std::string SettingsHelp() {
  std::ostringstream out;
  out << "Settings (--set KEY=VALUE or --config FILE|PRESET):\n";
  const objective::GaitSettings defaults;
  for (const auto& k : objective::SettingKeys()) {
    std::string head = "  " + k.key + " = " + k.get(defaults);
    if (!k.unit.empty()) head += " " + k.unit;
    out << head;
    for (size_t pad = head.size(); pad < 44; ++pad) out << ' ';
    out << " " << k.description << "\n";
  }
  return out.str();
}

namespace {

// The long names of the options of the command being run (one per process: ParseCommandLine
// fills it), from which ForCommandLine finds the flag that fills a field.
std::set<std::string>& CommandFlags() {
  static std::set<std::string> flags;
  return flags;
}

}  // namespace

namespace {

// Where a command's documentation is installed: its man page (the command's name from its usage
// line, "Usage: gaitopt NAME ...") and the HTML site.
std::string DocumentationLine(const std::string& usage) {
  const std::string lead = "Usage: gaitopt ";
  std::string name;
  if (usage.rfind(lead, 0) == 0) {
    for (size_t i = lead.size(); i < usage.size() && usage[i] != ' ' && usage[i] != '\n'; ++i)
      name += usage[i];
  }
  return "\nDocumentation: man gaitopt" + (name.empty() ? "" : "-" + name) +
         "; the HTML site in /usr/share/doc/gaitopt/html/ (Debian package gaitopt-doc).\n";
}

}  // namespace

bool ParseCommandLine(int argc, char** argv, const po::options_description& options,
                      const std::string& usage, po::variables_map* vm,
                      const po::positional_options_description* positional,
                      const std::string& extra_help) {
  po::options_description all(options);
  all.add_options()("help,h", "print this help");
  for (const auto& option : all.options()) CommandFlags().insert(option->long_name());
  try {
    po::command_line_parser parser(argc, argv);
    // No prefix guessing: "--seed" is not silently "--seeds".
    parser.options(all).style(po::command_line_style::default_style &
                              ~po::command_line_style::allow_guessing);
    if (positional) parser.positional(*positional);
    po::store(parser.run(), *vm);
    if (vm->count("help")) {
      std::cout << usage << "\n\n" << all << "\n" << extra_help << DocumentationLine(usage);
      return false;
    }
    po::notify(*vm);
  } catch (const po::unknown_option& e) {
    std::vector<std::string> names;
    for (const auto& o : all.options()) names.push_back(o->long_name());
    std::string name = e.get_option_name();
    while (!name.empty() && name[0] == '-') name.erase(0, 1);
    throw UsageError("unrecognised option '" + e.get_option_name() + "'" +
                     objective::DidYouMean(name, names, "--") + " (see --help)");
  } catch (const po::error& e) {
    throw UsageError(std::string(e.what()) + " (see --help)");
  }
  return true;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError("cannot read '" + path + "': no such file or not readable");
  std::ostringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

nlohmann::json ParseJson(const std::string& text, const std::string& what) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {  // also a number that overflows a double
    throw UsageError(what + " is not valid JSON: " + e.what());
  }
}

std::string ForCommandLine(const objective::InputError& error) {
  // A spec field is filled by the option of the same name (an underscore is a dash:
  // first_seed <- --first-seed); a field that no option of this command fills (a setting key,
  // an optimizer option, a positional folder) keeps its name.
  const auto as_flag = [](std::string field) {
    std::replace(field.begin(), field.end(), '_', '-');
    return CommandFlags().count(field) ? "--" + field : std::string();
  };
  const std::string flag = as_flag(error.field());
  std::string message = flag.empty() ? std::string(error.what()) : error.Renamed(flag);
  // Other fields named in backquotes (`extend`): the flag that sets each, or the bare name.
  std::string out;
  for (size_t at = 0; at < message.size();) {
    const size_t open = message.find('`', at);
    const size_t close = open == std::string::npos ? open : message.find('`', open + 1);
    if (close == std::string::npos) {
      out += message.substr(at);
      break;
    }
    const std::string field = message.substr(open + 1, close - open - 1);
    const std::string named = as_flag(field);
    out += message.substr(at, open - at) + (named.empty() ? field : named);
    at = close + 1;
  }
  return out;
}

std::vector<double> ParseTargetList(const std::string& text) {
  std::vector<double> targets;
  for (const auto& item : objective::SplitList(text, "--targets")) {
    const auto v = objective::ParseReal(item);
    if (!v) throw UsageError("--targets item '" + item + "' is not a number");
    targets.push_back(*v);
  }
  return targets;
}

std::string OptimizerNameHelp() {
  std::string own;
  for (const auto& entry : optimizers::Registry())
    if (entry.name.find('.') == std::string::npos) own += (own.empty() ? "" : ", ") + entry.name;
  return "NAME: an optimizer of gaitopt list: gaitopt's own (" + own +
         "), pagmo.NAME (pagmo2's algorithms), nlopt.NAME (NLopt's); or a chain A>B";
}

void CheckGenome(const std::vector<double>& x, int dim, const std::string& where) {
  if (auto problem = objective::PointError(x, dim, where)) throw UsageError(*problem);
}

std::vector<double> ParseGenomeJson(const std::string& text, int dim, const std::string& where) {
  const nlohmann::json j = ParseJson(text, where);
  if (!j.is_object() || !j.contains("x") || !j["x"].is_array()) {
    throw UsageError(where + " must hold {\"x\": [" + std::to_string(dim) + " numbers]}");
  }
  std::vector<double> x;
  for (size_t i = 0; i < j["x"].size(); ++i) {
    const auto& v = j["x"][i];
    if (!v.is_number()) {
      throw UsageError(where + ": x[" + std::to_string(i) + "] = " + v.dump() +
                       " is not a number: expected a finite number in [0, 1]");
    }
    x.push_back(v.get<double>());
  }
  CheckGenome(x, dim, where);
  return x;
}

std::vector<double> ReadGenomeFile(const std::string& path, int dim) {
  return ParseGenomeJson(ReadFile(path), dim, "genome file " + path);
}

std::string FormatGaitTable(const sim::Gait& gait) {
  std::ostringstream out;
  char buf[32];
  std::snprintf(buf, sizeof buf, "ks = %.4f, kd = %.4f\n", gait.ks, gait.kd);
  out << buf << "joint\\step";
  for (int s = 0; s < sim::kSteps; ++s) {
    std::snprintf(buf, sizeof buf, "%7d", s + 1);
    out << buf;
  }
  out << "\n";
  for (int j = 0; j < sim::kJoints; ++j) {
    std::snprintf(buf, sizeof buf, "%10d", j + 1);
    out << buf;
    for (int s = 0; s < sim::kSteps; ++s) {
      std::snprintf(buf, sizeof buf, "%7.2f", gait.angles[s][j] == 0 ? 0.0 : gait.angles[s][j]);
      out << buf;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace gaitopt::app
