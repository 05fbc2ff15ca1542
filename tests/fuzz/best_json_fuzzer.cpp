// Fuzzes the readers of best.json: the campaign reader (resume, plot, summaries) and --run DIR
// (evaluate, replay, sensitivity), which takes a gait run's best point from it.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "app/run_setup.hpp"
#include "results/run_files.hpp"
#include "tests/fuzz/records_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitopt;
  fuzz::ReadCampaignWith(fuzz::Record::kBest, data, size);
  static const std::filesystem::path run =
      std::filesystem::temp_directory_path() / ("gaitopt-fuzz-run-" + std::to_string(getpid()));
  std::filesystem::create_directories(run);
  fuzz::WriteText(run / "best.json", std::string(reinterpret_cast<const char*>(data), size));
  fuzz::Expecting<app::UsageError>([&] {
    const auto x = results::ReadRunBest(run.string());
    fuzz::Expect(x.size() == 65, "wrong size");
    for (double v : x) fuzz::Expect(v >= 0.0 && v <= 1.0, "accepted value outside [0, 1]");
  });
  return 0;
}
