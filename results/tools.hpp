// The external programs gaitopt calls, found in one place: Debian's Python with matplotlib (the
// plot and video scripts of share/gaitopt/scripts), Chromium and ffmpeg (videos).
#pragma once

#include <string>
#include <vector>

namespace gaitopt::results {

/// Quotes a word for /bin/sh.
std::string ShellQuote(const std::string& s);
/// $GAITOPT_PYTHON, Debian's /usr/bin/python3, then python3 on PATH: the first with matplotlib;
/// objective::InputError naming the interpreters tried otherwise.
std::string FindPython();
/// The path of scripts/NAME among the shipped files (SharePath("scripts/NAME")).
std::string ScriptPath(const std::string& name);
/// Runs python SCRIPT ARGS... (FindPython()); returns the script's exit code (1 when it did not
/// exit normally).
int RunPythonScript(const std::string& script, const std::vector<std::string>& args);
/// True when `program` is found on PATH (or is an executable path).
bool HaveProgram(const std::string& program);
/// Checks that the programs a video needs are there: ffmpeg on PATH and Chromium
/// ($GAITOPT_CHROMIUM, /usr/bin/chromium, chromium, chromium-browser or google-chrome);
/// InputError "<what> needs ffmpeg ..." otherwise.
void CheckVideoTools(const std::string& what);

}  // namespace gaitopt::results
