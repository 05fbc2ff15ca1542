#include "results/figures.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "objective/input_error.hpp"
#include "results/files.hpp"
#include "results/plot_data.hpp"
#include "results/tools.hpp"

namespace gaitopt::results {

namespace fs = std::filesystem;
using objective::InputError;

namespace {

std::string PlotScript() {
  if (const char* env = std::getenv("GAITOPT_PLOT_SCRIPT")) return env;
  return ScriptPath("plot.py");
}

// The plot data of the folder, refused when a campaign in it has nothing to draw.
nlohmann::json CheckedPlotData(const PlotSpec& spec) {
  PlotDataOptions options;
  options.weighted = spec.weighted;
  options.only = spec.only;
  nlohmann::json data = PlotData(spec.dir, options);
  if (data["kind"] == "campaign" && data["optimizers"].empty())
    throw InputError("'" + spec.dir +
                     "' holds no finished run yet: nothing to plot (a run is finished when its "
                     "run.json is written)");
  return data;
}

// A file that holds the plot data while the script draws it, removed when it goes out of scope.
// Named NAME.tmp.PID, so that RemoveStaleTemporaries removes it when a killed process left it.
class PlotDataFile {
 public:
  PlotDataFile(const std::string& dir, const nlohmann::json& data) {
    static std::atomic<unsigned> count{0};
    path_ = (fs::path(dir) /
             ("plot_data." + std::to_string(count++) + ".json.tmp." + std::to_string(getpid())))
                .string();
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out << data.dump() << "\n";
    out.close();
    if (!out) {
      std::error_code ec;
      fs::remove(path_, ec);
      throw WriteError("cannot write the plot data '" + path_ + "' (is " + dir + " writable?)");
    }
  }
  ~PlotDataFile() {
    std::error_code ec;
    fs::remove(path_, ec);
  }
  PlotDataFile(const PlotDataFile&) = delete;
  PlotDataFile& operator=(const PlotDataFile&) = delete;
  const std::string& Path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace

void Plot(const PlotSpec& spec) {
  const nlohmann::json data = CheckedPlotData(spec);
  const std::string script = PlotScript();
  if (!fs::exists(script))
    throw InputError("plot script not found at " + script + " (set GAITOPT_PLOT_SCRIPT)");
  const PlotDataFile file(spec.dir, data);
  const int code = RunPythonScript(script, {file.Path()});
  if (code == 0) return;
  if (code == 2) throw InputError("the plot script refused " + spec.dir + " (" + script + ")");
  throw std::runtime_error("the plot script failed on " + spec.dir + " (" + script + ", exit " +
                           std::to_string(code) + ")");
}

}  // namespace gaitopt::results
