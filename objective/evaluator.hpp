// How batches of evaluations are run: serially, on a thread pool or on an MPI pool. Every batch
// of a run (BudgetedProblem::EvaluateBatch) and Python's evaluate_batch go through an Evaluator;
// only the streaming protocol (experiments::EvaluateStream) evaluates lines one by one, as they
// arrive, on threads of its own.
#pragma once

#include <cstddef>
#include <vector>

#include "objective/problem.hpp"

namespace gaitopt::objective {

struct ObjectiveSpec;

// Evaluates batches of points of a Problem. A process owns one Evaluator and shares it among
// every run in progress: EvaluateBatch may be called from several threads at once, and each
// call returns when its own batch is done. Results are by index, so they never depend on how
// the points were scheduled.
class Evaluator {
 public:
  virtual ~Evaluator() = default;
  // Workers that evaluate at once (threads of every rank).
  virtual int Workers() const = 0;
  // Processes that take part (1 unless MPI).
  virtual int Ranks() const { return 1; }
  // Threads per process.
  virtual int ThreadsPerRank() const { return Workers(); }
  // Independent callers (e.g. runs in progress) that keep every worker busy: one per worker
  // where handing a point on costs nothing, more where points travel (an MPI pool).
  virtual int Concurrency() const { return Workers(); }
  // Evaluates xs[0..n) of `problem` (points already checked); rethrows the first exception.
  virtual std::vector<Evaluation> EvaluateBatch(const Problem& problem,
                                                const std::vector<std::vector<double>>& xs,
                                                std::size_t n) = 0;
  std::vector<Evaluation> EvaluateBatch(const Problem& problem,
                                        const std::vector<std::vector<double>>& xs) {
    return EvaluateBatch(problem, xs, xs.size());
  }
  // Evaluates xs[i] on *problems[i] for every i (points already checked): one batch over several
  // problems (e.g. one gait on several robots), scheduled like one batch; rethrows the first
  // exception. This default evaluates the points of each problem as one EvaluateBatch, problem
  // after problem.
  virtual std::vector<Evaluation> EvaluateEach(const std::vector<const Problem*>& problems,
                                               const std::vector<std::vector<double>>& xs) {
    std::vector<Evaluation> out(xs.size());
    std::vector<bool> done(xs.size(), false);
    for (std::size_t i = 0; i < xs.size(); ++i) {
      if (done[i]) continue;
      std::vector<std::size_t> same;
      std::vector<std::vector<double>> points;
      for (std::size_t j = i; j < xs.size(); ++j) {
        if (done[j] || problems[j] != problems[i]) continue;
        same.push_back(j);
        points.push_back(xs[j]);
        done[j] = true;
      }
      std::vector<Evaluation> values = EvaluateBatch(*problems[i], points);
      for (std::size_t k = 0; k < same.size(); ++k) out[same[k]] = std::move(values[k]);
    }
    return out;
  }
  // Declares that `problem` was built from `spec` by MakeProblem, so that other processes
  // can rebuild it; an undeclared problem is evaluated in this process only. Must outlive the
  // batches of the problem; ForgetProblem before destroying it.
  virtual void DeclareProblem(const Problem& problem, const ObjectiveSpec& spec) {
    (void)problem;
    (void)spec;
  }
  virtual void ForgetProblem(const Problem& problem) { (void)problem; }
};

// Evaluates in the calling thread.
class SerialEvaluator : public Evaluator {
 public:
  int Workers() const override { return 1; }
  std::vector<Evaluation> EvaluateBatch(const Problem& problem,
                                        const std::vector<std::vector<double>>& xs,
                                        std::size_t n) override {
    std::vector<Evaluation> out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = problem.Evaluate(xs[i]);
    return out;
  }
  using Evaluator::EvaluateBatch;
};

// Declares a problem to an evaluator for as long as it lives.
class DeclaredProblem {
 public:
  DeclaredProblem(Evaluator& evaluator, const Problem& problem, const ObjectiveSpec& spec)
      : evaluator_(evaluator), problem_(problem) {
    evaluator_.DeclareProblem(problem_, spec);
  }
  ~DeclaredProblem() { evaluator_.ForgetProblem(problem_); }
  DeclaredProblem(const DeclaredProblem&) = delete;
  DeclaredProblem& operator=(const DeclaredProblem&) = delete;

 private:
  Evaluator& evaluator_;
  const Problem& problem_;
};

}  // namespace gaitopt::objective
