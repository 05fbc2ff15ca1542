// The walk's pictures on the command line: --html (the viewer page), --video (MP4), --gif, shared
// by gaitopt replay and gaitopt view.
#pragma once

#include <string>

#include "app/cli.hpp"
#include "results/walk_page.hpp"

namespace gaitopt::app {

// Adds --html FILE, --video FILE, --gif FILE, --layout side|ghost, --fps N.
void AddWalkOutputOptions(po::options_description& options);

// The requested outputs, checked before anything runs: each a new file in an existing folder,
// ffmpeg and Chromium present for videos. UsageError naming the value otherwise.
struct WalkOutputs {
  std::string html, video, gif;
  double fps = 30;
  results::WalkLayout layout = results::WalkLayout::kSideBySide;
  bool Any() const { return !html.empty() || !video.empty() || !gif.empty(); }
};
WalkOutputs CheckWalkOutputs(const po::variables_map& vm);

// Writes the outputs of `outputs` from the replays of `page` and prints what it wrote.
void WriteWalkOutputs(const WalkOutputs& outputs, results::WalkPageSpec page);

}  // namespace gaitopt::app
