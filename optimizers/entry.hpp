// How an optimizer is listed: its name, one-line summary and documented options. The registry
// and the pagmo and NLopt tables that feed it share this, so neither includes the other.
#pragma once

#include <string>
#include <vector>

namespace gaitopt::optimizers {

// One option as documented by `gaitopt list`.
struct OptionDoc {
  std::string key, default_value, range, description;
};

// One registered optimizer.
struct OptimizerEntry {
  std::string name;
  // What it does, in one line.
  std::string summary;
  std::vector<OptionDoc> options;
};

}  // namespace gaitopt::optimizers
