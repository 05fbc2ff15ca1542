// Rank 0's evaluator: every count, budget and record stays here; points of declared problems
// go to the worker ranks, the rest (and what the ranks leave) to local threads.
#include "mpi/mpi_pool.hpp"

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "mpi/mpi_transport.hpp"

namespace gaitopt::mpi {

namespace {

// A queue of points served by `threads` local threads and by every other rank's `threads`
// workers (a rank gets a new point whenever one of its points comes back).
class Pool : public objective::Evaluator {
 public:
  Pool(int threads, int size) : threads_(threads), size_(size), free_(size, threads) {
    const Buffer start = EncodeStart(threads);
    for (int r = 1; r < size; ++r) Send(start, r, kStart);
    for (int i = 0; i < threads; ++i) local_.emplace_back([this] { LocalLoop(); });
    messenger_ = std::thread([this] { MessengerLoop(); });
  }
  ~Pool() override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : local_) t.join();
    messenger_.join();
  }
  int Workers() const override { return threads_ * size_; }
  int Ranks() const override { return size_; }
  int ThreadsPerRank() const override { return threads_; }

  void DeclareProblem(const objective::Problem& problem,
                      const objective::ObjectiveSpec& spec) override {
    std::lock_guard<std::mutex> lock(mutex_);
    const int id = next_problem_++;
    ids_[&problem] = id;
    control_.push_back({kProblem, EncodeProblem(id, spec)});
  }
  void ForgetProblem(const objective::Problem& problem) override {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = ids_.find(&problem);
    if (it == ids_.end()) return;
    control_.push_back({kForget, EncodeForget(it->second)});
    ids_.erase(it);
  }

  std::vector<objective::Evaluation> EvaluateBatch(const objective::Problem& problem,
                                                   const std::vector<std::vector<double>>& xs,
                                                   std::size_t n) override {
    std::vector<objective::Evaluation> out(n);
    if (n == 0) return out;
    Batch batch{&problem, &xs, &out, n, -1, 0, nullptr};
    std::unique_lock<std::mutex> lock(mutex_);
    const auto it = ids_.find(&problem);
    batch.problem_id = it == ids_.end() ? -1 : it->second;
    for (std::size_t i = 0; i < n; ++i) queue_.push_back({&batch, i});
    lock.unlock();
    wake_.notify_all();
    lock.lock();
    batch_done_.wait(lock, [&] { return batch.finished == batch.size; });
    if (batch.error) std::rethrow_exception(batch.error);
    return out;
  }
  using Evaluator::EvaluateBatch;

 private:
  struct Batch {
    const objective::Problem* problem;
    const std::vector<std::vector<double>>* xs;
    std::vector<objective::Evaluation>* out;
    std::size_t size;
    int problem_id = -1;
    std::size_t finished = 0;
    std::exception_ptr error;
  };
  struct Task {
    Batch* batch;
    std::size_t index;
  };
  struct Control {
    int tag;
    Buffer message;
  };

  // Called with mutex_ held.
  void Finish(const Task& task, std::exception_ptr error) {
    if (error && !task.batch->error) task.batch->error = error;
    if (++task.batch->finished == task.batch->size) batch_done_.notify_all();
  }

  void LocalLoop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      if (queue_.empty()) return;
      const Task task = queue_.front();
      queue_.pop_front();
      lock.unlock();
      std::exception_ptr error;
      try {
        (*task.batch->out)[task.index] =
            task.batch->problem->Evaluate((*task.batch->xs)[task.index]);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      Finish(task, error);
    }
  }

  // The one thread that talks MPI while the pool lives.
  void MessengerLoop() {
    std::map<std::uint64_t, Task> in_flight;
    std::uint64_t next_key = 0;
    while (true) {
      bool acted = false;
      std::vector<std::pair<int, Buffer>> sends;  // (rank, task message)
      std::vector<Control> control;
      bool stopping;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        control.swap(control_);
        // Hands the oldest remote-able points to the ranks with free workers.
        for (auto it = queue_.begin(); it != queue_.end();) {
          if (it->batch->problem_id < 0) {
            ++it;
            continue;
          }
          int rank = 0;
          for (int r = 1; r < size_; ++r)
            if (free_[r] > 0 && (rank == 0 || free_[r] > free_[rank])) rank = r;
          if (rank == 0) break;
          --free_[rank];
          sends.emplace_back(
              rank, EncodeTask({next_key, it->batch->problem_id, (*it->batch->xs)[it->index]}));
          in_flight.emplace(next_key++, *it);
          it = queue_.erase(it);
        }
        stopping = stop_ && queue_.empty();
      }
      for (const auto& c : control)
        for (int r = 1; r < size_; ++r) Send(c.message, r, c.tag);
      for (const auto& [rank, b] : sends) Send(b, rank, kTask);
      acted = !control.empty() || !sends.empty();
      // Takes in every answer that has arrived.
      while (true) {
        int flag = 0;
        MPI_Status status;
        MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
        if (!flag) break;
        acted = true;
        Answer answer = DecodeAnswer(status.MPI_TAG, Receive(status));
        const auto found = in_flight.find(answer.key);
        if (found == in_flight.end()) throw std::logic_error("MPI answer for an unknown point");
        const Task task = found->second;
        in_flight.erase(found);
        std::exception_ptr error;
        if (answer.ok) {
          (*task.batch->out)[task.index] = std::move(answer.evaluation);
        } else {
          error = std::make_exception_ptr(std::runtime_error(
              "rank " + std::to_string(status.MPI_SOURCE) + ": " + answer.error));
        }
        std::lock_guard<std::mutex> lock(mutex_);
        ++free_[status.MPI_SOURCE];
        Finish(task, error);
      }
      if (stopping && in_flight.empty()) break;
      if (!acted) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait_for(lock, kIdle);
      }
    }
    StopWorkers(size_);
  }

  const int threads_, size_;
  std::mutex mutex_;
  std::condition_variable wake_, batch_done_;
  std::deque<Task> queue_;
  std::vector<Control> control_;
  std::vector<int> free_;  // per rank: workers without a point
  std::map<const objective::Problem*, int> ids_;
  int next_problem_ = 0;
  bool stop_ = false;
  std::vector<std::thread> local_;
  std::thread messenger_;
};

}  // namespace

std::unique_ptr<objective::Evaluator> MakePool(int threads, int size) {
  return std::make_unique<Pool>(threads, size);
}

void StopWorkers(int size) {
  const Buffer empty;
  for (int r = 1; r < size; ++r) Send(empty, r, kStop);
}

}  // namespace gaitopt::mpi
