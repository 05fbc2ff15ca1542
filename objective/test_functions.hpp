// Standard test functions under the Problem contract, with known optima, for validating optimizers.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "objective/problem.hpp"

namespace gaitopt::objective {

// Which function.
// kSleep is a test objective for throughput measurements, not an optimization benchmark: the
// sphere's value after sleeping kSleepSeconds, so an evaluation costs a fixed, known wall time and
// almost no CPU (ranks and threads can be oversubscribed without slowing each other).
enum class TestFunction { kSphere, kEllipsoid, kRosenbrock, kRastrigin, kSleep };
inline constexpr double kSleepSeconds = 0.02;

// Parses "sphere", "ellipsoid", "rosenbrock", "rastrigin", "sleep".
std::optional<TestFunction> ParseTestFunction(const std::string& name);
// The name of a test function.
const char* TestFunctionName(TestFunction f);

// f(z) with z = 4x - 2 on x in [0,1]^n; each has its optimum at z = 1 (x = 0.75) with f* = 0,
// minimized. Ellipsoid: condition number 1e6. Rastrigin: shifted so its optimum is at z = 1.
class TestProblem : public Problem {
 public:
  // Precondition: dim >= 1 (>= 2 for Rosenbrock).
  TestProblem(TestFunction function, int dim) : function_(function), dim_(dim) {}
  std::string Name() const override { return TestFunctionName(function_); }
  int Dimension() const override { return dim_; }
  Sense GetSense() const override { return Sense::kMinimize; }
  Evaluation Evaluate(const std::vector<double>& x) const override;
  // f at z = 4x - 2 (exposed for tests).
  double ValueAt(const std::vector<double>& x) const;

 private:
  TestFunction function_;
  int dim_;
};

// The test function `name` in `dim` dimensions; std::invalid_argument naming the bad value when
// the name is unknown or dim is out of range (1..100000, 2..100000 for Rosenbrock).
TestProblem MakeTestProblem(const std::string& name, int dim);

}  // namespace gaitopt::objective
