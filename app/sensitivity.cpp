// gaitopt sensitivity: which parameters matter, around a gait (or a test-function point).
#include "results/sensitivity.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/run_setup.hpp"
#include "objective/gait_problem.hpp"
#include "objective/parse.hpp"
#include "results/run_files.hpp"

namespace gaitopt::app {

namespace fs = std::filesystem;

namespace {

// Parameter list: names ("ks", "step3.joint5", "x4") or indices, or all.
std::vector<int> ParseParameters(const po::variables_map& vm, const objective::Problem& problem) {
  std::vector<int> out;
  const int n = problem.Dimension();
  if (!vm.count("params")) {
    for (int i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  for (const auto& item : SplitList(vm["params"].as<std::string>(), "--params")) {
    int found = -1;
    for (int i = 0; i < n; ++i)
      if (problem.VariableName(i) == item) found = i;
    if (found < 0) {
      const auto index = objective::ParseInteger(item);
      if (index && *index >= 0 && *index < n) found = static_cast<int>(*index);
    }
    if (found < 0) {
      throw UsageError("--params item '" + item + "' is unknown: expected a parameter name (" +
                       problem.VariableName(0) + ", " + problem.VariableName(1) + ", ..., " +
                       problem.VariableName(n - 1) + ") or an index 0.." + std::to_string(n - 1));
    }
    out.push_back(found);
  }
  return out;
}

std::string Metric(const objective::Problem& problem, const objective::Evaluation& e,
                   const std::string& name) {
  const auto names = problem.MetricNames();
  for (size_t i = 0; i < names.size() && i < e.metrics.size(); ++i)
    if (names[i] == name) return results::CsvNumber(e.metrics[i]);
  return "";
}

}  // namespace

int RunSensitivity(int argc, char** argv) {
  po::options_description options("gaitopt sensitivity options");
  AddGenomeChoice(options);
  options.add_options()("method", po::value<std::string>()->default_value("oat"), "oat | morris")(
      "params", po::value<std::string>(),
      "a,b,...: parameters by name (ks, kd, step3.joint5) or index (default all)")(
      "points", po::value<int>()->default_value(11),
      "N: values per parameter across [0,1] (oat, >= 2)")(
      "trajectories", po::value<int>()->default_value(10),
      "R: Morris trajectories, R (n + 1) evaluations (>= 1)")(
      "levels", po::value<int>()->default_value(4), "p: Morris grid levels (even, >= 2)")(
      "radius", po::value<double>()->default_value(0.5),
      "r: Morris box [base - r, base + r] clipped to [0,1], (0, 0.5]")(
      "seed", po::value<unsigned long long>()->default_value(1), "S: Morris seed")(
      "threads", po::value<int>()->default_value(1), "T: threads")(
      "out", po::value<std::string>()->required(),
      "DIR: new folder for sensitivity.csv / morris.csv");
  AddObjectiveOptions(options);
  AddSettingOptions(options);
  po::variables_map vm;
  if (!ParseCommandLine(
          argc, argv, options,
          "Usage: gaitopt sensitivity [--manual | --paper-optimized | --genome FILE | --run DIR] "
          "--method oat|morris --out DIR\n(test functions: --objective NAME --dim N, base point "
          "0.5)",
          &vm, nullptr, SettingsHelp())) {
    return 0;
  }
  const std::string method = vm["method"].as<std::string>();
  if (method != "oat" && method != "morris")
    throw UsageError("--method '" + method + "' is unknown: expected oat or morris");
  const int threads = CheckThreads(vm["threads"].as<int>());
  optimizers::OptionValues rest;
  const ObjectiveChoice choice = ResolveObjective(vm, &rest);
  if (!rest.empty())
    throw UsageError("setting '" + rest[0].first + "' does not apply to sensitivity");
  const int points = vm["points"].as<int>(), trajectories = vm["trajectories"].as<int>(),
            levels = vm["levels"].as<int>();
  const double radius = vm["radius"].as<double>();
  if (points < 2)
    throw UsageError("--points " + std::to_string(points) + " is invalid: expected >= 2");
  if (trajectories < 1)
    throw UsageError("--trajectories " + std::to_string(trajectories) +
                     " is invalid: expected >= 1");
  if (levels < 2 || levels % 2)
    throw UsageError("--levels " + std::to_string(levels) +
                     " is invalid: expected an even number >= 2");
  if (!(radius > 0 && radius <= 0.5))
    throw UsageError("--radius " + objective::FormatNumber(radius) +
                     " is out of range: expected (0, 0.5]");
  std::string source = "centre";
  std::vector<double> base(choice.dimension, 0.5);
  if (choice.name == "gait") {
    if (GenomeChosen(vm)) {
      base = ChooseGenome(vm, choice.gait, &source);
    } else {
      source = "manual gait (Table 1)";
    }
  } else if (GenomeChosen(vm)) {
    throw UsageError("--manual/--paper-optimized/--genome/--run need --objective gait");
  }
  const std::string out = vm["out"].as<std::string>();
  CheckFreshOutput(out);
  const auto problem = MakeProblem(choice);
  const std::vector<int> params = ParseParameters(vm, *problem);

  objective::ThreadPool pool(threads);
  nlohmann::json meta = {
      {"method", method},
      {"objective", choice.name},
      {"dimension", choice.dimension},
      {"base_source", source},
      {"base", base},
      {"context", results::ContextBlock(CommandLine(argc, argv, "sensitivity"))}};
  std::ostringstream csv, ranking;
  std::vector<std::pair<double, int>> order;  // (score, parameter) for the printed ranking
  if (method == "oat") {
    const auto design = results::OneAtATime(*problem, base, params, points, pool);
    csv << "parameter,index,value,fitness,distance_m,sway_m,min_height_m,feasible\n";
    for (const auto& p : design) {
      csv << problem->VariableName(p.parameter) << "," << p.parameter << ","
          << results::CsvNumber(p.value) << "," << results::CsvNumber(p.evaluation.value) << ","
          << Metric(*problem, p.evaluation, "distance_m") << ","
          << Metric(*problem, p.evaluation, "sway_m") << ","
          << Metric(*problem, p.evaluation, "min_height_m") << ","
          << (p.evaluation.feasible ? 1 : 0) << "\n";
    }
    // Ranked by the range of fitness over the feasible points (an infeasible point's fitness
    // says nothing about the gait); infeasible_points counts the others.
    ranking << "parameter,index,fitness_min,fitness_max,range,infeasible_points\n";
    for (int param : params) {
      double lo = INFINITY, hi = -INFINITY;
      int infeasible = 0;
      for (const auto& p : design) {
        if (p.parameter != param) continue;
        if (!p.evaluation.feasible || !std::isfinite(p.evaluation.value)) {
          ++infeasible;
          continue;
        }
        lo = std::min(lo, p.evaluation.value);
        hi = std::max(hi, p.evaluation.value);
      }
      const double range = std::isfinite(hi - lo) ? hi - lo : 0.0;
      order.push_back({range, param});
      ranking << problem->VariableName(param) << "," << param << "," << results::CsvNumber(lo)
              << "," << results::CsvNumber(hi) << "," << results::CsvNumber(range) << ","
              << infeasible << "\n";
    }
    meta["points"] = points;
  } else {
    const auto m = results::Morris(*problem, base, radius, trajectories, levels,
                                   vm["seed"].as<unsigned long long>(), pool);
    csv << "parameter,index,mu_star,mu,sigma\n";
    for (int param : params) {
      csv << problem->VariableName(param) << "," << param << ","
          << results::CsvNumber(m.mu_star[param]) << "," << results::CsvNumber(m.mu[param]) << ","
          << results::CsvNumber(m.sigma[param]) << "\n";
      order.push_back({m.mu_star[param], param});
    }
    meta["trajectories"] = trajectories;
    meta["levels"] = levels;
    meta["radius"] = radius;
    meta["seed"] = vm["seed"].as<unsigned long long>();
    meta["evaluations"] = m.evaluations;
  }
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw UsageError("cannot create --out '" + out + "': " + ec.message());
  if (method == "oat") {
    results::WriteFileAtomically(out + "/sensitivity.csv", csv.str());
    results::WriteFileAtomically(out + "/sensitivity_ranking.csv", ranking.str());
  } else {
    results::WriteFileAtomically(out + "/morris.csv", csv.str());
  }
  results::WriteFileAtomically(out + "/sensitivity.json", meta.dump(2) + "\n");
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  const char* what = method == "oat" ? "fitness range over feasible points" : "mu*";
  std::cout << "most sensitive (" << what << "):";
  for (size_t i = 0; i < std::min<size_t>(5, order.size()); ++i)
    std::cout << " " << problem->VariableName(order[i].second) << " "
              << results::CsvNumber(order[i].first);
  std::cout << "\nleast sensitive:";
  for (size_t i = order.size() > 5 ? order.size() - 5 : 0; i < order.size(); ++i)
    std::cout << " " << problem->VariableName(order[i].second) << " "
              << results::CsvNumber(order[i].first);
  std::cout << "\nwrote " << out << "\n";
  return 0;
}

}  // namespace gaitopt::app
