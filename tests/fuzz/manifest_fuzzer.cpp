// Fuzzes the readers of a damaged or edited manifest.json: the campaign reader (plot, the
// summaries) and the resume decision of compare and sweep (PrepareCampaignFolder), which must
// either refuse naming the file or return a manifest it can extend.
#include <nlohmann/json.hpp>

#include "experiments/campaign.hpp"
#include "objective/input_error.hpp"
#include "tests/fuzz/records_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gaitopt;
  fuzz::ReadCampaignWith(fuzz::Record::kManifest, data, size);
  // The folder now holds the fuzzed manifest; resume it with the template's configuration.
  static const nlohmann::json config = nlohmann::json::parse(fuzz::kManifestText)["config"];
  std::string out = fuzz::ScratchFolder().string();
  fuzz::Expecting<objective::InputError>([&] {
    const nlohmann::json manifest = experiments::PrepareCampaignFolder(&out, config, false);
    fuzz::Expect(out == fuzz::ScratchFolder().string(), "resume moved to another folder");
    // Targets may differ: a resume that changes only the targets is accepted and the campaign
    // then records the new ones (the reports are recomputed from the runs).
    auto without_targets = [](nlohmann::json c) {
      if (c.is_object()) c.erase("targets");
      return c;
    };
    fuzz::Expect(manifest.is_object() && manifest["sessions"].is_array() &&
                     without_targets(manifest["config"]) == without_targets(config),
                 "resumed manifest cannot be extended: " + manifest.dump());
  });
  return 0;
}
