// gaitopt sweep: one campaign per value of a setting or optimizer option.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/campaign_command.hpp"
#include "app/commands.hpp"
#include "objective/parse.hpp"
#include "results/run_files.hpp"

namespace gaitopt::app {

namespace fs = std::filesystem;

namespace {

std::string FolderName(size_t i, const std::string& value) {
  std::string safe;
  for (char c : value)
    safe += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-') ? c : '_';
  return std::to_string(i + 1) + "_" + safe;
}

}  // namespace

int RunSweep(int argc, char** argv) {
  po::options_description options("gaitopt sweep options");
  options.add_options()("param", po::value<std::string>()->required(),
                        "KEY: a setting (sim.friction, objective.angle_range, ...) or optimizer "
                        "option (ssga.pmutation, ...)")("values", po::value<std::string>(),
                                                        "v1,v2,...: the values")(
      "range", po::value<std::string>(), "a:b:n: n values from a to b")(
      "log", "space --range logarithmically");
  AddCampaignOptions(options);
  po::variables_map vm;
  if (!ParseCommandLine(argc, argv, options,
                        "Usage: gaitopt sweep --param KEY (--values v1,v2,... | --range a:b:n "
                        "[--log]) --out DIR [compare options]\n"
                        "One campaign per value under DIR (resumable), sweep.csv, and gaitopt plot "
                        "DIR -> sweep.png.",
                        &vm, nullptr, SettingsHelp())) {
    return 0;
  }
  const std::string key = vm["param"].as<std::string>();
  const std::vector<std::string> values = ParseSweepValues(
      vm.count("values") ? std::optional<std::string>(vm["values"].as<std::string>())
                         : std::nullopt,
      vm.count("range") ? std::optional<std::string>(vm["range"].as<std::string>()) : std::nullopt,
      vm.count("log") > 0);
  const std::string out = vm["out"].as<std::string>();
  const auto base_kv = CollectSettings(vm);
  for (const auto& [k, v] : base_kv)
    if (k == key)
      throw UsageError("--param " + key + " is also given by --set/--config: remove one");

  // Resolve every campaign first: a bad value is refused before anything runs or is written.
  std::vector<CampaignRequest> requests;
  for (size_t i = 0; i < values.size(); ++i) {
    auto kv = base_kv;
    kv.emplace_back(key, values[i]);
    try {
      requests.push_back(
          ResolveCampaign(vm, kv, (fs::path(out) / FolderName(i, values[i])).string()));
    } catch (const UsageError& e) {
      throw UsageError("--param " + key + " value '" + values[i] + "': " + e.what());
    }
    requests.back().command = CommandLine(argc, argv, "sweep");
    requests.back().quiet = true;
  }
  std::vector<std::unique_ptr<objective::Problem>> problems;
  for (size_t i = 0; i < requests.size(); ++i) {
    try {
      problems.push_back(MakeProblem(requests[i].choice));
    } catch (const UsageError& e) {
      throw UsageError("--param " + key + " value '" + values[i] + "': " + e.what());
    }
  }
  const nlohmann::json sweep = {{"param", key},
                                {"values", values},
                                {"optimizers", requests[0].config.optimizers},
                                {"objective", requests[0].config.objective}};
  const fs::path sweep_path = fs::path(out) / "sweep.json";
  if (fs::exists(sweep_path)) {
    const nlohmann::json existing = ParseJson(ReadFile(sweep_path.string()), sweep_path.string());
    if (existing != sweep) {
      throw UsageError("--out '" + out + "' holds another sweep (" + existing.value("param", "?") +
                       "): use the same options to resume it, or another --out");
    }
  } else if (fs::exists(out) && !fs::is_empty(out)) {
    throw UsageError("--out '" + out + "' is not empty and holds no sweep: choose a new folder");
  }
  fs::create_directories(out);
  results::WriteFileAtomically(sweep_path.string(), sweep.dump(2) + "\n");

  std::ostringstream csv;
  csv << "value,optimizer,runs,median,iqr,q25,q75,min,max\n";
  const bool quiet = vm.count("quiet") > 0;
  for (size_t i = 0; i < requests.size(); ++i) {
    if (!quiet)
      std::cerr << "sweep " << key << " = " << values[i] << " (" << i + 1 << "/" << values.size()
                << ")\n";
    const auto runs = ExecuteCampaign(requests[i], *problems[i]);
    const results::ReportSpec spec = results::ReadReportSpec(requests[i].out);
    for (const auto& name : requests[i].config.optimizers) {
      const results::FinalStats st = results::SummarizeFinals(spec, runs, name);
      if (st.runs == 0) continue;
      csv << values[i] << "," << name << "," << st.runs << "," << results::CsvNumber(st.median)
          << "," << results::CsvNumber(st.iqr) << "," << results::CsvNumber(st.q25) << ","
          << results::CsvNumber(st.q75) << "," << results::CsvNumber(st.min) << ","
          << results::CsvNumber(st.max) << "\n";
      if (!quiet) std::cerr << "  " << name << ": median " << results::CsvNumber(st.median) << "\n";
    }
  }
  results::WriteFileAtomically(out + "/sweep.csv", csv.str());
  if (!quiet) std::cout << csv.str() << "wrote " << out << "/sweep.csv\n";
  return 0;
}

}  // namespace gaitopt::app
