// The Python module `gaitopt`: bindings of the gaitopt libraries. Types are converted here and
// the GIL is released around simulations; every behaviour lives in the C++ libraries.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "objective/budgeted_problem.hpp"
#include "objective/evaluation_fields.hpp"
#include "objective/gait_encoding.hpp"
#include "objective/gait_problem.hpp"
#include "objective/gait_settings.hpp"
#include "objective/test_functions.hpp"
#include "objective/thread_pool.hpp"
#include "sim/ode_runtime.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace gaitopt::python {
namespace {

using objective::Evaluation;
using objective::EvaluationField;
using objective::Problem;
using Points = std::vector<std::vector<double>>;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// x as a vector, checked against the problem (ValueError naming the bad value otherwise).
std::vector<double> ToPoint(const Problem& problem, const Array& x) {
  if (x.ndim() != 1) {
    throw py::value_error("x has " + std::to_string(x.ndim()) + " dimensions: expected a 1-d " +
                          "sequence of " + std::to_string(problem.Dimension()) + " numbers");
  }
  std::vector<double> point(x.data(), x.data() + x.size());
  if (auto error = objective::PointError(point, problem.Dimension())) throw py::value_error(*error);
  return point;
}

// The rows of a (k, n) array, each checked.
Points ToPoints(const Problem& problem, const Array& xs) {
  if (xs.ndim() != 2 || xs.shape(1) != problem.Dimension()) {
    throw py::value_error("X must be a (k, " + std::to_string(problem.Dimension()) +
                          ") array of points, one per row");
  }
  Points points;
  const auto k = static_cast<size_t>(xs.shape(0));
  const auto n = static_cast<size_t>(xs.shape(1));
  for (size_t i = 0; i < k; ++i) {
    const double* row = xs.data() + i * n;
    points.emplace_back(row, row + n);
    if (auto error = objective::PointError(points.back(), problem.Dimension()))
      throw py::value_error("row " + std::to_string(i) + ": " + *error);
  }
  return points;
}

py::array_t<double> ToArray(const std::vector<double>& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

// One evaluation as a dict keyed like `gaitopt evaluate --json` (NaN where the JSON has null).
py::dict ToDict(const Problem& problem, const Evaluation& e) {
  py::dict d;
  for (const EvaluationField& f : objective::EvaluationFields(problem, e)) {
    const char* name = f.name.c_str();
    switch (f.kind) {
      case EvaluationField::Kind::kNumber:
        d[name] = f.number;
        break;
      case EvaluationField::Kind::kFlag:
        d[name] = f.flag;
        break;
      case EvaluationField::Kind::kText:
        d[name] = f.text;
        break;
    }
  }
  return d;
}

// Evaluations as one numpy array per field; failure and infeasible_reason are str arrays ("" when
// the evaluation had none).
py::dict ToColumns(const Problem& problem, const std::vector<Evaluation>& es) {
  const auto k = static_cast<py::ssize_t>(es.size());
  std::vector<std::string> names;
  std::vector<py::array_t<double>> numbers;
  std::vector<py::array_t<bool>> flags;
  std::vector<int> column_of;  // index into numbers (>= 0) or flags (-1 - index)
  py::list failure, infeasible_reason;
  for (size_t row = 0; row < es.size(); ++row) {
    const std::vector<EvaluationField> fields = objective::EvaluationFields(problem, es[row]);
    std::string failure_text, reason_text;
    size_t fixed = 0;
    for (const EvaluationField& f : fields) {
      if (f.kind == EvaluationField::Kind::kText) {
        (f.name == "failure" ? failure_text : reason_text) = f.text;
        continue;
      }
      if (row == 0) {
        names.push_back(f.name);
        if (f.kind == EvaluationField::Kind::kNumber) {
          column_of.push_back(static_cast<int>(numbers.size()));
          numbers.emplace_back(k);
        } else {
          column_of.push_back(-1 - static_cast<int>(flags.size()));
          flags.emplace_back(k);
        }
      }
      const int c = column_of[fixed++];
      if (c >= 0) {
        numbers[static_cast<size_t>(c)].mutable_at(static_cast<py::ssize_t>(row)) = f.number;
      } else {
        flags[static_cast<size_t>(-1 - c)].mutable_at(static_cast<py::ssize_t>(row)) = f.flag;
      }
    }
    failure.append(failure_text);
    infeasible_reason.append(reason_text);
  }
  py::dict d;
  if (es.empty()) {
    for (const std::string& name : objective::FixedFieldNames(problem))
      d[name.c_str()] = py::array_t<double>(0);
  }
  for (size_t i = 0; i < names.size(); ++i) {
    const int c = column_of[i];
    if (c >= 0) {
      d[names[i].c_str()] = numbers[static_cast<size_t>(c)];
    } else {
      d[names[i].c_str()] = flags[static_cast<size_t>(-1 - c)];
    }
  }
  const py::object array = py::module_::import("numpy").attr("array");
  d["failure"] = array(failure, "dtype"_a = "str");
  d["infeasible_reason"] = array(infeasible_reason, "dtype"_a = "str");
  return d;
}

int CheckThreads(int threads) {
  if (threads < 1 || threads > 256) {
    throw py::value_error("threads = " + std::to_string(threads) + " is out of range: expected " +
                          "1..256");
  }
  return threads;
}

std::vector<Evaluation> EvaluateAll(const Problem& problem, const Points& points, int threads) {
  std::vector<Evaluation> out(points.size());
  py::gil_scoped_release release;
  objective::ThreadPool pool(threads);
  pool.ParallelFor(points.size(), [&](size_t i) { out[i] = problem.Evaluate(points[i]); });
  return out;
}

// The text a Python value stands for in a KEY=VALUE setting.
std::string SettingText(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) {
    throw py::type_error("a setting takes a number or a string, not " +
                         std::string(py::str(value)));
  }
  if (py::isinstance<py::float_>(value)) return py::repr(value);  // round-trip digits
  return py::str(value);
}

// "sim_friction" -> "sim.friction" (keys as Python identifiers); dotted keys pass unchanged.
std::string SettingKey(const std::string& key) {
  for (const std::string prefix : {"sim_", "objective_"}) {
    if (key.rfind(prefix, 0) == 0 && key.find('.') == std::string::npos)
      return prefix.substr(0, prefix.size() - 1) + "." + key.substr(prefix.size());
  }
  return key;
}

std::shared_ptr<objective::GaitProblem> MakeGaitProblem(const py::kwargs& kwargs) {
  objective::GaitSettings settings;
  for (const auto& [key, value] : kwargs) {
    const std::string name = SettingKey(py::str(key));
    if (auto error = objective::ApplySetting(settings, name, SettingText(value)))
      throw py::value_error(*error);
  }
  py::gil_scoped_release release;  // simulates the manual gait once
  return std::make_shared<objective::GaitProblem>(settings);
}

// A Budget: the C++ wrapper with its pool; one Python thread at a time inside it.
class Budget {
 public:
  Budget(std::shared_ptr<const Problem> problem, long budget, int threads)
      : problem_(std::move(problem)),
        pool_(CheckThreads(threads) > 1 ? std::make_unique<objective::ThreadPool>(threads)
                                        : nullptr),
        budgeted_(*problem_, budget, pool_.get()) {}

