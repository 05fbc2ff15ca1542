#include "objective/thread_pool.hpp"

#include <iterator>
#include <stdexcept>
#include <string>

#include "objective/input_error.hpp"

namespace gaitopt::objective {

ThreadPool::ThreadPool(int threads) : threads_(threads) {
  if (threads < 1)
    throw objective::InputError("threads", "", "",
                                "threads = " + std::to_string(threads) + ": expected >= 1");
  if (threads > 1)
    for (int i = 0; i < threads; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::WorkerLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [&] { return stop_ || !open_.empty(); });
    if (stop_) return;
    Job* job = open_.front();
    const std::size_t i = job->next++;
    if (job->next == job->size) open_.pop_front();
    lock.unlock();
    std::exception_ptr error;
    try {
      (*job->fn)(i);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !job->error) job->error = error;
    if (++job->finished == job->size) done_.notify_all();
  }
}

void ThreadPool::ParallelFor(std::size_t n, const std::function<void(std::size_t)>& fn) {
  if (n == 0) return;
  if (workers_.empty()) {
    for (std::size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  Job job{&fn, n, 0, 0, nullptr};
  std::unique_lock<std::mutex> lock(mutex_);
  open_.push_back(&job);
  if (n == 1)
    wake_.notify_one();
  else
    wake_.notify_all();
  done_.wait(lock, [&] { return job.finished == job.size; });
  if (job.error) std::rethrow_exception(job.error);
}

std::vector<Evaluation> ThreadPool::EvaluateBatch(const Problem& problem,
                                                  const std::vector<std::vector<double>>& xs,
                                                  std::size_t n) {
  std::vector<Evaluation> out(n);
  const std::size_t parts = static_cast<std::size_t>(problem.Parts());
  if (parts <= 1) {
    ParallelFor(n, [&](std::size_t i) { out[i] = problem.Evaluate(xs[i]); });
    return out;
  }
  // n points of `parts` parts each, flattened: every worker stays busy even with one point.
  std::vector<Evaluation> flat(n * parts);
  ParallelFor(n * parts, [&](std::size_t i) {
    flat[i] = problem.EvaluatePart(xs[i / parts], static_cast<int>(i % parts));
  });
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = problem.CombineParts(
        xs[i], std::vector<Evaluation>(std::make_move_iterator(flat.begin() + i * parts),
                                       std::make_move_iterator(flat.begin() + (i + 1) * parts)));
  }
  return out;
}

std::vector<Evaluation> ThreadPool::EvaluateEach(const std::vector<const Problem*>& problems,
                                                 const std::vector<std::vector<double>>& xs) {
  std::vector<Evaluation> out(xs.size());
  ParallelFor(xs.size(), [&](std::size_t i) { out[i] = problems[i]->Evaluate(xs[i]); });
  return out;
}

}  // namespace gaitopt::objective
