// Ctrl-C for the long calls of the module: the library's stop flag, set from Python's signal
// handling.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <future>
#include <utility>

#include "experiments/campaign.hpp"

namespace gaitopt::python {

// How often the calling thread runs Python's signal handlers while the work runs.
constexpr auto kSignalPoll = std::chrono::milliseconds(50);

// Runs work() (a library call given `stop` as its stop flag) on a thread of its own while the
// calling thread, GIL released in between, runs Python's signal handlers every kSignalPoll.
// When a handler raises (Ctrl-C: KeyboardInterrupt), sets `stop`, waits for the work to end
// and raises that exception, with experiments::Interrupted's message when the work ended through
// it (the campaign's manifest then says "interrupted"). Otherwise returns what work() returns
// or rethrows what it threw. Must be called with the GIL held.
template <typename Work>
auto RunInterruptible(std::atomic<bool>& stop, Work&& work) -> decltype(work()) {
  namespace py = pybind11;
  auto task = std::async(std::launch::async, std::forward<Work>(work));
  while (true) {
    {
      py::gil_scoped_release release;
      if (task.wait_for(kSignalPoll) == std::future_status::ready) return task.get();
    }
    if (PyErr_CheckSignals() != 0) break;
  }
  stop.store(true);
  {
    py::gil_scoped_release release;
    task.wait();
  }
  try {
    (void)task.get();
  } catch (const experiments::Interrupted& e) {
    if (PyErr_ExceptionMatches(PyExc_KeyboardInterrupt)) {
      PyErr_Clear();
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  } catch (...) {
    // The signal's exception is raised in place of the work's own error.
  }
  throw py::error_already_set();
}

}  // namespace gaitopt::python
