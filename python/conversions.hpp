// Conversions between Python values and the gaitopt libraries' types, shared by the binding
// files of the module; each raises ValueError / TypeError naming the bad value.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <vector>

#include "objective/budgeted_problem.hpp"
#include "objective/checks.hpp"
#include "objective/problem.hpp"
#include "optimizers/optimizer.hpp"
#include "results/campaign_report.hpp"

namespace gaitopt::python {

namespace py = pybind11;

using Points = std::vector<std::vector<double>>;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// x as a vector, checked against the problem (ValueError naming the bad value otherwise).
std::vector<double> ToPoint(const objective::Problem& problem, const Array& x);
// The rows of a (k, n) array, each checked.
Points ToPoints(const objective::Problem& problem, const Array& xs);
// A vector as a 1-d numpy array.
py::array_t<double> ToArray(const std::vector<double>& v);
// 0/1 flags as a numpy bool array.
py::array_t<bool> ToBoolArray(const std::vector<char>& v);
// One evaluation as a dict keyed like `gaitopt evaluate --json` (NaN where the JSON has null).
py::dict ToDict(const objective::Problem& problem, const objective::Evaluation& e);
// Evaluations as one numpy array per field; failure and infeasible_reason are str arrays ("" when
// the evaluation had none).
py::dict ToColumns(const objective::Problem& problem, const std::vector<objective::Evaluation>& es);
// A scored point as the dict of ToDict with its 'x' (None when there is none).
py::object ScoredDict(const objective::Problem& problem, const std::optional<objective::Scored>& s);

// threads, checked by objective::ThreadsError (ValueError otherwise).
int CheckThreads(int threads);
// The text a Python value stands for in a KEY=VALUE setting (TypeError for a bool).
std::string SettingText(const py::handle& value);
// "sim_friction" -> "sim.friction" (keys as Python identifiers); dotted keys pass unchanged.
std::string SettingKey(const std::string& key);
// Optimizer options as NAME.KEY=VALUE pairs: a key without a dot belongs to `optimizer`.
optimizers::OptionValues OptionPairs(const std::string& optimizer, const py::dict& options);

// Runs of a campaign folder: one dict per run (best_feasible: the best-so-far curve).
py::list RunsList(const std::vector<results::RunRecord>& runs);
// A campaign's records: {'out', 'optimizers', 'runs', 'table': the ranked table}.
py::dict CampaignDict(const std::string& out, const results::ReportSpec& report,
                      const std::vector<results::RunRecord>& runs);

// Defines a class's or function's bindings in the module (one per binding file).
void BindProblems(py::module_& m);
void BindBudgets(py::module_& m);
void BindRuns(py::module_& m);
void BindMedia(py::module_& m);
void BindLandscape(py::module_& m);

}  // namespace gaitopt::python
