#include "app/commands.hpp"

#include <algorithm>

namespace gaitopt::app {

// The sub-commands' entry points, each defined in its app/NAME.cpp: each parses its own options
// and returns the exit code.
int RunEvaluate(int argc, char** argv);
int RunOptimize(int argc, char** argv);
int RunList(int argc, char** argv);
int RunCompare(int argc, char** argv);
int RunPlot(int argc, char** argv);
int RunReplay(int argc, char** argv);
int RunSweep(int argc, char** argv);
int RunSensitivity(int argc, char** argv);
int RunSummarize(int argc, char** argv);
int RunCalibrate(int argc, char** argv);
int RunView(int argc, char** argv);
int RunReport(int argc, char** argv);
int RunTransfer(int argc, char** argv);
int RunReference(int argc, char** argv);
int RunLandscape(int argc, char** argv);
int RunSuite(int argc, char** argv);

const std::vector<Command>& Commands() {
  static const std::vector<Command> table = {
      {"evaluate",
       "evaluate gait genomes (manual, paper-optimized, a file, or stdin) as a black box",
       RunEvaluate, false},
      {"optimize", "run one optimizer on the gait or a test function under an exact budget",
       RunOptimize, true},
      {"compare", "head-to-head campaign: optimizers x seeds under one budget, with statistics",
       RunCompare, true},
      {"list", "list the optimizers with their options, defaults and ranges", RunList, false},
      {"sweep", "one campaign per value of a setting or optimizer option", RunSweep, true},
      {"sensitivity", "one-at-a-time profiles or Morris elementary effects of the parameters",
       RunSensitivity, true},
      {"replay", "record one gait's walk in full (trajectory, steps) for pictures", RunReplay,
       false},
      {"calibrate", "fit sim.* settings to measured walks (system identification)", RunCalibrate,
       true},
      {"summarize", "rewrite a campaign's summaries from its runs (external runs included)",
       RunSummarize, false},
      {"transfer", "walk a gait campaign's best gaits on held-out robot instances (overfitting)",
       RunTransfer, true},
      {"reference",
       "the shipped reference fields: list, archive a campaign as one, check it reruns",
       RunReference, false},
      {"suite", "place optimizers on every problem of the benchmark suite against its fields",
       RunSuite, true},
      {"landscape", "exploratory landscape features (ELA) of the gait and the test functions",
       RunLandscape, true},
      {"plot", "render the PNG figures of a campaign, sweep, sensitivity or replay folder", RunPlot,
       false},
      {"view", "the 3-D walk viewer page (and MP4/GIF videos) of one or more replay folders",
       RunView, false},
      {"report", "a campaign's report page: table, statistics, figures, the best gait's viewer",
       RunReport, false},
  };
  return table;
}

const Command* FindCommand(const std::string& name) {
  for (const auto& command : Commands())
    if (name == command.name) return &command;
  return nullptr;
}

std::string CommandNames() {
  std::string names;
  const auto& table = Commands();
  for (size_t i = 0; i < table.size(); ++i)
    names += std::string(i == 0 ? "" : i + 1 == table.size() ? " or " : ", ") + table[i].name;
  return names;
}

std::string UsageText() {
  std::string text =
      "gaitopt - compare optimizers on the simulated three-legged robot's gait\n\n"
      "Usage: gaitopt <command> [options]     (gaitopt <command> --help for its options)\n\n"
      "Commands:\n";
  std::string mpi;
  for (const auto& command : Commands()) {
    std::string name = command.name;
    name.resize(std::max<size_t>(name.size() + 2, 11), ' ');
    text += "  " + name + command.summary + "\n";
    if (command.mpi) mpi += (mpi.empty() ? "" : ", ") + std::string(command.name);
  }
  text +=
      "\nUnder mpirun/srun every rank runs the same command: rank 0 owns it, and every rank\n"
      "contributes its --threads workers to one evaluation pool in " +
      mpi +
      ".\n\n"
      "Exit codes: 0 success, 2 bad input (nothing written), 1 internal error.\n\n"
      "Documentation: man gaitopt-<command> (its --help as a man page); the HTML site whose\n"
      "pages the help texts name (instances.html, records.html, ...) is\n"
      "/usr/share/doc/gaitopt/html/ (Debian package gaitopt-doc).\n";
  return text;
}

}  // namespace gaitopt::app
