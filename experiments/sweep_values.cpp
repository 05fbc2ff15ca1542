// The values of a sweep from text (see sweep_values.hpp).
#include "experiments/sweep_values.hpp"

#include "experiments/sweep.hpp"
#include "objective/input_error.hpp"
#include "objective/parse.hpp"

namespace gaitopt::experiments {

using objective::SplitList;

using objective::InputError;

std::vector<std::string> ParseSweepValues(const std::optional<std::string>& values,
                                          const std::optional<std::string>& range, bool log) {
  if (values.has_value() == range.has_value())
    throw InputError("give exactly one of values v1,v2,... and range a:b:n");
  if (values) {
    std::vector<std::string> items;
    for (std::string item : SplitList(*values, "values")) {
      item.erase(0, item.find_first_not_of(" \t"));  // "0.1, 0.2": spaces are not values
      item.erase(item.find_last_not_of(" \t") + 1);
      if (item.empty())
        throw InputError("values", "", "", "values has an empty item: expected v1,v2,...");
      for (const auto& seen : items)
        if (seen == item) throw InputError("values", "", "", "values lists '" + item + "' twice");
      items.push_back(item);
    }
    return items;
  }
  const std::string& text = *range;
  const auto c1 = text.find(':'), c2 = text.rfind(':');
  if (c1 == std::string::npos || c1 == c2)
    throw InputError("range", "", "", "range '" + text + "' is malformed: expected a:b:n");
  const auto a = objective::ParseReal(text.substr(0, c1)),
             b = objective::ParseReal(text.substr(c1 + 1, c2 - c1 - 1));
  const auto n = objective::ParseInteger(text.substr(c2 + 1));
  if (!a || !b || !n || *n < 2 || *n > 1000) {
    throw InputError(
        "range", "", "",
        "range '" + text + "' is malformed: expected numbers a:b and an integer n in 2..1000");
  }
  return SweepRange(*a, *b, *n, log);
}

}  // namespace gaitopt::experiments
