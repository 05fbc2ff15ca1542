// gaitopt suite: optimizers placed on every problem of the benchmark suite against its field.
#include "experiments/suite.hpp"

#include <iostream>

#include "app/cli.hpp"
#include "app/interrupt.hpp"
#include "app/run_setup.hpp"
#include "mpi/mpi_session.hpp"
#include "objective/parse.hpp"
#include "results/suite_report.hpp"

namespace gaitopt::app {

int RunSuite(int argc, char** argv) {
  po::options_description options("gaitopt suite options");
  options.add_options()(
      "optimizers", po::value<std::string>(),
      "A,B,...: the optimizers to place (names from gaitopt list, X>Y chains, or variants "
      "NAME=BASE with --set NAME.KEY=VALUE)")(
      "problems", po::value<std::string>(),
      "P,Q,...: the problems to run (default: every problem of the suite, gaitopt suite --list)")(
      "suite", po::value<std::string>()->default_value(experiments::SuiteSpec().suite),
      "NAME|FILE: the shipped suite, or a suite file")(
      "threads", po::value<int>()->default_value(objective::DefaultThreads()),
      "T: threads shared by the runs (records do not depend on it)")(
      "out", po::value<std::string>(),
      "DIR: suite folder (created, or resumed): DIR/<problem> is each problem's campaign")(
      "list", "list the suite's problems, each with its field, and stop")("quiet",
                                                                          "no table at the end");
  AddSettingOptions(options);
  po::variables_map vm;
  if (!ParseCommandLine(
          argc, argv, options,
          "Usage: gaitopt suite --optimizers A,B --out DIR [--problems P,Q] [options]\n"
          "Runs only the optimizers' runs on every problem of the benchmark suite, each against "
          "the problem's shipped reference field (its objective, settings, budget and seeds), "
          "and writes per problem the campaign that compare --reference writes, plus the suite's "
          "ranks, aggregated ECDF and Friedman test. The same command resumes.",
          &vm)) {
    return 0;
  }
  experiments::SuiteSpec spec;
  spec.suite = vm["suite"].as<std::string>();
  if (vm.count("list")) {
    const experiments::SuiteDefinition suite = experiments::ReadSuite(spec.suite);
    for (const auto& p : suite.problems)
      std::cout << p.name << ": field " << p.reference << "; " << p.reason << "\n";
    return 0;
  }
  if (!vm.count("out")) throw UsageError("--out is required: expected the suite's folder");
  if (!vm.count("optimizers"))
    throw UsageError("--optimizers is required: expected the optimizers to place (A,B,...)");
  spec.optimizers = objective::SplitList(vm["optimizers"].as<std::string>(), "optimizers");
  if (vm.count("problems"))
    spec.problems = objective::SplitList(vm["problems"].as<std::string>(), "problems");
  spec.settings = CollectSettings(vm);
  spec.out = vm["out"].as<std::string>();
  spec.threads = objective::CheckThreads(vm["threads"].as<int>());
  spec.command = CommandLine(argc, argv, "suite");
  spec.stop = InterruptFlag();
  if (auto* session = mpi::Session::Current())
    spec.evaluator = session->ProcessEvaluator(spec.threads);
  const experiments::SuiteOutcome outcome = experiments::RunSuite(spec);
  for (size_t i = 0; i < outcome.problems.size(); ++i) {
    const auto& c = outcome.campaigns[i];
    std::cerr << "gaitopt: " << outcome.problems[i].name << ": " << c.runs_executed
              << " runs run, against " << c.reference << " (" << c.out << ")\n";
    for (const auto& name : c.in_reference)
      std::cerr << "gaitopt: " << name << " is in " << c.reference
                << " already: 0 runs to do there\n";
  }
  if (!vm.count("quiet")) {
    std::cout << results::SuiteTableText(outcome.records, outcome.optimizers) << "wrote "
              << outcome.out << "/{suite.json,suite.csv,suite_ecdf.csv,suite_score.csv} and "
              << outcome.problems.size() << " campaigns: " << outcome.runs_executed << " runs in "
              << outcome.wall_time_s << " s; gaitopt report " << outcome.out
              << " draws the suite's page\n";
  }
  return 0;
}

}  // namespace gaitopt::app