  Evaluation Evaluate(const std::vector<double>& x) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    return budgeted_.Evaluate(x);
  }
  std::vector<Evaluation> EvaluateBatch(const Points& xs) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    return budgeted_.EvaluateBatch(xs);
  }
  const Problem& Inner() const { return *problem_; }
  std::shared_ptr<const Problem> SharedProblem() const { return problem_; }
  const objective::BudgetedProblem& Wrapper() const { return budgeted_; }

 private:
  std::shared_ptr<const Problem> problem_;
  std::unique_ptr<objective::ThreadPool> pool_;
  objective::BudgetedProblem budgeted_;
  std::mutex mutex_;
};

py::object ScoredDict(const Problem& problem, const std::optional<objective::Scored>& s) {
  if (!s) return py::none();
  py::dict d = ToDict(problem, s->evaluation);
  d["x"] = ToArray(s->x);
  return std::move(d);
}

}  // namespace
}  // namespace gaitopt::python

PYBIND11_MODULE(gaitopt, m) {
  using namespace gaitopt;
  using namespace gaitopt::python;

  m.doc() =
      "gaitopt: the simulated three-legged robot's gait as a black-box objective on [0,1]^65, "
      "the standard test functions, and the exact evaluation budget of gaitopt's comparisons.";

  // libode's QuickStep draws from dRand; gaitopt's thread-local dRand must have replaced the
  // process-wide one inside this module too, or evaluations would depend on thread timing.
  if (!sim::OdeRandomIsThreadLocal()) {
    throw py::import_error(
        "gaitopt: libode's dRand does not reach gaitopt's thread-local generator in this "
        "process (libode was probably loaded, with its own process-wide dRand, before gaitopt). "
        "Import gaitopt before any other module that loads libode; evaluations would otherwise "
        "not be reproducible across threads.");
  }
  m.attr("ode_version") = sim::OdeVersion();

  py::register_exception<objective::BudgetExhausted>(m, "BudgetExhausted", PyExc_RuntimeError);

  py::class_<Problem, std::shared_ptr<Problem>>(
      m, "Problem", "A black-box objective on the unit box [0,1]^n (the gait or a test function).")
      .def_property_readonly("name", &Problem::Name, "Short name: 'gait', 'sphere', ...")
      .def_property_readonly("dimension", &Problem::Dimension, "Number of variables n.")
      .def_property_readonly(
          "bounds",
          [](const Problem& p) {
            const auto n = static_cast<size_t>(p.Dimension());
            return py::make_tuple(ToArray(std::vector<double>(n, 0.0)),
                                  ToArray(std::vector<double>(n, 1.0)));
          },
          "(lower, upper): two arrays of n zeros and n ones.")
      .def_property_readonly(
          "sense",
          [](const Problem& p) {
            return p.GetSense() == objective::Sense::kMaximize ? "maximize" : "minimize";
          },
          "'maximize' (the gait's fitness) or 'minimize' (test functions).")
      .def_property_readonly("metric_names", &Problem::MetricNames,
                             "Names of the extra measurements of an evaluation.")
      .def_property_readonly("constraint_names", &Problem::ConstraintNames,
                             "Names of the inequality constraints (feasible when <= 0).")
      .def_property_readonly("field_names", &objective::FixedFieldNames,
                             "Keys every evaluate() dict has (failure and infeasible_reason "
                             "are added when not empty).")
      .def(
          "evaluate",
          [](const Problem& p, const Array& x) {
            const std::vector<double> point = ToPoint(p, x);
            Evaluation e;
            {
              py::gil_scoped_release release;
              e = p.Evaluate(point);
            }
            return ToDict(p, e);
          },
          "x"_a,
          "Evaluates x (n numbers in [0, 1]) and returns the fields of `gaitopt evaluate --json`:\n"
          "fitness, penalized, feasible, the constraints (violation_m), the metrics (f_d, f_s,\n"
          "distance_m, sway_m, min_height_m, ks, kd for the gait), and failure /\n"
          "infeasible_reason when there is one. Non-finite numbers (JSON null) are NaN.\n"
          "Uncounted: use Budget for budgeted runs. Raises ValueError for a bad x.")
      .def(
          "evaluate_batch",
          [](const Problem& p, const Array& xs, int threads) {
            const Points points = ToPoints(p, xs);
            return ToColumns(p, EvaluateAll(p, points, CheckThreads(threads)));
          },
          "X"_a, py::kw_only(), "threads"_a = 1,
          "Evaluates the rows of X (a (k, n) array) on `threads` threads with the GIL released;\n"
          "returns one numpy array of length k per field (str arrays for failure and\n"
          "infeasible_reason, '' when none). Same values on any thread count.");

  py::class_<objective::GaitProblem, Problem, std::shared_ptr<objective::GaitProblem>>(
      m, "GaitProblem",
      "The paper's gait fitness (eqs. 2-4, maximized) with its height constraint on [0,1]^65.\n\n"
      "GaitProblem(**settings) takes every `gaitopt --set` key of the simulation and the\n"
      "objective, dotted (GaitProblem(**{'sim.friction': 0.8})) or with an underscore\n"
      "(GaitProblem(sim_friction=0.8)). Constructing it simulates the manual gait once.\n"
      "Raises ValueError for an unknown key or an invalid value.")
      .def(py::init(&MakeGaitProblem))
      .def(
          "decode",
          [](const objective::GaitProblem& p, const Array& x) {
            const sim::Gait gait = p.Decode(ToPoint(p, x));
            py::array_t<double> angles({sim::kSteps, sim::kJoints});
            for (int s = 0; s < sim::kSteps; ++s)
              for (int j = 0; j < sim::kJoints; ++j) angles.mutable_at(s, j) = gait.angles[s][j];
            py::dict d;
            d["angles"] = angles;
            d["ks"] = gait.ks;
            d["kd"] = gait.kd;
            return d;
          },
          "x"_a,
          "The gait x encodes: {'angles': (16, 9) array of target angles in rad (step by joint),\n"
          "'ks': proportional gain 1/s, 'kd': derivative gain}.")
      .def_property_readonly(
          "manual_genome",
          [](const objective::GaitProblem& p) {
            return ToArray(objective::Encode(objective::ManualGait(), p.Settings().encoding));
          },
          "The genome of the manual gait of Table 1 (all 0.5 under the default encoding).")
      .def_property_readonly(
          "paper_optimized_genome",
          [](const objective::GaitProblem& p) {
            return ToArray(
                objective::Encode(objective::PaperOptimizedGait(), p.Settings().encoding));
          },
          "The genome closest to the paper's GA-optimized gait of Table 2.")
      .def_property_readonly(
          "settings",
          [](const objective::GaitProblem& p) {
            py::dict d;
            for (const auto& k : objective::SettingKeys()) d[k.key.c_str()] = k.get(p.Settings());
            return d;
          },
          "Every setting as text, keyed like `--set`.");

  py::class_<objective::TestProblem, Problem, std::shared_ptr<objective::TestProblem>>(
      m, "TestProblem",
      "A standard test function on [0,1]^dim, minimized, optimum f* = 0 at x = 0.75:\n"
      "TestProblem('sphere' | 'ellipsoid' | 'rosenbrock' | 'rastrigin', dim=10).")
      .def(py::init([](const std::string& function, int dim) {
             return std::make_shared<objective::TestProblem>(
                 objective::MakeTestProblem(function, dim));
           }),
           "function"_a, "dim"_a = 10);

  py::class_<Budget>(
      m, "Budget",
      "Budget(problem, budget, threads=1): the problem behind gaitopt's exact evaluation budget\n"
      "(the C++ BudgetedProblem every built-in optimizer sees). Every evaluation is counted;\n"
      "the one past the budget raises gaitopt.BudgetExhausted and is not made.")
      .def(py::init([](std::shared_ptr<Problem> problem, long budget, int threads) {
             return std::make_unique<Budget>(std::move(problem), budget, threads);
           }),
           "problem"_a, "budget"_a, py::kw_only(), "threads"_a = 1)
      .def(
          "evaluate",
          [](Budget& b, const Array& x) {
            return ToDict(b.Inner(), b.Evaluate(ToPoint(b.Inner(), x)));
          },
          "x"_a, "Counts and evaluates x; the dict of Problem.evaluate.")
      .def(
          "cost",
          [](Budget& b, const Array& x) {
            return b.Wrapper().Cost(b.Evaluate(ToPoint(b.Inner(), x)));
          },
          "x"_a,
          "Counts and evaluates x; its cost to minimize: the penalized value, negated for a\n"
          "maximized problem (what scipy.optimize and other minimizers take).")
      .def(
          "evaluate_batch",
          [](Budget& b, const Array& xs) {
            return ToColumns(b.Inner(), b.EvaluateBatch(ToPoints(b.Inner(), xs)));
          },
          "X"_a,
          "Counts and evaluates the first min(k, remaining) rows of X in parallel (threads of\n"
          "the Budget); arrays as in Problem.evaluate_batch. Raises BudgetExhausted when\n"
          "nothing is left.")
      .def_property_readonly("problem", &Budget::SharedProblem, "The problem evaluated.")
      .def_property_readonly(
          "budget", [](const Budget& b) { return b.Wrapper().Budget(); }, "The budget.")
      .def_property_readonly(
          "used", [](const Budget& b) { return b.Wrapper().Used(); }, "Evaluations counted.")
      .def_property_readonly(
          "remaining", [](const Budget& b) { return b.Wrapper().Remaining(); },
          "Evaluations still allowed.")
      .def_property_readonly(
          "evaluation_seconds", [](const Budget& b) { return b.Wrapper().EvaluationSeconds(); },
          "Wall time spent inside the problem's evaluations, s.")
      .def_property_readonly(
          "best", [](const Budget& b) { return ScoredDict(b.Inner(), b.Wrapper().Best()); },
          "Best evaluation by penalized value so far, with its 'x' (None before the first).")
      .def_property_readonly(
          "best_feasible",
          [](const Budget& b) { return ScoredDict(b.Inner(), b.Wrapper().BestFeasible()); },
          "Best feasible evaluation by value so far, with its 'x' (None when none yet).");
}
