#include "objective/test_functions.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <thread>

#include "objective/input_error.hpp"

namespace gaitopt::objective {

std::optional<TestFunction> ParseTestFunction(const std::string& name) {
  if (name == "sphere") return TestFunction::kSphere;
  if (name == "ellipsoid") return TestFunction::kEllipsoid;
  if (name == "rosenbrock") return TestFunction::kRosenbrock;
  if (name == "rastrigin") return TestFunction::kRastrigin;
  if (name == "sleep") return TestFunction::kSleep;
  return std::nullopt;
}

const char* TestFunctionName(TestFunction f) {
  switch (f) {
    case TestFunction::kSphere:
      return "sphere";
    case TestFunction::kEllipsoid:
      return "ellipsoid";
    case TestFunction::kRosenbrock:
      return "rosenbrock";
    case TestFunction::kRastrigin:
      return "rastrigin";
    case TestFunction::kSleep:
      return "sleep";
  }
  return "unknown";
}

double TestProblem::ValueAt(const std::vector<double>& x) const {
  const int n = dim_;
  double f = 0;
  switch (function_) {
    case TestFunction::kSphere:
    case TestFunction::kSleep:
      for (int i = 0; i < n; ++i) f += std::pow(4 * x[i] - 3, 2);  // (z - 1)^2
      break;
    case TestFunction::kEllipsoid:
      for (int i = 0; i < n; ++i) {
        const double weight = n == 1 ? 1.0 : std::pow(1e6, static_cast<double>(i) / (n - 1));
        f += weight * std::pow(4 * x[i] - 3, 2);
      }
      break;
    case TestFunction::kRosenbrock:
      for (int i = 0; i + 1 < n; ++i) {
        const double z = 4 * x[i] - 2, z_next = 4 * x[i + 1] - 2;
        f += 100 * std::pow(z_next - z * z, 2) + std::pow(1 - z, 2);
      }
      break;
    case TestFunction::kRastrigin:
      f = 10.0 * n;
      for (int i = 0; i < n; ++i) {
        const double u = 4 * x[i] - 3;
        f += u * u - 10 * std::cos(2 * M_PI * u);
      }
      break;
  }
  return f;
}

TestProblem MakeTestProblem(const std::string& name, int dim) {
  const auto function = ParseTestFunction(name);
  if (!function) {
    throw objective::InputError(
        "test function '" + name +
        "' is unknown: expected sphere, ellipsoid, rosenbrock, rastrigin or sleep");
  }
  const int min_dim = *function == TestFunction::kRosenbrock ? 2 : 1;
  if (dim < min_dim || dim > 100000) {
    throw objective::InputError("dim", "", "",
                                "dim " + std::to_string(dim) + " is out of range: expected " +
                                    std::to_string(min_dim) + "..100000 for " + name);
  }
  return TestProblem(*function, dim);
}

Evaluation TestProblem::Evaluate(const std::vector<double>& x) const {
  if (function_ == TestFunction::kSleep)
    std::this_thread::sleep_for(std::chrono::duration<double>(kSleepSeconds));
  Evaluation e;
  e.value = ValueAt(x);
  e.penalized = e.value;
  return e;
}

}  // namespace gaitopt::objective
