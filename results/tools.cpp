#include "results/tools.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <iostream>

#include "objective/input_error.hpp"
#include "results/share.hpp"

namespace gaitopt::results {

namespace {

bool HasMatplotlib(const std::string& python) {
  const std::string cmd = ShellQuote(python) + " -c 'import matplotlib' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string FindPython() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("GAITOPT_PYTHON")) candidates.push_back(env);
  candidates.push_back("/usr/bin/python3");
  candidates.push_back("python3");
  for (const auto& c : candidates)
    if (HasMatplotlib(c)) return c;
  std::string tried;
  for (const auto& c : candidates) tried += (tried.empty() ? "" : ", ") + c;
  throw objective::InputError(
      "no Python with matplotlib found (tried " + tried +
      "): install it with `apt-get install python3-matplotlib` (scripts/setup.sh does), "
      "or point GAITOPT_PYTHON at an interpreter that has it");
}

std::string ScriptPath(const std::string& name) { return SharePath("scripts/" + name); }

int RunPythonScript(const std::string& script, const std::vector<std::string>& args) {
  std::string cmd = ShellQuote(FindPython()) + " " + ShellQuote(script);
  for (const auto& a : args) cmd += " " + ShellQuote(a);
  const int status = std::system(cmd.c_str());
  if (!WIFEXITED(status)) return 1;
  return WEXITSTATUS(status);
}

bool HaveProgram(const std::string& program) {
  const std::string cmd = "command -v " + ShellQuote(program) + " >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

void CheckVideoTools(const std::string& what) {
  if (!HaveProgram("ffmpeg"))
    throw objective::InputError(what +
                                " needs ffmpeg, which is not on PATH (apt-get install ffmpeg)");
  bool chromium = false;
  for (const char* c : {"/usr/bin/chromium", "chromium", "chromium-browser", "google-chrome"})
    chromium = chromium || HaveProgram(c);
  if (const char* env = std::getenv("GAITOPT_CHROMIUM")) chromium = HaveProgram(env);
  if (!chromium)
    throw objective::InputError(what +
                                " needs Chromium, which is not found (apt-get install chromium)");
}

}  // namespace gaitopt::results
