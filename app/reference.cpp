// gaitopt reference list | archive CAMPAIGN --name NAME --out FILE | check NAME: the reference
// fields that ship, archiving a finished campaign as one, and rerunning a sample of a field's
// archived runs to show they are still what the code computes.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "experiments/reference_campaign.hpp"
#include "objective/checks.hpp"
#include "objective/parse.hpp"
#include "results/files.hpp"
#include "results/reference_archive.hpp"

namespace gaitopt::app {

namespace {

constexpr const char* kUsage =
    "Usage: gaitopt reference list\n"
    "       gaitopt reference archive CAMPAIGN --name NAME --out FILE\n"
    "       gaitopt reference check NAME --optimizers A,B [--seeds K] --out DIR\n"
    "list: the reference fields that ship (compare --reference NAME places new optimizers among\n"
    "them). archive: writes a finished campaign as a reference archive (its manifest, and every\n"
    "run's run.json, best.json and best-so-far trace; gzip-compressed when FILE ends in .gz, as\n"
    "the shipped fields are). check: reruns the archived runs of A,B on\n"
    "the field's first K seeds in a new campaign DIR and says whether each is identical, bit for\n"
    "bit (exit 1 when one is not).";

}  // namespace

int RunReference(int argc, char** argv) {
  po::options_description options("gaitopt reference options");
  options.add_options()("action", po::value<std::string>()->required(), "list, archive or check")(
      "target", po::value<std::string>(), "CAMPAIGN (archive) or NAME (check)")(
      "name", po::value<std::string>(), "NAME: the field's name (archive)")(
      "out", po::value<std::string>(), "FILE (archive) or DIR (check): new")(
      "optimizers", po::value<std::string>(), "A,B: the optimizers to rerun (check)")(
      "seeds", po::value<int>()->default_value(1), "K: the first K seeds (check)")(
      "threads", po::value<int>()->default_value(objective::DefaultThreads()),
      "N: threads (check)");
  po::positional_options_description positional;
  positional.add("action", 1).add("target", 1);
  po::variables_map vm;
  if (argc < 2) throw UsageError("reference needs an action: list, archive or check (see --help)");
  if (!ParseCommandLine(argc, argv, options, kUsage, &vm, &positional)) return 0;
  const std::string action = vm["action"].as<std::string>();
  const auto need = [&](const char* key, const char* what) {
    if (!vm.count(key) || vm[key].as<std::string>().empty())
      throw UsageError(std::string("reference ") + action + " needs " + what + " (see --help)");
    return vm[key].as<std::string>();
  };
  if (action == "list") {
    for (const auto& name : results::ReferenceFieldNames()) {
      const experiments::FieldSummary f = experiments::SummarizeField(name);
      std::string optimizers;
      for (const auto& o : f.optimizers) optimizers += (optimizers.empty() ? "" : ",") + o;
      std::string settings;
      for (const auto& [key, value] : f.settings)
        settings += (settings.empty() ? " (" : ", ") + key + " = " + value;
      char size[32];
      std::snprintf(size, sizeof size, "%.1f MB", static_cast<double>(f.bytes) / 1e6);
      std::cout << name << ": " << f.objective << (settings.empty() ? "" : settings + ")")
                << ", budget " << f.budget << ", " << f.seeds << " seeds from " << f.first_seed
                << ", " << f.runs << " runs of " << f.optimizers.size() << " optimizers ("
                << optimizers << ")"
                << (f.external ? " and " + std::to_string(f.external) + " recorded from outside"
                               : "")
                << ", " << size << "; regenerate with: " << f.command << "\n";
    }
    return 0;
  }
  if (action == "archive") {
    const std::string campaign = need("target", "a CAMPAIGN folder");
    const std::string name = need("name", "--name NAME");
    const std::string out = need("out", "--out FILE");
    if (std::filesystem::exists(out))
      throw UsageError("--out '" + out + "' exists: expected a new file (nothing overwritten)");
    const nlohmann::json archive =
        results::ArchiveCampaign(campaign, name, results::SessionCommands(campaign));
    results::WriteArchive(out, archive);  // compressed when FILE ends in .gz
    std::cout << "wrote " << out << ": " << archive["runs"].size() << " runs of " << name << "\n";
    return 0;
  }
  if (action == "check") {
    const std::string name = need("target", "a reference NAME");
    const auto optimizers =
        objective::SplitList(need("optimizers", "--optimizers A,B"), "optimizers");
    const std::string out = need("out", "--out DIR");
    const int threads = objective::CheckThreads(vm["threads"].as<int>());
    const auto reruns = experiments::CheckReferenceRuns(
        results::ReadReferenceField(name), optimizers, vm["seeds"].as<int>(), threads, out);
    int different = 0;
    for (const auto& r : reruns) {
      std::cout << r.optimizer << " seed " << r.seed << ": "
                << (r.identical ? "identical" : "DIFFERENT: " + r.difference) << "\n";
      different += r.identical ? 0 : 1;
    }
    std::cout << reruns.size() - different << " of " << reruns.size()
              << " archived runs reproduced bit for bit\n";
    return different ? 1 : 0;
  }
  throw UsageError("reference action '" + action + "' is unknown: expected list, archive or check");
}

}  // namespace gaitopt::app
