#include "objective/checks.hpp"

#include <algorithm>
#include <thread>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"

namespace gaitopt::objective {

std::optional<std::string> PointError(const std::vector<double>& x, int dimension) {
  if (static_cast<int>(x.size()) != dimension)
    return std::to_string(x.size()) + " values: expected " + std::to_string(dimension);
  for (size_t i = 0; i < x.size(); ++i) {
    if (!(x[i] >= 0.0 && x[i] <= 1.0)) {
      return "x[" + std::to_string(i) + "] = " + FormatNumber(x[i]) +
             " is invalid: expected a finite number in [0, 1]";
    }
  }
  return std::nullopt;
}

std::optional<std::string> PointError(const std::vector<double>& x, int dimension,
                                      const std::string& where) {
  auto problem = PointError(x, dimension);
  if (!problem) return std::nullopt;
  if (static_cast<int>(x.size()) != dimension) return where + " has " + *problem;
  return where + ": " + *problem;
}

std::optional<InputError> ThreadsError(int threads) {
  if (threads >= 1 && threads <= kMaxThreads) return std::nullopt;
  return OutOfRange("threads", std::to_string(threads), "1.." + std::to_string(kMaxThreads));
}

int DefaultThreads() {
  const unsigned hardware = std::thread::hardware_concurrency();
  return static_cast<int>(std::clamp<unsigned>(hardware, 1, kMaxThreads));
}

int CheckThreads(int threads) {
  if (auto problem = ThreadsError(threads)) throw *problem;
  return threads;
}

}  // namespace gaitopt::objective
