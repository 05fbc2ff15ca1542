// Sweeps: one campaign per value of a setting or optimizer option, and sweep.csv.
#pragma once

#include <string>
#include <vector>

#include "experiments/campaign.hpp"

namespace gaitopt::experiments {

// A sweep to run: `campaign` with `param` set to each of `values` in turn; campaign.out is the
// sweep folder, campaign i is written to out/<i+1>_<value>.
struct SweepSpec {
  // A setting (sim.friction, objective.angle_range, ...) or an optimizer option (ssga.pmutation).
  std::string param;
  // The values as text, at least one.
  std::vector<std::string> values;
  CampaignSpec campaign;
};

// n values from a to b (n >= 2), evenly or (log, a > 0, b > 0) logarithmically spaced, as text
// in round-trip precision. Throws objective::InputError on a bad range.
std::vector<std::string> SweepRange(double a, double b, long long n, bool log);
// The folder of value i: "<i+1>_<value with unsafe characters as _>".
std::string SweepFolderName(size_t i, const std::string& value);

// Follows a sweep; every method has a do-nothing default.
class SweepObserver {
 public:
  virtual ~SweepObserver() = default;
  // Campaign i (of n) starts.
  virtual void OnValueStarted(size_t i, size_t n, const std::string& value) {
    (void)i;
    (void)n;
    (void)value;
  }
  // Campaign i finished; one optimizer's median final value.
  virtual void OnOptimizerSummarized(const std::string& optimizer, double median) {
    (void)optimizer;
    (void)median;
  }
};

// What a finished sweep wrote.
struct SweepOutcome {
  std::string out;
  // The text of sweep.csv: value,optimizer,runs,median,iqr,q25,q75,min,max.
  std::string csv;
  // The damaged runs redone, as CampaignOutcome::redone, each after its campaign folder.
  std::vector<std::string> redone;
};

// The sweep command as a library call: resolves every campaign and builds every objective
// first (a bad value is refused before anything runs or is written, naming the value), decides
// the folder as a campaign does (results::PrepareResultFolder: sweep.json holds the sweep's
// identity, the values and every setting its records depend on), writes sweep.json, runs (or
// resumes) each campaign, then sweep.csv.
SweepOutcome RunSweep(const SweepSpec& spec, SweepObserver* observer = nullptr);

}  // namespace gaitopt::experiments
