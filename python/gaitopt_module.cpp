// The Python module `gaitopt`: bindings of the gaitopt libraries. Types are converted in
// conversions.cpp, each group of bindings has its file (problems, budgets and records, runs); the
// GIL is released around simulations; every behaviour lives in the C++ libraries.
#include <pybind11/pybind11.h>

#include "objective/budgeted_problem.hpp"
#include "python/conversions.hpp"
#include "sim/ode_runtime.hpp"

namespace py = pybind11;

PYBIND11_MODULE(gaitopt, m) {
  using namespace gaitopt;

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
  m.attr("__version__") = GAITOPT_VERSION;
  m.attr("ode_version") = sim::OdeVersion();

  py::register_exception<objective::BudgetExhausted>(m, "BudgetExhausted", PyExc_RuntimeError);

  gaitopt::python::BindProblems(m);
  gaitopt::python::BindBudgets(m);
  gaitopt::python::BindRuns(m);
  gaitopt::python::BindMedia(m);
  gaitopt::python::BindLandscape(m);
}
