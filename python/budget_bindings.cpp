// Bindings of the budget and the records: Budget, RecordedRun, record_run, summarize.
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "experiments/campaign.hpp"
#include "experiments/external_run.hpp"
#include "objective/budgeted_problem.hpp"
#include "objective/checks.hpp"
#include "objective/thread_pool.hpp"
#include "python/budget.hpp"
#include "python/conversions.hpp"
#include "results/ranked_table.hpp"
#include "results/summary_statistics.hpp"

namespace gaitopt::python {

using namespace pybind11::literals;
using objective::Evaluation;
using objective::Problem;

namespace {

// record_run's object: a Budget whose evaluations experiments::ExternalRun traces and records.
class RecordedRun : public Budget {
 public:
  RecordedRun(std::shared_ptr<const Problem> problem, std::unique_ptr<experiments::ExternalRun> run,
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
  std::unique_ptr<experiments::ExternalRun> run_;
  optimizers::OptionValues options_;
  std::vector<std::string> command_;
  bool recorded_ = false;
};

}  // namespace

void BindBudgets(py::module_& m) {
  py::class_<Budget>(
      m, "Budget",
      "Budget(problem, budget, threads=1): the problem behind gaitopt's exact evaluation budget\n"
      "(the C++ BudgetedProblem every built-in optimizer sees). Every evaluation is counted;\n"
      "the one past the budget raises gaitopt.BudgetExhausted and is not made.\n\n"
      ">>> budget = gaitopt.Budget(gaitopt.TestProblem('sphere', dim=2), 2)\n"
      ">>> budget.cost([0.75, 0.75]), budget.evaluate([0.5, 0.5])['fitness']\n"
      "(0.0, 2.0)\n"
      ">>> budget.used, budget.remaining, budget.best['x'].tolist()\n"
      "(2, 0, [0.75, 0.75])\n"
      ">>> budget.cost([0.5, 0.5])\n"
      "Traceback (most recent call last):\n"
      "    ...\n"
      "gaitopt.BudgetExhausted: ...")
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
        auto run = std::make_unique<experiments::ExternalRun>(campaign_dir, name, seed, *problem,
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
      ">>> import os, random, tempfile\n"
      ">>> out = os.path.join(tempfile.mkdtemp(), 'c')\n"
      ">>> sphere = gaitopt.TestProblem('sphere', dim=3)\n"
      ">>> _ = gaitopt.compare(['cmaes'], sphere, 20, 1, out)\n"
      ">>> rng = random.Random(1)\n"
      ">>> with gaitopt.record_run(out, 'my_random', 1, sphere, 20) as budget:\n"
      "...     while True:  # budget.evaluate(x) / budget.cost(x) / budget.evaluate_batch(X)\n"
      "...         _ = budget.cost([rng.random() for _ in range(3)])\n"
      ">>> budget.recorded, sorted(os.listdir(budget.folder))\n"
      "(True, ['best.json', 'run.json', 'trace.csv'])\n"
      ">>> gaitopt.summarize(out)['optimizers']\n"
      "['cmaes', 'my_random']\n\n"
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
      [](const std::string& campaign_dir, const std::optional<std::string>& control) {
        const experiments::RefreshOutcome outcome =
            experiments::RefreshCampaign(campaign_dir, control);
        py::dict d = CampaignDict(campaign_dir, outcome.report, outcome.runs);
        if (control) {
          py::list pairs;
          for (const auto& s : results::AgainstControl(outcome.report, outcome.runs, *control)) {
            pairs.append(py::dict("optimizer"_a = s.b, "p"_a = s.test.p, "p_holm"_a = s.p_holm,
                                  "a12"_a = s.a12));
          }
          d["control"] = pairs;
          d["control_table"] = results::ControlTable(outcome.report, outcome.runs, *control);
        }
        return d;
      },
      "campaign_dir"_a, py::kw_only(), "control"_a = py::none(),
      "Rewrites the campaign's summary.csv and stats.csv from its run records, external runs\n"
      "included (what `gaitopt summarize DIR` does). Returns {'out', 'optimizers', 'runs':\n"
      "[{optimizer, seed, evaluations, termination, final_best_feasible, best_feasible (array),\n"
      "wall_time_s, evaluation_time_s}], 'table': the ranked table}. With control=NAME (as\n"
      "`--control NAME`) also stats_vs_NAME.csv, 'control': [{optimizer, p, p_holm, a12}] of\n"
      "NAME against each other optimizer (Holm over those pairs) and 'control_table'.\n\n"
      ">>> import os, tempfile\n"
      ">>> out = os.path.join(tempfile.mkdtemp(), 'c')\n"
      ">>> _ = gaitopt.compare(['cmaes'], gaitopt.TestProblem('sphere', dim=3), 20, 2, out)\n"
      ">>> [(r['optimizer'], r['seed'], r['evaluations']) for r in "
      "gaitopt.summarize(out)['runs']]\n"
      "[('cmaes', 1, 20), ('cmaes', 2, 20)]");
}

}  // namespace gaitopt::python
