// Strict text-to-number parsing shared by settings and options.
#pragma once

#include <optional>
#include <string>

namespace gaitopt::objective {

// A finite real number spelling the whole of `text`, or nullopt.
std::optional<double> ParseReal(const std::string& text);
// A whole number spelling the whole of `text`, or nullopt.
std::optional<long long> ParseInteger(const std::string& text);
// Shortest text that parses back to exactly `v` (round-trip, %.17g at most).
std::string FormatNumber(double v);

}  // namespace gaitopt::objective
