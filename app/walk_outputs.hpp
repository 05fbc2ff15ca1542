// The walk's pictures on the command line: --html (the viewer page), --video (MP4), --gif, shared
// by gaitopt replay and gaitopt view.
#pragma once

#include <string>

#include "app/cli.hpp"
#include "results/walk_media.hpp"

namespace gaitopt::app {

// Adds --html FILE, --video FILE, --gif FILE, --layout side|ghost, --fps N.
void AddWalkOutputOptions(po::options_description& options);

// The requested outputs from the options, checked before anything runs
// (results::CheckWalkOutputs). UsageError naming the value otherwise.
using results::WalkOutputs;
WalkOutputs WalkOutputsFrom(const po::variables_map& vm);

// Writes the outputs (results::WriteWalkOutputs) and prints what it wrote.
void PrintWalkOutputs(const WalkOutputs& outputs, const results::WalkPageSpec& page);

}  // namespace gaitopt::app
