// A fixed set of worker threads shared by every caller: the Evaluator of one process.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "objective/evaluator.hpp"

namespace gaitopt::objective {

// Runs index ranges on `threads` worker threads; several callers may submit at once and the
// workers take their indices first come, first served. With threads == 1 there is no worker
// and every call runs inline in its caller. Results must be written by index, so the outcome
// never depends on scheduling.
class ThreadPool : public Evaluator {
 public:
  // threads >= 1.
  explicit ThreadPool(int threads);
  ~ThreadPool() override;
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int Threads() const { return threads_; }
  int Workers() const override { return threads_; }
  // Calls fn(i) for every i in [0, n) and waits for them; rethrows the first exception after
  // all finished.
  void ParallelFor(std::size_t n, const std::function<void(std::size_t)>& fn);
  // The parts of every point (Problem::Parts) are evaluated as one flat set of tasks, then
  // combined per point: the same values as Evaluate on any thread count.
  std::vector<Evaluation> EvaluateBatch(const Problem& problem,
                                        const std::vector<std::vector<double>>& xs,
                                        std::size_t n) override;
  using Evaluator::EvaluateBatch;
  // Every point on its own worker, first come, first served (each Evaluate folds its parts).
  std::vector<Evaluation> EvaluateEach(const std::vector<const Problem*>& problems,
                                       const std::vector<std::vector<double>>& xs) override;

 private:
  struct Job {
    const std::function<void(std::size_t)>* fn;
    std::size_t size, next = 0, finished = 0;
    std::exception_ptr error;
  };
  void WorkerLoop();

  int threads_;
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  // Jobs with indices not yet taken, oldest first.
  std::deque<Job*> open_;
  bool stop_ = false;
};

}  // namespace gaitopt::objective
