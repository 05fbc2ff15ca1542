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
  if (argc >= 2 && !std::strcmp(argv[1], "--commands")) {  // for the build's command reference
    for (const auto& command : Commands()) std::cout << command.name << "\n";
    return 0;
  }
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
    std::cout << UsageText();
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  try {
    if (const Command* found = FindCommand(command)) return found->run(argc - 1, argv + 1);
    std::cerr << "gaitopt: error: unknown command '" << command << "': expected " << CommandNames()
              << " (see gaitopt --help)\n";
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
