// Python functions as optimizers of a campaign: compare([("mine", f), "xnes"], ...).
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace gaitopt::python {

// The optimizer list items of compare's or sweep's `optimizers`: each item a name of the registry
// or an A>B chain or "NAME=BASE" (str); a (name, f) pair, which makes `name` an optimizer that
// runs f(budget, seed) (see UsePythonOptimizer); or a (name, base, options) triple, the named
// variant "name=base" whose options (a dict KEY: value) are appended to `settings` as
// "name.KEY". Raises TypeError for another item.
std::vector<std::string> OptimizerNames(
    const pybind11::sequence& optimizers,
    std::vector<std::pair<std::string, std::string>>* settings = nullptr);

// Makes `name` an optimizer of the registry (optimizers::RegisterOptimizer, once per name) whose
// run calls f(budget, seed): budget a gaitopt.Budget over the run's BudgetedProblem (the
// campaign's exact budget, trace and threads for evaluate_batch), valid while f runs; seed the
// run's seed. The run ends when f returns or lets gaitopt.BudgetExhausted escape; another
// exception of f fails the campaign with its message. A later call with the same name replaces
// f (the records name f's module and qualified name as the option NAME.function, so resuming
// with another function is refused). Raises ValueError when `name` is a built-in's or invalid,
// TypeError when f is not callable.
void UsePythonOptimizer(const std::string& name, const pybind11::object& f);

}  // namespace gaitopt::python
