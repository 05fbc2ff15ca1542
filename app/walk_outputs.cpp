#include "app/walk_outputs.hpp"

#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "app/python_tools.hpp"

namespace gaitopt::app {

namespace fs = std::filesystem;

namespace {

void CheckNewFile(const std::string& option, const std::string& path, const std::string& ext) {
  if (fs::exists(path)) {
    throw UsageError("--" + option + " '" + path +
                     "' exists: results are never overwritten (choose a new file)");
  }
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent))
    throw UsageError("--" + option + " '" + path + "': its folder does not exist");
  if (fs::path(path).extension() != ext)
    throw UsageError("--" + option + " '" + path + "': expected a file name ending in " + ext);
}

// Renders the page at `page_path` to `out` with scripts/video.py, through a temporary file.
void RenderVideo(const std::string& page_path, const std::string& out, const std::string& format,
                 double fps, int width, int height) {
  const std::string tmp = out + ".tmp-" + std::to_string(::getpid()) + "." + format;
  const int code =
      RunPythonScript(ScriptPath("video.py"),
                      {page_path, tmp, "--format", format, "--fps", std::to_string(fps), "--width",
                       std::to_string(width), "--height", std::to_string(height)});
  if (code != 0) {
    std::error_code ec;
    fs::remove(tmp, ec);
    throw UsageError("rendering " + out + " failed (scripts/video.py exit " + std::to_string(code) +
                     ")");
  }
  fs::rename(tmp, out);
}

}  // namespace

void AddWalkOutputOptions(po::options_description& options) {
  options.add_options()("html", po::value<std::string>(),
                        "FILE.html: the 3-D walk viewer, one self-contained page")(
      "video", po::value<std::string>(), "FILE.mp4: a video of the walk (ffmpeg, Chromium)")(
      "gif", po::value<std::string>(), "FILE.gif: an animated GIF of the walk (ffmpeg, Chromium)")(
      "layout", po::value<std::string>()->default_value("side"),
      "side | ghost: several gaits side by side, or on one spot with the later ones translucent")(
      "fps", po::value<double>()->default_value(30),
      "N: frames per second of the page's poses and of the video, (0, 60]");
}

WalkOutputs CheckWalkOutputs(const po::variables_map& vm) {
  WalkOutputs o;
  if (vm.count("html")) o.html = vm["html"].as<std::string>();
  if (vm.count("video")) o.video = vm["video"].as<std::string>();
  if (vm.count("gif")) o.gif = vm["gif"].as<std::string>();
  o.fps = vm["fps"].as<double>();
  if (!(o.fps > 0 && o.fps <= 60))
    throw UsageError("--fps " + std::to_string(o.fps) + " is invalid: expected (0, 60]");
  const std::string layout = vm["layout"].as<std::string>();
  if (layout == "ghost") {
    o.layout = results::WalkLayout::kGhost;
  } else if (layout != "side") {
    throw UsageError("--layout '" + layout + "' is invalid: expected side or ghost");
  }
  if (!o.html.empty()) CheckNewFile("html", o.html, ".html");
  if (!o.video.empty()) CheckNewFile("video", o.video, ".mp4");
  if (!o.gif.empty()) CheckNewFile("gif", o.gif, ".gif");
  if (!o.video.empty() || !o.gif.empty()) {
    const std::string option = o.video.empty() ? "--gif" : "--video";
    if (!HaveProgram("ffmpeg"))
      throw UsageError(option + " needs ffmpeg, which is not on PATH (apt-get install ffmpeg)");
    bool chromium = false;
    for (const char* c : {"/usr/bin/chromium", "chromium", "chromium-browser", "google-chrome"})
      chromium = chromium || HaveProgram(c);
    if (const char* env = std::getenv("GAITOPT_CHROMIUM")) chromium = HaveProgram(env);
    if (!chromium)
      throw UsageError(option + " needs Chromium, which is not found (apt-get install chromium)");
  }
  return o;
}

void WriteWalkOutputs(const WalkOutputs& outputs, results::WalkPageSpec page) {
  page.layout = outputs.layout;
  page.fps = outputs.fps;
  if (!outputs.html.empty()) {
    const results::WalkPageOutcome w = results::WriteWalkPage(page, outputs.html);
    std::cout << "wrote " << outputs.html << " (" << w.bytes / 1024 << " kB, " << w.frames[0]
              << " frames)\n";
  }
  if (outputs.video.empty() && outputs.gif.empty()) return;
  // The videos are the page itself, rendered frame by frame.
  const std::string out = outputs.video.empty() ? outputs.gif : outputs.video;
  const std::string page_path =
      (fs::path(out).parent_path() / (".walk-" + std::to_string(::getpid()) + ".html")).string();
  results::WriteWalkPage(page, page_path);
  try {
    if (!outputs.video.empty()) {
      RenderVideo(page_path, outputs.video, "mp4", outputs.fps, 800, 500);
      std::cout << "wrote " << outputs.video << "\n";
    }
    if (!outputs.gif.empty()) {
      RenderVideo(page_path, outputs.gif, "gif", outputs.fps, 480, 300);
      std::cout << "wrote " << outputs.gif << "\n";
    }
  } catch (...) {
    std::error_code ec;
    fs::remove(page_path, ec);
    throw;
  }
  fs::remove(page_path);
}

}  // namespace gaitopt::app
