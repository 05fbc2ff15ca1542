// Python functions as optimizers of a campaign: a registered optimizers::Optimizer per name
// whose run hands the run's BudgetedProblem to the function as a gaitopt.Budget.
#include "python/callable_optimizer.hpp"

#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <utility>

#include "objective/input_error.hpp"
#include "objective/objective_factory.hpp"
#include "objective/registry.hpp"
#include "optimizers/registry.hpp"
#include "python/budget.hpp"
#include "python/conversions.hpp"

namespace gaitopt::python {

namespace py = pybind11;

namespace {

// The functions by optimizer name (touched with the GIL held). Never destroyed: its Python
// objects must not be released after the interpreter has ended.
std::map<std::string, py::object>& Functions() {
  static auto* functions = new std::map<std::string, py::object>;
  return *functions;
}

// A problem equal to `problem`, rebuilt from its recorded settings (as every MPI rank rebuilds
// the campaign's), owned by the caller.
std::shared_ptr<const objective::Problem> OwnCopy(const objective::Problem& problem) {
  const objective::ObjectiveEntry* entry = objective::FindObjective(problem.Name());
  if (!entry) {
    throw std::runtime_error("optimizer over problem '" + problem.Name() +
                             "': not a gaitopt objective, which a Python optimizer needs");
  }
  const objective::ObjectiveSpec spec = objective::ResolveObjective(
      problem.Name(),
      entry->dimension == 0 ? std::optional<int>(problem.Dimension()) : std::nullopt,
      problem.RecordedSettings(), nullptr);
  return objective::MakeProblem(spec);
}

// "module.qualname" of a callable (its type's for an object with __call__).
std::string QualifiedName(const py::handle& f) {
  const py::handle named = py::hasattr(f, "__qualname__") ? f : py::handle(py::type::of(f));
  const std::string qualname = py::str(named.attr("__qualname__"));
  const py::object module = py::getattr(named, "__module__", py::none());
  return module.is_none() ? qualname : std::string(py::str(module)) + "." + qualname;
}

class PythonOptimizer : public optimizers::Optimizer {
 public:
  // Made with the GIL held.
  PythonOptimizer(std::string name, py::object function)
      : name_(std::move(name)),
        qualname_(QualifiedName(function)),
        function_(std::move(function)) {}
  ~PythonOptimizer() override {
    py::gil_scoped_acquire gil;
    function_ = py::object();
  }
  std::string Name() const override { return name_; }
  optimizers::OptionValues Options() const override { return {{name_ + ".function", qualname_}}; }

 protected:
  std::pair<optimizers::Termination, std::string> DoRun(
      objective::BudgetedProblem& problem, const optimizers::RunContext& context) const override {
    py::gil_scoped_acquire gil;
    // budget.problem: a copy of the run's problem that Python may keep (the run's own may end
    // with the campaign); the Budget itself refuses every use once the run has ended.
    auto owned = Budget::Borrowing(OwnCopy(problem.Inner()), &problem,
                                   "the run of " + name_ + " seed " + std::to_string(context.seed));
    Budget* budget = owned.get();
    const py::object handle = py::cast(std::move(owned));
    struct Closer {
      Budget* budget;
      ~Closer() { budget->Close(); }
    } closer{budget};
    try {
      function_(handle, context.seed);
    } catch (py::error_already_set& e) {
      // The campaign's interruption goes on as it was; this run's budget's end is the normal end
      // of the run (a BudgetExhausted of another Budget, with this one's left, is not).
      if (budget->Failure()) std::rethrow_exception(budget->Failure());
      if (e.matches(py::module_::import("gaitopt").attr("BudgetExhausted")) &&
          problem.Remaining() == 0)
        throw objective::BudgetExhausted();
      throw std::runtime_error("optimizer '" + name_ + "' (" + qualname_ + ") raised " + e.what());
    }
    // An interruption that f caught and passed over still interrupts the campaign.
    if (budget->Failure()) std::rethrow_exception(budget->Failure());
    if (problem.Remaining() == 0) return {optimizers::Termination::kBudgetExhausted, ""};
    return {optimizers::Termination::kStalled, qualname_ + " returned with " +
                                                   std::to_string(problem.Remaining()) +
                                                   " evaluations of the budget left"};
  }

 private:
  std::string name_;
  std::string qualname_;
  py::object function_;
};

}  // namespace

std::vector<std::string> OptimizerNames(
    const py::sequence& optimizers, std::vector<std::pair<std::string, std::string>>* settings) {
  std::vector<std::string> names;
  for (const py::handle item : optimizers) {
    if (py::isinstance<py::str>(item)) {
      names.push_back(item.cast<std::string>());
    } else if (settings && py::isinstance<py::tuple>(item) && py::len(item) == 3 &&
               py::isinstance<py::str>(item[py::int_(0)]) &&
               py::isinstance<py::str>(item[py::int_(1)]) &&
               py::isinstance<py::dict>(item[py::int_(2)])) {
      const py::tuple triple = py::reinterpret_borrow<py::tuple>(item);
      const std::string name = triple[0].cast<std::string>();
      names.push_back(name + "=" + triple[1].cast<std::string>());
      for (const auto& [key, value] : triple[2].cast<py::dict>())
        settings->emplace_back(name + "." + std::string(py::str(key)), SettingText(value));
    } else if (py::isinstance<py::tuple>(item) && py::len(item) == 2 &&
               py::isinstance<py::str>(item[py::int_(0)])) {
      const py::tuple pair = py::reinterpret_borrow<py::tuple>(item);
      names.push_back(pair[0].cast<std::string>());
      UsePythonOptimizer(names.back(), pair[1]);
    } else {
      throw py::type_error("optimizers item " + std::string(py::repr(item)) +
                           ": expected a name (str) or a (name, f) pair with f(budget, seed), or a "
                           "(name, base, options) variant");
    }
  }
  return names;
}

void UsePythonOptimizer(const std::string& name, const py::object& f) {
  if (!PyCallable_Check(f.ptr())) {
    throw py::type_error("optimizer '" + name + "': " + std::string(py::repr(f)) +
                         " is not callable: expected f(budget, seed)");
  }
  auto& functions = Functions();
  if (!functions.count(name)) {
    optimizers::OptimizerEntry entry{
        name, "a Python function f(budget, seed) (gaitopt.compare)", {}};
    // Throws InputError (ValueError) for a built-in's name or an invalid one.
    optimizers::RegisterOptimizer(std::move(entry), [name](const optimizers::OptionValues&) {
      py::gil_scoped_acquire gil;
      return std::make_unique<PythonOptimizer>(name, Functions().at(name));
    });
  }
  functions[name] = f;
}

}  // namespace gaitopt::python
