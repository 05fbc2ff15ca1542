// The values of a sweep from text: a list "v1,v2,..." or a range "a:b:n".
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gaitopt::experiments {

// The values of a sweep: exactly one of `values` ("v1,v2,...": items trimmed of blanks, none
// empty, none twice) and `range` ("a:b:n": n values from a to b, logarithmic with `log`; see
// SweepRange), as text. Throws objective::InputError naming the malformed item.
std::vector<std::string> ParseSweepValues(const std::optional<std::string>& values,
                                          const std::optional<std::string>& range, bool log);

}  // namespace gaitopt::experiments
