// The values of a sweep from text: a list "v1,v2,..." or a range "a:b:n".
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gaitopt::results {

// "a,b,c" split at its commas; InputError "<what> 'text' has an empty item" on an empty item.
std::vector<std::string> SplitList(const std::string& text, const std::string& what);
// InputError "<what> lists 'x' twice" for the first item x that `items` holds twice.
void CheckNoRepeats(const std::vector<std::string>& items, const std::string& what);

// The values of a sweep: exactly one of `values` ("v1,v2,...": items trimmed of blanks, none
// empty, none twice) and `range` ("a:b:n": n values from a to b, logarithmic with `log`; see
// SweepRange), as text. Throws objective::InputError naming the malformed item.
std::vector<std::string> ParseSweepValues(const std::optional<std::string>& values,
                                          const std::optional<std::string>& range, bool log);

}  // namespace gaitopt::results
