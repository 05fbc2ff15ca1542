// Bindings of the problems: Problem (evaluate, evaluate_batch), GaitProblem, Gait2Problem,
// TestProblem.
#include <pybind11/stl.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "objective/checks.hpp"
#include "objective/evaluation_fields.hpp"
#include "objective/gait2_problem.hpp"
#include "objective/gait_encoding.hpp"
#include "objective/gait_problem.hpp"
#include "objective/gait_settings.hpp"
#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"
#include "objective/registry.hpp"
#include "objective/robust_gait2_problem.hpp"
#include "objective/test_functions.hpp"
#include "objective/thread_pool.hpp"
#include "python/conversions.hpp"
#include "results/config_file.hpp"

namespace gaitopt::python {

using namespace pybind11::literals;
using objective::Evaluation;
using objective::Problem;

namespace {

// The points evaluated on `threads` threads (the Evaluator every batch goes through), GIL
// released.
std::vector<Evaluation> EvaluateAll(const Problem& problem, const Points& points, int threads) {
  py::gil_scoped_release release;
  objective::ThreadPool pool(threads);
  return pool.EvaluateBatch(problem, points);
}

objective::GaitSettings GaitSettingsOf(const py::kwargs& kwargs);

// Builds a P from the settings with the GIL released; ValueError for invalid settings.
template <typename P>
std::shared_ptr<P> BuildGait(const objective::GaitSettings& settings) {
  py::gil_scoped_release release;
  try {
    return std::make_shared<P>(settings);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(e.what());
  }
}

// Gait2Problem(**settings): the same settings, one robot.
std::shared_ptr<objective::Gait2Problem> MakeGait2Problem(const py::kwargs& kwargs) {
  const objective::GaitSettings settings = GaitSettingsOf(kwargs);
  if (settings.suite.robust != objective::RobustMode::kNone)
    throw py::value_error(
        "Gait2Problem walks one robot: robust = '" + objective::RobustModeText(settings.suite) +
        "' folds its objectives over instances in RobustGait2Problem(robust=..., instances=K)");
  return BuildGait<objective::Gait2Problem>(settings);
}

// RobustGait2Problem(**settings): robust = mean | cvar:ALPHA | worst required.
std::shared_ptr<objective::RobustGait2Problem> MakeRobustGait2Problem(const py::kwargs& kwargs) {
  const objective::GaitSettings settings = GaitSettingsOf(kwargs);
  if (settings.suite.robust == objective::RobustMode::kNone) {
    throw py::value_error(
        "RobustGait2Problem needs robust = 'mean', 'cvar:ALPHA' or 'worst' (Gait2Problem walks "
        "one robot)");
  }
  return BuildGait<objective::RobustGait2Problem>(settings);
}

// GaitProblem(**settings): every key a setting (ValueError naming a bad one); instance, robust
// and instances are short for objective.instance, objective.robust, objective.instances. With
// a robust mode the problem is the robust objective (objective::MakeGaitObjective).
objective::GaitSettings GaitSettingsOf(const py::kwargs& kwargs) {
  objective::GaitSettings settings;
  for (const auto& [key, value] : kwargs) {
    std::string name = SettingKey(py::str(key));
    if (name == "instance" || name == "robust" || name == "instances") name = "objective." + name;
    if (auto error = objective::ApplySetting(settings, name, SettingText(value)))
      throw py::value_error(error->what());
  }
  if (auto error = settings.Validate()) throw py::value_error(error->what());
  return settings;
}

std::shared_ptr<objective::GaitProblem> MakeGaitProblem(const py::kwargs& kwargs) {
  const objective::GaitSettings settings = GaitSettingsOf(kwargs);
  py::gil_scoped_release release;  // simulates the manual gait once
  try {
    return objective::MakeGaitObjective(settings);
  } catch (const objective::InputError& e) {
    throw py::value_error(e.what());
  }
}

}  // namespace

void BindProblems(py::module_& m) {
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
      .def_property_readonly("simulations_per_evaluation", &Problem::Parts,
                             "Walks one evaluation simulates: K for a robust gait objective "
                             "(objective.robust), 1 otherwise.")
      .def_property_readonly("num_objectives", &Problem::NumObjectives,
                             "Number of objectives: 1, or 2 for Gait2Problem.")
      .def_property_readonly("objective_names", &Problem::ObjectiveNames,
                             "Names of evaluate()'s 'objectives' (empty for one objective).")
      .def_property_readonly(
          "reference_point", [](const Problem& p) { return ToArray(p.ReferencePoint()); },
          "The hypervolume's reference point, in the objectives' signs and units.")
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
          "Uncounted: use Budget for budgeted runs. Raises ValueError for a bad x.\n\n"
          ">>> gaitopt.TestProblem('sphere', dim=2).evaluate([0.75, 0.75])\n"
          "{'fitness': 0.0, 'penalized': 0.0, 'feasible': True}")
      .def(
          "evaluate_batch",
          [](const Problem& p, const Array& xs, int threads) {
            const Points points = ToPoints(p, xs);
            return ToColumns(p, EvaluateAll(p, points, CheckThreads(threads)));
          },
          "X"_a, py::kw_only(), "threads"_a = 1,
          "Evaluates the rows of X (a (k, n) array) on `threads` threads with the GIL released;\n"
          "returns one numpy array of length k per field (str arrays for failure and\n"
          "infeasible_reason, '' when none). Same values on any thread count.\n\n"
          ">>> columns = gaitopt.TestProblem('sphere', dim=2).evaluate_batch(\n"
          "...     [[0.75, 0.75], [0.5, 0.5], [0.25, 0.75]], threads=2)\n"
          ">>> columns['fitness'].tolist(), columns['feasible'].tolist()\n"
          "([0.0, 2.0, 4.0], [True, True, True])");

