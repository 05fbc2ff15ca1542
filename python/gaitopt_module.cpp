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
#include "results/campaign.hpp"
#include "results/external_run.hpp"
#include "results/optimize.hpp"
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

// A Budget: the C++ wrapper with its pool (or an external run's); one Python thread at a time
// inside it.
class Budget {
 public:
  Budget(std::shared_ptr<const Problem> problem, long budget, int threads)
      : problem_(std::move(problem)),
        pool_(CheckThreads(threads) > 1 ? std::make_unique<objective::ThreadPool>(threads)
                                        : nullptr),
        own_(std::make_unique<objective::BudgetedProblem>(*problem_, budget, pool_.get())),
        budgeted_(own_.get()) {}
  virtual ~Budget() = default;

  Evaluation Evaluate(const std::vector<double>& x) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    return budgeted_->Evaluate(x);
  }
  std::vector<Evaluation> EvaluateBatch(const Points& xs) {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    return budgeted_->EvaluateBatch(xs);
  }
  const Problem& Inner() const { return *problem_; }
  std::shared_ptr<const Problem> SharedProblem() const { return problem_; }
  const objective::BudgetedProblem& Wrapper() const { return *budgeted_; }

 protected:
  // For an external run: the wrapper is the run's (it traces every evaluation).
  Budget(std::shared_ptr<const Problem> problem, objective::BudgetedProblem* budgeted)
      : problem_(std::move(problem)), budgeted_(budgeted) {}
  std::mutex mutex_;

 private:
  std::shared_ptr<const Problem> problem_;
  std::unique_ptr<objective::ThreadPool> pool_;
  std::unique_ptr<objective::BudgetedProblem> own_;
  objective::BudgetedProblem* budgeted_;
};

// record_run's object: a Budget whose evaluations results::ExternalRun traces and records.
class RecordedRun : public Budget {
 public:
  RecordedRun(std::shared_ptr<const Problem> problem, std::unique_ptr<results::ExternalRun> run,
              optimizers::OptionValues options, std::vector<std::string> command)
      : Budget(problem, &run->Budgeted()),
        run_(std::move(run)),
        options_(std::move(options)),
        command_(std::move(command)) {}
  void Record() {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    run_->Record(options_, command_);
    recorded_ = true;
  }
  bool Recorded() const { return recorded_; }
  const std::string& Folder() const { return run_->Folder(); }

 private:
  std::unique_ptr<results::ExternalRun> run_;
  optimizers::OptionValues options_;
  std::vector<std::string> command_;
  bool recorded_ = false;
};

py::object ScoredDict(const Problem& problem, const std::optional<objective::Scored>& s) {
  if (!s) return py::none();
  py::dict d = ToDict(problem, s->evaluation);
  d["x"] = ToArray(s->x);
  return std::move(d);
}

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

