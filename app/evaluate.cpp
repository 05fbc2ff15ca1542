// gaitopt evaluate: the gait objective as a black box.
#include <iostream>
#include <sstream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/run_setup.hpp"
#include "objective/thread_pool.hpp"
#include "results/run_files.hpp"

namespace gaitopt::app {
namespace {

nlohmann::json EvaluationJson(const objective::Evaluation& e) {
  // Metric order: f_d, f_s, distance_m, sway_m, min_height_m, ks, kd (GaitProblem::MetricNames).
  nlohmann::json j = {{"fitness", results::JsonNumber(e.value)},
                      {"penalized", e.penalized},
                      {"feasible", e.feasible},
                      {"violation_m", results::JsonNumber(e.constraints.at(0))},
                      {"f_d", results::JsonNumber(e.metrics[0])},
                      {"f_s", results::JsonNumber(e.metrics[1])},
                      {"distance_m", results::JsonNumber(e.metrics[2])},
                      {"sway_m", results::JsonNumber(e.metrics[3])},
                      {"min_height_m", results::JsonNumber(e.metrics[4])},
                      {"ks", e.metrics[5]},
                      {"kd", e.metrics[6]}};
  if (!e.failure.empty()) j["failure"] = e.failure;
  if (!e.infeasible_reason.empty()) j["infeasible_reason"] = e.infeasible_reason;
  return j;
}

std::string EvaluationText(const objective::Evaluation& e) {
  std::ostringstream out;
  out.precision(6);
  out << "fitness       " << e.value << "\n"
      << "feasible      " << (e.feasible ? "yes" : "no") << "\n"
      << "f_d, f_s      " << e.metrics[0] << ", " << e.metrics[1] << "\n"
      << "distance      " << e.metrics[2] << " m\n"
      << "sway          " << e.metrics[3] << " m\n"
      << "min height    " << e.metrics[4] << " m\n"
      << "ks, kd        " << e.metrics[5] << ", " << e.metrics[6] << "\n";
  if (!e.failure.empty()) out << "failure       " << e.failure << "\n";
  if (!e.infeasible_reason.empty()) out << "infeasible    " << e.infeasible_reason << "\n";
  return out.str();
}

}  // namespace

int RunEvaluate(int argc, char** argv) {
  po::options_description options("gaitopt evaluate options");
  AddGenomeChoice(options);
  options.add_options()("stdin",
                        "read genomes from stdin, one per line (65 whitespace-separated numbers); "
                        "print one JSON object per line, in order")(
      "threads", po::value<int>()->default_value(1), "N: threads for --stdin batches (>= 1)")(
      "json", "print JSON instead of text")(
      "print-gait", "also print the decoded 9 x 16 angle table (rad) in the paper's layout");
  AddSettingOptions(options);
  po::variables_map vm;
  if (!ParseCommandLine(
          argc, argv, options,
          "Usage: gaitopt evaluate (--manual | --paper-optimized | --genome FILE | --run DIR | "
          "--stdin) [options]",
          &vm, nullptr, SettingsHelp())) {
    return 0;
  }
  if (GenomeChosen(vm) == (vm.count("stdin") > 0)) {
    throw UsageError(
        "choose exactly one of --manual, --paper-optimized, --genome FILE, --run DIR, --stdin");
  }
  const int threads = vm["threads"].as<int>();
  if (threads < 1 || threads > 256) {
    throw UsageError("--threads " + std::to_string(threads) + " is out of range: expected 1..256");
  }
  const objective::GaitSettings settings = GaitSettingsFrom(CollectSettings(vm), nullptr);
  const int dim = objective::kGaitDimension;

  std::vector<std::vector<double>> genomes;
  if (vm.count("stdin")) {
    genomes = ReadGenomeLines(std::cin, dim);
  } else {
    std::string source;
    genomes.push_back(ChooseGenome(vm, settings, &source));
  }
  const objective::GaitProblem problem = MakeGaitProblem(settings);
  std::vector<objective::Evaluation> results(genomes.size());
  objective::ThreadPool pool(threads);
  pool.ParallelFor(genomes.size(), [&](size_t i) { results[i] = problem.Evaluate(genomes[i]); });

  const bool json = vm.count("json") || vm.count("stdin");
  for (size_t i = 0; i < genomes.size(); ++i) {
    const sim::Gait gait = problem.Decode(genomes[i]);
    if (json) {
      nlohmann::json j = EvaluationJson(results[i]);
      if (vm.count("print-gait")) j["gait"] = results::GaitJson(gait);
      std::cout << j.dump() << "\n";
    } else {
      std::cout << EvaluationText(results[i]);
      if (vm.count("print-gait")) std::cout << "\n" << FormatGaitTable(gait);
    }
  }
  std::cout.flush();
  return 0;
}

}  // namespace gaitopt::app
