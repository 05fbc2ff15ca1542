// gaitopt sweep: one campaign per value of a setting or optimizer option.
#include "experiments/sweep.hpp"

#include <iostream>

#include "app/campaign_command.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "app/run_setup.hpp"
#include "experiments/sweep_values.hpp"
#include "mpi/mpi_session.hpp"
#include "objective/parse.hpp"
#include "results/run_files.hpp"

namespace gaitopt::app {

namespace {

std::vector<std::string> SweepValues(const po::variables_map& vm) {
  auto text = [&](const char* name) {
    return vm.count(name) ? std::optional<std::string>(vm[name].as<std::string>()) : std::nullopt;
  };
  return experiments::ParseSweepValues(text("values"), text("range"), vm.count("log") > 0);
}

// Prints which campaign of the sweep runs and each optimizer's median.
class SweepPrinter : public experiments::SweepObserver {
 public:
  explicit SweepPrinter(std::string key) : key_(std::move(key)) {}
  void OnValueStarted(size_t i, size_t n, const std::string& value) override {
    std::cerr << "sweep " << key_ << " = " << value << " (" << i + 1 << "/" << n << ")\n";
  }
  void OnOptimizerSummarized(const std::string& optimizer, double median) override {
    std::cerr << "  " << optimizer << ": median " << results::CsvNumber(median) << "\n";
  }

 private:
  std::string key_;
};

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
  experiments::SweepSpec spec;
  spec.param = vm["param"].as<std::string>();
  spec.values = SweepValues(vm);
  spec.campaign = CampaignSpecFrom(vm, CommandLine(argc, argv, "sweep"));
  spec.campaign.stop = InterruptFlag();
  // Under mpirun/srun: the pool over every rank (alone: nullptr, a pool of its own).
  if (auto* session = mpi::Session::Current(); session && !spec.campaign.Validate())
    spec.campaign.evaluator = session->ProcessEvaluator(spec.campaign.threads);
  const bool quiet = vm.count("quiet") > 0;
  SweepPrinter printer(spec.param);
  const experiments::SweepOutcome outcome = experiments::RunSweep(spec, quiet ? nullptr : &printer);
  for (const auto& line : outcome.redone) std::cerr << "gaitopt: redone: " << line << "\n";
  if (!quiet) std::cout << outcome.csv << "wrote " << outcome.out << "/sweep.csv\n";
  return 0;
}

}  // namespace gaitopt::app