  py::class_<objective::GaitProblem, Problem, std::shared_ptr<objective::GaitProblem>>(
      m, "GaitProblem",
      "The paper's gait fitness (eqs. 2-4, maximized) with its height constraint on [0,1]^65.\n\n"
      "GaitProblem(**settings) takes every `gaitopt --set` key of the simulation and the\n"
      "objective, dotted (GaitProblem(**{'sim.friction': 0.8})) or with an underscore\n"
      "(GaitProblem(sim_friction=0.8)). Constructing it simulates the manual gait once.\n"
      "GaitProblem(instance=K) walks robot instance K (0: the nominal robot); robust='mean' |\n"
      "'cvar:ALPHA' | 'worst' with instances=K makes one evaluation walk instances 1..K and fold\n"
      "them (instances.html of the HTML docs).\n"
      "Raises ValueError for an unknown key or an invalid value.\n\n"
      ">>> gait = gaitopt.GaitProblem(sim_friction=0.8)\n"
      ">>> gait.dimension, gait.sense, gait.settings['sim.friction']\n"
      "(65, 'maximize', '0.8')\n"
      ">>> round(gaitopt.GaitProblem().evaluate(gait.manual_genome)['fitness'], 6)\n"
      "0.2\n"
      ">>> gait.decode(gait.manual_genome)['angles'].shape\n"
      "(16, 9)")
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

  py::class_<objective::Gait2Problem, objective::GaitProblem,
             std::shared_ptr<objective::Gait2Problem>>(
      m, "Gait2Problem",
      "The gait with two objectives (objective gait2): maximize distance_m, minimize sway_m,\n"
      "the height constraint kept. evaluate() adds 'objectives' (distance_m, sway_m, real signs;\n"
      "NaN when the walk failed) and 'penalized_objectives' (the penalty rule applied); fitness\n"
      "stays the eq. (2) weighted sum. Same settings as GaitProblem (one robot).\n\n"
      ">>> two = gaitopt.Gait2Problem(sim_step_time=0.1, sim_settle_time=0.1)\n"
      ">>> two.objective_names, len(two.evaluate(two.manual_genome)['objectives'])\n"
      "(['distance_m', 'sway_m'], 2)")
      .def(py::init(&MakeGait2Problem));

  py::class_<objective::RobustGait2Problem, objective::GaitProblem,
             std::shared_ptr<objective::RobustGait2Problem>>(
      m, "RobustGait2Problem",
      "gait2 on robot instances 1..K: objectives robust_distance_m (maximized) and\n"
      "robust_sway_m (minimized), each folded over the instances by robust = 'mean' |\n"
      "'cvar:ALPHA' | 'worst' (the worst distance the shortest, the worst sway the largest);\n"
      "fitness, constraints and metrics as GaitProblem(robust=...). Same settings as\n"
      "GaitProblem, robust and instances required.\n\n"
      ">>> two = gaitopt.RobustGait2Problem(robust='worst', instances=2, sim_step_time=0.1,\n"
      "...                                  sim_settle_time=0.1)\n"
      ">>> two.objective_names\n"
      "['robust_distance_m', 'robust_sway_m']")
      .def(py::init(&MakeRobustGait2Problem));

