// Strict text-to-number parsing shared by settings and options.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace gaitopt::objective {

// A finite real number spelling the whole of `text`, or nullopt.
std::optional<double> ParseReal(const std::string& text);
// A whole number spelling the whole of `text`, or nullopt.
std::optional<long long> ParseInteger(const std::string& text);
// Shortest text that parses back to exactly `v` (round-trip, %.17g at most).
std::string FormatNumber(double v);

// The candidate closest to `text` by edit distance (case-insensitive), when it is close enough
// to be a likely typo or prefix (distance <= max(2, length / 3), or `text` a prefix of it); ""
// otherwise.
std::string ClosestName(const std::string& text, const std::vector<std::string>& candidates);
// " (did you mean NAME?)" for the closest candidate, or "" when none is close.
std::string DidYouMean(const std::string& text, const std::vector<std::string>& candidates,
                       const std::string& prefix = "");

// "a,b,c" split at its commas; InputError "<what> 'text' has an empty item" on an empty item.
std::vector<std::string> SplitList(const std::string& text, const std::string& what);
// InputError "<what> lists 'x' twice" for the first item x that `items` holds twice.
void CheckNoRepeats(const std::vector<std::string>& items, const std::string& what);

}  // namespace gaitopt::objective