py::dict CampaignDict(const std::string& out, const results::ReportSpec& report,
                      const std::vector<results::RunRecord>& runs) {
  py::dict d;
  d["out"] = out;
  d["optimizers"] = report.optimizers;
  d["runs"] = RunsList(runs);
  d["table"] = results::RankedTable(report, runs);
  return d;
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

  py::class_<RecordedRun, Budget>(
      m, "RecordedRun",
      "What gaitopt.record_run yields: a Budget whose every evaluation is traced; on leaving\n"
      "the with block the run is recorded in the campaign (see record_run).")
      .def(
          "__enter__", [](RecordedRun& r) -> RecordedRun& { return r; },
          py::return_value_policy::reference_internal)
      .def("__exit__",
           [](RecordedRun& r, const py::object& type, const py::object&, const py::object&) {
             const py::object exhausted = py::module_::import("gaitopt").attr("BudgetExhausted");
             const bool budget_end =
                 !type.is_none() && PyObject_IsSubclass(type.ptr(), exhausted.ptr()) == 1;
             if (type.is_none() || budget_end) r.Record();
             return budget_end;  // the budget's end is the normal end of a run
           })
      .def("record", &RecordedRun::Record,
           "Records the run now (what leaving the with block does); at most once.")
      .def_property_readonly("recorded", &RecordedRun::Recorded, "True once recorded.")
      .def_property_readonly("folder", &RecordedRun::Folder,
                             "The run's folder: CAMPAIGN/runs/<name>/<seed>.");

  m.def(
      "record_run",
      [](const std::string& campaign_dir, const std::string& name, std::uint64_t seed,
         std::shared_ptr<Problem> problem, long budget, int threads,
         std::optional<py::dict> options) {
        optimizers::OptionValues pairs;
        if (options) {
          for (const auto& [key, value] : *options)
            pairs.emplace_back(py::str(key), SettingText(value));
        }
        auto run = std::make_unique<results::ExternalRun>(campaign_dir, name, seed, *problem,
                                                          budget, threads);
        const std::vector<std::string> command{"python: gaitopt.record_run", campaign_dir, name,
                                               std::to_string(seed)};
        return std::make_unique<RecordedRun>(std::move(problem), std::move(run), std::move(pairs),
                                             command);
      },
      "campaign_dir"_a, "name"_a, "seed"_a, "problem"_a, "budget"_a, py::kw_only(), "threads"_a = 1,
      "options"_a = py::none(),
      "Runs an optimizer from outside gaitopt as part of a campaign (gaitopt compare --out "
      "DIR):\n\n"
      "    with gaitopt.record_run(DIR, 'deap_ga', 1, problem, 60) as budget:\n"
      "        ...  # budget.evaluate(x) / budget.cost(x) / budget.evaluate_batch(X)\n\n"
      "The yielded object is a Budget (same exact budget and counting) that traces every\n"
      "evaluation. Leaving the block normally or through BudgetExhausted (which it swallows)\n"
      "writes DIR/runs/<name>/<seed>/{trace.csv,best.json,run.json} with gaitopt's own writer\n"
      "and lists <name> as external in DIR/manifest.json; another exception records nothing.\n"
      "Then gaitopt.summarize(DIR) or `gaitopt summarize DIR` rewrites summary.csv and stats.csv\n"
      "with the external runs, and `gaitopt plot DIR` draws them. `options` (a dict) is stored\n"
      "as the run's options. Raises ValueError when problem or budget differ from the\n"
      "campaign's, name is a built-in optimizer or invalid, or the run folder holds a record.");

  m.def(
      "summarize",
      [](const std::string& campaign_dir) {
        const results::RefreshOutcome outcome = results::RefreshCampaign(campaign_dir);
        return CampaignDict(campaign_dir, outcome.report, outcome.runs);
      },
      "campaign_dir"_a,
      "Rewrites the campaign's summary.csv and stats.csv from its run records, external runs\n"
      "included (what `gaitopt summarize DIR` does). Returns {'out', 'optimizers', 'runs':\n"
      "[{optimizer, seed, evaluations, termination, final_best_feasible, best_feasible (array),\n"
      "wall_time_s, evaluation_time_s}], 'table': the ranked table}.");

  m.def(
      "optimize",
      [](const std::string& optimizer, std::shared_ptr<Problem> problem, long budget,
         std::uint64_t seed, std::optional<std::string> out, int threads,
         const py::kwargs& options) {
        results::OptimizeSpec spec;
        spec.optimizer = optimizer;
        spec.budget = budget;
        spec.seed = seed;
        spec.threads = threads;
        spec.out = out.value_or("");
        spec.optimizer_settings = OptionPairs(optimizer, options);
        spec.command = {"python: gaitopt.optimize", optimizer, std::to_string(budget),
                        std::to_string(seed)};
        results::OptimizeOutcome outcome;
        {
          py::gil_scoped_release release;
          outcome = results::RunOptimize(spec, *problem);
        }
        const optimizers::RunResult& r = outcome.result;
        py::dict d;
        d["optimizer"] = outcome.optimizer;
        d["evaluations"] = r.evaluations;
        d["termination"] = optimizers::TerminationName(r.termination);
        d["message"] = r.message;
        d["best"] = r.best_x.empty() ? py::object(py::none())
                                     : ScoredDict(*problem, objective::Scored{r.best_x, r.best});
        d["best_feasible"] =
            r.best_feasible
                ? ScoredDict(*problem, objective::Scored{*r.best_feasible_x, *r.best_feasible})
                : py::object(py::none());
        py::dict trace;
        trace["value"] = ToArray(outcome.trace.value);
        trace["penalized"] = ToArray(outcome.trace.penalized);
        trace["best"] = ToArray(outcome.trace.best);
        trace["best_feasible"] = ToArray(outcome.trace.best_feasible);
        trace["feasible"] = ToBoolArray(outcome.trace.feasible);
        d["trace"] = trace;
        d["wall_time_s"] = r.wall_time_s;
        d["evaluation_time_s"] = r.evaluation_time_s;
        d["out"] = out ? py::object(py::str(*out)) : py::object(py::none());
        return d;
      },
      "optimizer"_a, "problem"_a, "budget"_a, "seed"_a = 1, "out"_a = py::none(), py::kw_only(),
      "threads"_a = 1,
      "Runs a built-in optimizer (a name of `gaitopt list` or an A>B chain) on problem under the\n"
      "exact budget, as `gaitopt optimize` does; options are its settings (popsize=20, or\n"
      "dotted 'chain.split' keys through **{...}). With out, also writes out/{trace.csv,\n"
      "best.json,run.json} (a new folder). Returns {'optimizer' (with its options resolved),\n"
      "'evaluations', 'termination', 'message', 'best', 'best_feasible' (dicts of evaluate()\n"
      "with 'x', or None), 'trace': numpy arrays value, penalized, best, best_feasible,\n"
      "feasible per evaluation, 'wall_time_s', 'evaluation_time_s', 'out'}. Same numbers as\n"
      "the CLI for the same seed. Raises ValueError for a bad name, option or budget.");

  m.def(
      "compare",
      [](const std::vector<std::string>& optimizers, std::shared_ptr<Problem> problem, long budget,
         int seeds, const std::string& out, std::uint64_t first_seed, int threads, bool fresh,
         std::optional<std::vector<double>> targets, const py::kwargs& options) {
        results::CampaignSpec spec;
        spec.optimizers = optimizers;
        spec.budget = budget;
        spec.seeds = seeds;
        spec.first_seed = first_seed;
        spec.objective = problem->Name();
        if (problem->Name() != "gait") spec.dimension = problem->Dimension();
        spec.settings = results::ObjectiveSettingsText(*problem);
        for (const auto& [key, value] : options) {
          const std::string k = py::str(key);
          if (k.find('.') == std::string::npos) {
            throw py::value_error("option '" + k +
                                  "' names no optimizer: expected NAME.KEY (e.g. "
                                  "**{'ssga.popsize': 20})");
          }
          spec.settings.emplace_back(k, SettingText(value));
        }
        spec.targets = targets;
        spec.out = out;
        spec.threads = threads;
        spec.fresh = fresh;
        spec.command = {"python: gaitopt.compare", out};
        results::CampaignOutcome outcome;
        {
          py::gil_scoped_release release;
          const results::ResolvedCampaign campaign = results::ResolveCampaign(spec);
          outcome = results::RunCampaign(campaign, *problem);
        }
        py::dict d = CampaignDict(outcome.out, outcome.report, outcome.runs);
        d["resumed"] = outcome.resumed;
        d["runs_executed"] = outcome.runs_executed;
        return d;
      },
      "optimizers"_a, "problem"_a, "budget"_a, "seeds"_a, "out"_a, py::kw_only(),
      "first_seed"_a = 1, "threads"_a = 1, "fresh"_a = false, "targets"_a = py::none(),
      "A head-to-head campaign as `gaitopt compare` runs it: every optimizer with seeds\n"
      "first_seed.. under the same budget on problem, written to out (created, or resumed when\n"
      "it holds the same configuration; fresh=True starts in out.1, ... otherwise). Optimizer\n"
      "options as dotted keywords: **{'ssga.popsize': 20}. Returns the dict of summarize()\n"
      "plus 'resumed' and 'runs_executed'.");
}
