// pagmo2's single- and multi-objective algorithms as gaitopt optimizers "pagmo.<name>": one
// adapter, one table (algorithms.cpp). Every pagmo option is forwarded with its pagmo name and
// default.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "optimizers/entry.hpp"
#include "optimizers/optimizer.hpp"

namespace gaitopt::optimizers {

// The registry entries of every pagmo algorithm, in the table's order ("pagmo.sga", ...).
const std::vector<OptimizerEntry>& PagmoEntries();

// Builds "pagmo.<name>" with the settings "pagmo.<name>.KEY"; throws std::invalid_argument on an
// unknown name or key (listing the valid ones) or a bad value (with its range). Other settings
// are ignored.
std::unique_ptr<Optimizer> MakePagmoOptimizer(const std::string& name,
                                              const OptionValues& settings);

}  // namespace gaitopt::optimizers
