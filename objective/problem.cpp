// The defaults of the Problem interface that need a complete nlohmann::json.
#include "objective/problem.hpp"

#include <nlohmann/json.hpp>

namespace gaitopt::objective {

nlohmann::json Problem::Decoded(const std::vector<double>&) const { return nullptr; }

nlohmann::json Problem::ObjectiveSpaceReferences() const { return nullptr; }

}  // namespace gaitopt::objective
