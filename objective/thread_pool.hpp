// A fixed set of worker threads that run an index range in parallel.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace gaitopt::objective {

// Runs fn(0..n-1) on `threads` threads (the caller's thread is one of them). Results must be
// written by index, so the outcome never depends on scheduling. Not reentrant.
class ThreadPool {
 public:
  // threads >= 1; 1 runs everything inline.
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int Threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls fn(i) for every i in [0, n); rethrows the first exception after all finished.
  void ParallelFor(std::size_t n, const std::function<void(std::size_t)>& fn);

 private:
  void WorkerLoop();
  void RunShare();

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(std::size_t)>* job_ = nullptr;
  std::size_t job_size_ = 0, next_ = 0, finished_ = 0;
  long generation_ = 0;
  int busy_workers_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace gaitopt::objective
