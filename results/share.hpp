// Where gaitopt's shipped files are: the viewer page and its scripts, the plot and video scripts,
// the paper's targets, the robot files and the examples (share/gaitopt/ of an install, and of the
// build tree). Found relative to the running program, never through the build machine's source
// path, so the same binary works from the build tree and from any install prefix.
#pragma once

#include <string>
#include <vector>

namespace gaitopt::results {

/// The folder of the shipped files: $GAITOPT_DATA_DIR when set (it must hold them); otherwise the
/// first of DIR/share/gaitopt, DIR/../share/gaitopt, DIR/../../share/gaitopt and
/// DIR/../../../share/gaitopt that holds them, where DIR is the folder of the executable or
/// shared object this code runs in (build/gaitopt finds build/share/gaitopt, PREFIX/bin/gaitopt
/// PREFIX/share/gaitopt, the Python module in PREFIX/lib/python3/dist-packages the same).
/// A folder holds them when it has data/viewer/walk.html. Throws objective::InputError naming
/// every folder it tried.
std::string ShareDir();

/// ShareDir() + "/" + relative, checked to exist ("data/viewer", "scripts/plot.py",
/// "data/paper_targets.json"); InputError naming the path otherwise.
std::string SharePath(const std::string& relative);

/// The folders ShareDir() looks in, in order (for messages and tests).
std::vector<std::string> ShareCandidates();

/// The names (without ".json" or ".json.gz") of the JSON files in ShareDir()/data/`folder`
/// ("reference", "presets", "suite"), sorted, each once; none when the folder is missing.
std::vector<std::string> ShippedJsonNames(const std::string& folder);

/// Whether an argument that takes a shipped file's name or a path is a path: it holds a '/' or
/// ends in ".json" or ".json.gz".
bool NamesAPath(const std::string& argument);

}  // namespace gaitopt::results
