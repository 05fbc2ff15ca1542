// Conversions between Python values and the gaitopt libraries' types (see conversions.hpp).
#include "python/conversions.hpp"

#include <pybind11/stl.h>

#include "objective/checks.hpp"
#include "objective/evaluation_fields.hpp"

namespace gaitopt::python {

using namespace pybind11::literals;
using objective::Evaluation;
using objective::EvaluationField;
using objective::Problem;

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

// A vector as a 1-d numpy array.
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
  if (!e.objectives.empty()) {
    d["objectives"] = ToArray(e.objectives);
    d["penalized_objectives"] = ToArray(e.penalized_objectives);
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

// threads, checked by the library's rule (ValueError otherwise).
int CheckThreads(int threads) {
  if (auto problem = objective::ThreadsError(threads)) throw py::value_error(problem->what());
  return threads;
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

// A scored point as the dict of ToDict with its 'x' (None when there is none).
py::object ScoredDict(const Problem& problem, const std::optional<objective::Scored>& s) {
  if (!s) return py::none();
  py::dict d = ToDict(problem, s->evaluation);
  d["x"] = ToArray(s->x);
  return std::move(d);
}

// 0/1 flags as a numpy bool array.
py::array_t<bool> ToBoolArray(const std::vector<char>& v) {
  py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
  for (size_t i = 0; i < v.size(); ++i) a.mutable_at(static_cast<py::ssize_t>(i)) = v[i] != 0;
  return a;
}

// Optimizer options as NAME.KEY=VALUE pairs: a key without a dot belongs to `optimizer`.
optimizers::OptionValues OptionPairs(const std::string& optimizer, const py::dict& options) {
  optimizers::OptionValues pairs;
  for (const auto& [key, value] : options) {
    const std::string k = py::str(key);
    pairs.emplace_back(k.find('.') == std::string::npos ? optimizer + "." + k : k,
                       SettingText(value));
  }
  return pairs;
}

// Runs of a campaign folder: one dict per run (best_feasible: the best-so-far curve).
py::list RunsList(const std::vector<results::RunRecord>& runs) {
  py::list list;
  for (const auto& r : runs) {
    py::dict d;
    d["optimizer"] = r.optimizer;
    d["seed"] = r.seed;
    d["evaluations"] = r.evaluations;
    d["termination"] = r.termination;
    d["final_best_feasible"] = r.final_best_feasible;
    d["best_feasible"] = ToArray(r.best_feasible);
    d["wall_time_s"] = r.wall_time_s;
    d["evaluation_time_s"] = r.evaluation_time_s;
    list.append(d);
  }
  return list;
}

// A campaign's records: {'out', 'optimizers', 'runs', 'table'}.
py::dict CampaignDict(const std::string& out, const results::ReportSpec& report,
                      const std::vector<results::RunRecord>& runs) {
  py::dict d;
  d["out"] = out;
  d["optimizers"] = report.optimizers;
  d["runs"] = RunsList(runs);
  d["table"] = results::RankedTable(report, runs);
  return d;
}

}  // namespace gaitopt::python
