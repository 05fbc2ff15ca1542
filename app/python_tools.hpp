// The scripts gaitopt shells out to (scripts/plot.py, scripts/video.py) and Debian's python.
#pragma once

#include <string>
#include <vector>

namespace gaitopt::app {

// Quotes a word for /bin/sh.
std::string ShellQuote(const std::string& s);
// $GAITOPT_PYTHON, Debian's /usr/bin/python3, then python3 on PATH: the first with matplotlib;
// UsageError naming the interpreters tried otherwise.
std::string FindPython();
// The path of scripts/NAME in the source tree.
std::string ScriptPath(const std::string& name);
// Runs python SCRIPT ARGS...; returns the script's exit code (1 when it did not exit normally).
int RunPythonScript(const std::string& script, const std::vector<std::string>& args);
// True when `program` is found on PATH (or is an executable path).
bool HaveProgram(const std::string& program);

}  // namespace gaitopt::app
