#include "results/walk_media.hpp"

#include <unistd.h>

#include <filesystem>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "results/tools.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;
using objective::InputError;

namespace {

void CheckNewFile(const std::string& option, const std::string& path, const std::string& ext) {
  if (fs::exists(path)) {
    throw InputError(option + " '" + path +
                     "' exists: results are never overwritten (choose a new file)");
  }
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent))
    throw InputError(option + " '" + path + "': its folder does not exist");
  if (fs::path(path).extension() != ext)
    throw InputError(option + " '" + path + "': expected a file name ending in " + ext);
}

// Renders the page at `page_path` to `out` with the shipped video.py, through a temporary file.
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
    throw InputError("rendering " + out + " failed (scripts/video.py exit " + std::to_string(code) +
                     ")");
  }
  fs::rename(tmp, out);
}

}  // namespace

WalkLayout ParseWalkLayout(const std::string& text) {
  if (text == "ghost") return WalkLayout::kGhost;
  if (text != "side")
    throw InputError("layout", "", "", "layout '" + text + "' is invalid: expected side or ghost");
  return WalkLayout::kSideBySide;
}

void CheckWalkOutputs(const WalkOutputs& o) {
  if (!(o.fps > 0 && o.fps <= kMaxFps))
    throw InputError("fps", "", "",
                     "fps " + objective::FormatNumber(o.fps) + " is invalid: expected (0, " +
                         objective::FormatNumber(kMaxFps) + "]");
  if (!o.html.empty()) CheckNewFile("html", o.html, ".html");
  if (!o.video.empty()) CheckNewFile("video", o.video, ".mp4");
  if (!o.gif.empty()) CheckNewFile("gif", o.gif, ".gif");
  if (!o.video.empty() || !o.gif.empty()) CheckVideoTools(o.video.empty() ? "gif" : "video");
}

std::vector<std::string> WriteWalkOutputs(const WalkOutputs& outputs, WalkPageSpec page) {
  CheckWalkOutputs(outputs);
  page.layout = outputs.layout;
  page.fps = outputs.fps;
  std::vector<std::string> written;
  if (!outputs.html.empty()) {
    const WalkPageOutcome w = WriteWalkPage(page, outputs.html);
    written.push_back("wrote " + outputs.html + " (" + std::to_string(w.bytes / 1024) + " kB, " +
                      std::to_string(w.frames[0]) + " frames)");
  }
  if (outputs.video.empty() && outputs.gif.empty()) return written;
  // The videos are the page itself, rendered frame by frame.
  const std::string out = outputs.video.empty() ? outputs.gif : outputs.video;
  const std::string page_path =
      (fs::path(out).parent_path() / (".walk-" + std::to_string(::getpid()) + ".html")).string();
  WriteWalkPage(page, page_path);
  try {
    if (!outputs.video.empty()) {
      RenderVideo(page_path, outputs.video, "mp4", outputs.fps, 800, 500);
      written.push_back("wrote " + outputs.video);
    }
    if (!outputs.gif.empty()) {
      RenderVideo(page_path, outputs.gif, "gif", outputs.fps, 480, 300);
      written.push_back("wrote " + outputs.gif);
    }
  } catch (...) {
    std::error_code ec;
    fs::remove(page_path, ec);
    throw;
  }
  fs::remove(page_path);
  return written;
}

}  // namespace gaitopt::results