  py::class_<objective::TestProblem, Problem, std::shared_ptr<objective::TestProblem>>(
      m, "TestProblem",
      "A standard test function on [0,1]^dim, minimized, optimum f* = 0 at x = 0.75:\n"
      "TestProblem('sphere' | 'ellipsoid' | 'rosenbrock' | 'rastrigin', dim=10).\n\n"
      ">>> rastrigin = gaitopt.TestProblem('rastrigin', dim=4)\n"
      ">>> rastrigin.sense, rastrigin.evaluate([0.75] * 4)['fitness']\n"
      "('minimize', 0.0)")
      .def(py::init([](const std::string& function, int dim) {
             return std::make_shared<objective::TestProblem>(
                 objective::MakeTestProblem(function, dim));
           }),
           "function"_a, "dim"_a = 10);

  m.def(
      "objectives",
      [] {
        py::list out;
        for (const auto& e : objective::Objectives()) {
          if (!e.listed) continue;
          py::dict d;
          d["name"] = e.name;
          d["summary"] = e.summary;
          d["dimension"] = e.dimension;
          d["objectives"] = e.objectives;
          d["walks"] = e.walks;
          d["instances"] = e.instances;
          d["robust"] = e.robust;
          out.append(d);
        }
        return out;
      },
      "Every objective of the registry that a campaign can name, in its order, as dicts:\n"
      "name, summary, dimension (0: chosen by the caller), objectives (2 for gait2), walks\n"
      "(its points are gaits), instances and robust (objective.instance / .robust apply).\n\n"
      ">>> [o['name'] for o in gaitopt.objectives()][:2]\n"
      "['gait', 'gait2']");
  m.def(
      "make_problem",
      [](const std::string& name, std::optional<int> dim, const py::kwargs& kwargs) {
        objective::Settings kv;
        for (const auto& [key, value] : kwargs) {
          std::string k = SettingKey(py::str(key));
          if (k == "instance" || k == "robust" || k == "instances") k = "objective." + k;
          kv.emplace_back(k, SettingText(value));
        }
        try {
          objective::Settings rest;
          const objective::ObjectiveSpec spec = objective::ResolveObjective(name, dim, kv, &rest);
          if (!rest.empty())
            throw objective::InputError(rest.front().first, rest.front().second,
                                        "a setting of objective " + name,
                                        "'" + rest.front().first +
                                            "' is not a setting of "
                                            "objective " +
                                            name);
          py::gil_scoped_release release;  // the gait simulates the manual gait once
          return std::shared_ptr<Problem>(objective::MakeProblem(spec));
        } catch (const objective::InputError& e) {
          throw py::value_error(e.what());
        }
      },
      "name"_a, "dim"_a = py::none(),
      "The problem of any registered objective by name, as a campaign builds it (the same\n"
      "registry: an objective added there is here too): make_problem('gait', instance=3),\n"
      "make_problem('rastrigin', dim=4), make_problem('gait2', **gaitopt.preset(...)).\n"
      "Settings as GaitProblem's; raises ValueError naming an unknown objective or a bad\n"
      "setting.\n\n"
      ">>> p = gaitopt.make_problem('sphere', dim=2)\n"
      ">>> p.name, p.dimension, p.evaluate([0.75, 0.75])['fitness']\n"
      "('sphere', 2, 0.0)");
  m.def(
      "presets", [] { return results::PresetNames(); },
      "The presets that ship (share/gaitopt/data/presets/NAME.json), sorted: named settings, as\n"
      "`gaitopt --config NAME` takes them.");
  m.def(
      "preset",
      [](const std::string& name) {
        py::dict d;
        for (const auto& [key, value] : results::ReadConfig(name)) d[py::str(key)] = value;
        return d;
      },
      "name"_a,
      "The settings of a shipped preset (or of a config file's path) as {KEY: text}, e.g.\n"
      "GaitProblem(**gaitopt.preset('robust-gait')). Raises ValueError naming the presets when\n"
      "there is no such preset.");
}

}  // namespace gaitopt::python
