// The module's Budget: a Problem behind gaitopt's exact evaluation budget, as Python sees it.
#pragma once

#include <pybind11/pybind11.h>

#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "experiments/interrupted.hpp"
#include "objective/budgeted_problem.hpp"
#include "objective/thread_pool.hpp"
#include "python/conversions.hpp"

namespace gaitopt::python {

// A Budget: the C++ wrapper with its own pool, or one that belongs to someone else (an external
// run's, which traces every evaluation, or a campaign run's, handed to a Python optimizer); one
// Python thread at a time inside it.
class Budget {
 public:
  Budget(std::shared_ptr<const objective::Problem> problem, long budget, int threads)
      : problem_(std::move(problem)),
        pool_(CheckThreads(threads) > 1 ? std::make_unique<objective::ThreadPool>(threads)
                                        : nullptr),
        own_(std::make_unique<objective::BudgetedProblem>(*problem_, budget, pool_.get())),
        budgeted_(own_.get()) {}
  // A Budget over `budgeted`, which the caller owns: valid until Close(), after which every use
  // raises RuntimeError naming `owner` (Python may keep the object longer than the run lives).
  static std::unique_ptr<Budget> Borrowing(std::shared_ptr<const objective::Problem> problem,
                                           objective::BudgetedProblem* budgeted,
                                           std::string owner) {
    auto budget = std::unique_ptr<Budget>(new Budget(std::move(problem), budgeted));
    budget->owner_ = std::move(owner);
    return budget;
  }
  virtual ~Budget() = default;

  objective::Evaluation Evaluate(const std::vector<double>& x) {
    pybind11::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    return Noting([&] { return Open().Evaluate(x); });
  }
  std::vector<objective::Evaluation> EvaluateBatch(const Points& xs) {
    pybind11::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(mutex_);
    return Noting([&] { return Open().EvaluateBatch(xs); });
  }
  const objective::Problem& Inner() const {
    (void)Wrapper();
    return *problem_;
  }
  std::shared_ptr<const objective::Problem> SharedProblem() const {
    (void)Wrapper();
    return problem_;
  }
  const objective::BudgetedProblem& Wrapper() const {
    if (!budgeted_) {
      throw std::runtime_error("this Budget belonged to " + owner_ +
                               ", which has ended: a Budget is valid only while its run runs");
    }
    return *budgeted_;
  }
  // The campaign's interruption (experiments::Interrupted) if the wrapper threw it: what a
  // borrowed Budget's owner rethrows once Python has passed it on as a RuntimeError (or f has
  // caught it). Other errors (a bad point, the budget's end) are Python's to handle. Null when
  // there was none.
  std::exception_ptr Failure() const { return failure_; }
  // Ends a borrowed Budget (see Borrowing); waits for an evaluation in progress.
  void Close() {
    std::lock_guard<std::mutex> lock(mutex_);
    budgeted_ = nullptr;
  }

 protected:
  // For an external run: the wrapper is the run's (it traces every evaluation).
  Budget(std::shared_ptr<const objective::Problem> problem, objective::BudgetedProblem* budgeted)
      : problem_(std::move(problem)), budgeted_(budgeted) {}
  std::mutex mutex_;

 private:
  template <typename Call>
  auto Noting(Call&& call) -> decltype(call()) {
    try {
      return call();
    } catch (const experiments::Interrupted&) {
      if (!failure_) failure_ = std::current_exception();
      throw;
    }
  }
  objective::BudgetedProblem& Open() {
    (void)Wrapper();
    return *budgeted_;
  }
  std::shared_ptr<const objective::Problem> problem_;
  std::unique_ptr<objective::ThreadPool> pool_;
  std::unique_ptr<objective::BudgetedProblem> own_;
  objective::BudgetedProblem* budgeted_;
  std::string owner_;
  std::exception_ptr failure_;
};

}  // namespace gaitopt::python
