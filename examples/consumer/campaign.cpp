// An optimizer of this project, not of gaitopt's, in gaitopt campaigns through the installed
// package: registered with gaitopt's registry, it runs a 3-seed campaign on the sphere beside
// random search (with an option of its own), is interrupted after its first run and resumed with
// records identical to an uninterrupted campaign's, and is compared against a reference field
// (an archived campaign) by running its runs alone. Usage: campaign_consumer DIR (a new folder).
#include "experiments/campaign.hpp"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>

#include "experiments/interrupted.hpp"
#include "experiments/reference_campaign.hpp"
#include "objective/budgeted_problem.hpp"
#include "objective/fields.hpp"
#include "optimizers/registry.hpp"
#include "results/reference_archive.hpp"
#include "results/run_folder.hpp"

namespace {

namespace experiments = gaitopt::experiments;
namespace objective = gaitopt::objective;
namespace optimizers = gaitopt::optimizers;
namespace results = gaitopt::results;

// The optimizer's options, declared as gaitopt declares its own.
struct HillOptions {
  double sigma = 0.2;
  std::optional<objective::InputError> Validate() const;
};
const std::vector<objective::Field<HillOptions>>& HillFields() {
  static const std::vector<objective::Field<HillOptions>> fields = {
      objective::RealField<HillOptions>("sigma", "Gaussian step size (box units)",
                                        &HillOptions::sigma, 0, 1, true)};
  return fields;
}
std::optional<objective::InputError> HillOptions::Validate() const {
  return objective::ValidateFields("hill", HillFields(), *this);
}

// A (1+1) hill climber: Gaussian steps from the centre, clamped to the box, kept when no worse.
class Hill : public optimizers::Optimizer {
 public:
  explicit Hill(HillOptions options) : options_(options) {}
  std::string Name() const override { return "hill"; }
  optimizers::OptionValues Options() const override {
    return objective::FieldValues("hill", HillFields(), options_);
  }

 protected:
  std::pair<optimizers::Termination, std::string> DoRun(
      objective::BudgetedProblem& problem, const optimizers::RunContext& context) const override {
    std::mt19937_64 rng(context.seed);
    std::normal_distribution<double> step(0.0, options_.sigma);
    std::vector<double> x(static_cast<size_t>(problem.Dimension()), 0.5);
    double best = problem.Cost(problem.Evaluate(x));
    while (problem.Remaining() > 0) {
      std::vector<double> y = x;
      for (auto& v : y) v = std::clamp(v + step(rng), 0.0, 1.0);
      const double cost = problem.Cost(problem.Evaluate(y));
      if (cost <= best) best = cost, x = y;
    }
    return {optimizers::Termination::kBudgetExhausted, ""};
  }

 private:
  HillOptions options_;
};

experiments::CampaignSpec Sphere(const std::string& out, std::vector<std::string> names) {
  experiments::CampaignSpec spec;
  spec.optimizers = std::move(names);
  spec.budget = 60;
  spec.seeds = 3;
  spec.objective = "sphere";
  spec.dimension = 5;
  spec.threads = 2;
  spec.out = out;
  if (std::find(spec.optimizers.begin(), spec.optimizers.end(), "hill") != spec.optimizers.end())
    spec.settings = {{"hill.sigma", "0.1"}};
  return spec;
}

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Sets the stop flag once the first run is recorded.
struct StopAfterFirstRun : experiments::CampaignObserver {
  std::atomic<bool>* stop;
  explicit StopAfterFirstRun(std::atomic<bool>* s) : stop(s) {}
  void OnRunRecorded(const std::string&, std::uint64_t) override { *stop = true; }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: campaign_consumer DIR\n";
    return 2;
  }
  const std::string dir = argv[1];
  try {
    optimizers::RegisterOptimizer({"hill", "a (1+1) hill climber of the consumer project", {}},
                                  [](const optimizers::OptionValues& settings) {
                                    return std::unique_ptr<optimizers::Optimizer>(new Hill(
                                        objective::ApplyFields("hill", HillFields(), settings)));
                                  });
    // A whole campaign, then the same campaign interrupted after its first run and resumed.
    const auto whole = experiments::RunCampaign(Sphere(dir + "/whole", {"hill", "random"}));
    std::cout << "hill campaign: " << whole.runs_executed << " runs\n";
    std::atomic<bool> stop{false};
    auto spec = Sphere(dir + "/resumed", {"hill", "random"});
    spec.stop = &stop;
    StopAfterFirstRun observer(&stop);
    bool interrupted = false;
    try {
      experiments::RunCampaign(spec, &observer);
    } catch (const experiments::Interrupted&) {
      interrupted = true;
    }
    stop = false;
    const auto resumed = experiments::RunCampaign(spec);
    bool identical = interrupted;
    for (const char* name : {"hill", "random"})
      for (std::uint64_t seed = 1; seed <= 3; ++seed)
        identical =
            identical && Slurp(results::RunFolder(dir + "/whole", name, seed) + "/trace.csv") ==
                             Slurp(results::RunFolder(dir + "/resumed", name, seed) + "/trace.csv");
    std::cout << "interrupted and resumed (" << resumed.runs_executed
              << " runs the second time): records " << (identical ? "identical" : "DIFFERENT")
              << "\n";
    // Against a reference field: random's campaign archived, hill's runs alone beside it.
    experiments::RunCampaign(Sphere(dir + "/field", {"random"}));
    const std::string archive = dir + "/field.json";
    std::ofstream(archive) << results::ArchiveCampaign(dir + "/field", "consumer-field", "").dump();
    const auto against =
        experiments::RunReferenceCampaign(archive, Sphere(dir + "/against", {"hill"}));
    std::cout << "against the field: " << against.runs_executed << " runs, "
              << against.report.optimizers.size() << " optimizers reported\n";
    return identical ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "campaign_consumer: " << e.what() << "\n";
    return 1;
  }
}
