// Fuzzes the campaign reader on a damaged trace.csv (resume, plot and the summaries read it).
#include "tests/fuzz/records_fuzz.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gaitopt::fuzz::ReadCampaignWith(gaitopt::fuzz::Record::kTrace, data, size);
  return 0;
}
