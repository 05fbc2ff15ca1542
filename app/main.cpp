// gaitopt: fair, reproducible optimizer comparisons on the simulated tripod gait.
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "experiments/campaign.hpp"
#include "mpi/mpi_session.hpp"
#include "results/campaign_report.hpp"
#include "results/run_files.hpp"

namespace {

constexpr const char* kUsage =
    R"(gaitopt - compare optimizers on the simulated three-legged robot's gait

Usage: gaitopt <command> [options]     (gaitopt <command> --help for its options)

Commands:
  evaluate   evaluate gait genomes (manual, paper-optimized, a file, or stdin) as a black box
  optimize   run one optimizer on the gait or a test function under an exact budget
  compare    head-to-head campaign: optimizers x seeds under one budget, with statistics
  list       list the optimizers with their options, defaults and ranges
  sweep      one campaign per value of a setting or optimizer option
  sensitivity  one-at-a-time profiles or Morris elementary effects of the parameters
  replay     record one gait's walk in full (trajectory, steps) for pictures
  calibrate  fit sim.* settings to measured walks (system identification)
  summarize  rewrite a campaign's summaries from its runs (external runs included)
  transfer   walk a gait campaign's best gaits on held-out robot instances (overfitting)
  reference  the shipped reference fields: list, archive a campaign as one, check it reruns
  landscape  exploratory landscape features (ELA) of the gait and the test functions
  plot       render the PNG figures of a campaign, sweep, sensitivity or replay folder
  view       the 3-D walk viewer page (and MP4/GIF videos) of one or more replay folders
  report     a campaign's report page: table, statistics, figures, the best gait's viewer

Under mpirun/srun every rank runs the same command: rank 0 owns it, every rank contributes
its --threads workers to one evaluation pool (see README "Cluster use").

Exit codes: 0 success, 2 bad input (nothing written), 1 internal error.
)";

int RunCommand(int argc, char** argv);

}  // namespace

int main(int argc, char** argv) {
  // Under mpirun/srun: MPI up, same binary and options on every rank; the workers serve.
  gaitopt::mpi::Session session(argc, argv);
  if (!session.Mismatch().empty()) {
    if (session.Rank() == 0) std::cerr << "gaitopt: error: " << session.Mismatch() << "\n";
    return 2;
  }
  if (session.Rank() != 0) return session.ServeAsWorker();
  const int code = RunCommand(argc, argv);
  session.Stop();
  return code;
}

namespace {

int RunCommand(int argc, char** argv) {
  using namespace gaitopt::app;
  if (argc >= 2 && !std::strcmp(argv[1], "--version")) {
    const auto context = gaitopt::results::ContextBlock({});
    const std::string mpi = gaitopt::mpi::LibraryVersion();
    std::cout << "gaitopt " << context["gaitopt_version"].get<std::string>() << " ("
              << context["git_revision"].get<std::string>() << "), "
              << (mpi.empty() ? "without MPI" : "with MPI: " + mpi) << "\n";
    return 0;
  }
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    std::cout << kUsage;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  try {
    if (command == "evaluate") return RunEvaluate(argc - 1, argv + 1);
    if (command == "optimize") return RunOptimize(argc - 1, argv + 1);
    if (command == "list") return RunList(argc - 1, argv + 1);
    if (command == "compare") return RunCompare(argc - 1, argv + 1);
    if (command == "plot") return RunPlot(argc - 1, argv + 1);
    if (command == "replay") return RunReplay(argc - 1, argv + 1);
    if (command == "sweep") return RunSweep(argc - 1, argv + 1);
    if (command == "sensitivity") return RunSensitivity(argc - 1, argv + 1);
    if (command == "calibrate") return RunCalibrate(argc - 1, argv + 1);
    if (command == "summarize") return RunSummarize(argc - 1, argv + 1);
    if (command == "view") return RunView(argc - 1, argv + 1);
    if (command == "report") return RunReport(argc - 1, argv + 1);
    if (command == "transfer") return RunTransfer(argc - 1, argv + 1);
    if (command == "reference") return RunReference(argc - 1, argv + 1);
    if (command == "landscape") return RunLandscape(argc - 1, argv + 1);
    std::cerr
        << "gaitopt: error: unknown command '" << command
        << "': expected evaluate, optimize, list, compare, sweep, sensitivity, calibrate, "
           "replay, summarize, transfer, reference, landscape, plot, view or report (see gaitopt "
           "--help)\n";
    return 2;
  } catch (const gaitopt::experiments::Interrupted& e) {
    std::cerr << "gaitopt: " << e.what() << "\n";
    return InterruptExitCode();
  } catch (const UsageError& e) {
    std::cerr << "gaitopt: error: " << ForCommandLine(e) << "\n";
    return 2;
  } catch (const gaitopt::results::RecordError& e) {  // a damaged record, named
    std::cerr << "gaitopt: error: " << e.what() << "\n";
    return 2;
  } catch (const gaitopt::results::WriteError& e) {  // disk full, permissions: not a bug
    std::cerr << "gaitopt: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "gaitopt: internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace
