// The one table of gaitopt's sub-commands: main() dispatches from it, `gaitopt --help` prints its
// index from it, and the command reference (cmake/man_pages.cmake: man pages and commands.txt;
// docs/commands.md's list) is made or checked from it. A new command is its file (app/NAME.cpp
// defining its Run function in gaitopt::app), one row of Commands() in app/commands.cpp, and its
// file in app/CMakeLists.txt.
#pragma once

#include <string>
#include <vector>

namespace gaitopt::app {

// One sub-command: `gaitopt NAME [options]`.
struct Command {
  const char* name;
  // What it does, in one line (the help index).
  const char* summary;
  // Its entry point: argv[0] is the command's name.
  int (*run)(int argc, char** argv);
  // Whether it spreads its evaluations over every MPI rank under mpirun/srun (the others run on
  // rank 0 alone while the workers wait).
  bool mpi;
};

// Every command, in the order of the help index.
const std::vector<Command>& Commands();
// The command called `name`, or nullptr.
const Command* FindCommand(const std::string& name);
// The text of `gaitopt --help`: usage, the commands' index, MPI and exit codes.
std::string UsageText();
// "evaluate, optimize, ... or report": every command's name, for an error message.
std::string CommandNames();

}  // namespace gaitopt::app
