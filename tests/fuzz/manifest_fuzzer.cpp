// Fuzzes the campaign reader on a damaged manifest (resume, plot and the summaries read it).
#include "tests/fuzz/records_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gaitopt::fuzz::ReadCampaignWith(gaitopt::fuzz::Record::kManifest, data, size);
  return 0;
}
