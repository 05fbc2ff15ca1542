// Rank 0's evaluator: every count, budget and record stays here; points of declared problems
// go to the worker ranks, the rest (and what the ranks leave) to local threads.
#include "mpi/mpi_pool.hpp"

#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "mpi/mpi_transport.hpp"

namespace gaitopt::mpi {

namespace {

// How often rank 0 looks whether the worker processes on its machine still run: well inside
// the second mpirun leaves between its SIGTERM and its SIGKILL after a rank died.
constexpr auto kWatchPeriod = std::chrono::milliseconds(20);

// Names the calling thread (seen by top -H, perf and tests/bench/mpi_vs_threads.py).
void NameThread(const char* name) { pthread_setname_np(pthread_self(), name); }

// True when process `pid` has ended (gone, or a zombie nobody reaped yet).
bool ProcessEnded(long pid) {
  if (::kill(static_cast<pid_t>(pid), 0) != 0) return errno == ESRCH;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text;
  std::getline(stat, text);
  const auto paren = text.rfind(')');
  if (paren == std::string::npos || paren + 2 >= text.size()) return false;
  const char state = text[paren + 2];
  return state == 'Z' || state == 'X';
}

// A queue of points served by `threads` local threads and by every other rank's `threads`
// workers (a rank gets a new point whenever one of its points comes back).
class Pool : public objective::Evaluator {
 public:
  Pool(int threads, std::vector<Peer> peers, std::string resume)
      : threads_(threads),
        size_(static_cast<int>(peers.size())),
        peers_(std::move(peers)),
        resume_(std::move(resume)),
        free_(peers_.size(), threads),
        ended_(peers_.size(), false),
        watched_(peers_.size(), false),
        since_(peers_.size()) {
    // Only processes rank 0 can see (same machine, same process namespace) are watched.
    for (int r = 1; r < size_; ++r)
      watched_[r] = peers_[r].same_host && peers_[r].pid > 0 && !ProcessEnded(peers_[r].pid);
    const Buffer start = EncodeStart(threads);
    for (int r = 1; r < size_; ++r) Send(start, r, kStart);
    for (int i = 0; i < threads; ++i) {
      local_.emplace_back([this] {
        NameThread("evaluator");
        LocalLoop();
      });
    }
    messenger_ = std::thread([this] {
      NameThread("messenger");
      MessengerLoop();
    });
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
  // One more run per remote worker: while a worker's answer travels back, through the run and
  // its optimizer, to a new point, the worker evaluates another run's point.
  int Concurrency() const override { return 2 * threads_ * size_; }

  void DeclareProblem(const objective::Problem& problem,
                      const objective::ObjectiveSpec& spec) override {
    std::lock_guard<std::mutex> lock(mutex_);
    const int id = next_problem_++;
    ids_[&problem] = id;
    control_.push_back({kProblem, EncodeProblem(id, spec)});
    wake_.notify_all();
  }
  void ForgetProblem(const objective::Problem& problem) override {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = ids_.find(&problem);
    if (it == ids_.end()) return;
    control_.push_back({kForget, EncodeForget(it->second)});
    ids_.erase(it);
    wake_.notify_all();
  }

  std::vector<objective::Evaluation> EvaluateBatch(const objective::Problem& problem,
                                                   const std::vector<std::vector<double>>& xs,
                                                   std::size_t n) override {
    return Run(std::vector<const objective::Problem*>(n, &problem), xs, n);
  }
  using Evaluator::EvaluateBatch;
  std::vector<objective::Evaluation> EvaluateEach(
      const std::vector<const objective::Problem*>& problems,
      const std::vector<std::vector<double>>& xs) override {
    return Run(problems, xs, xs.size());
  }

 private:
  struct Batch {
    const std::vector<std::vector<double>>* xs;
    std::vector<objective::Evaluation>* out;
    std::size_t size;
    std::size_t finished = 0;
    std::exception_ptr error;
  };
  struct Task {
    Batch* batch;
    std::size_t index;
    const objective::Problem* problem;
    // The id the workers know the problem by; -1: not declared, evaluated here only.
    int problem_id;
  };
  struct Control {
    int tag;
    Buffer message;
  };
  struct Remote {
    Task task;
    int rank;
    std::chrono::steady_clock::time_point sent;
  };

  std::vector<objective::Evaluation> Run(const std::vector<const objective::Problem*>& problems,
                                         const std::vector<std::vector<double>>& xs,
                                         std::size_t n) {
    std::vector<objective::Evaluation> out(n);
    if (n == 0) return out;
    Batch batch{&xs, &out, n, 0, nullptr};
    std::unique_lock<std::mutex> lock(mutex_);
    for (std::size_t i = 0; i < n; ++i) {
      const auto it = ids_.find(problems[i]);
      queue_.push_back({&batch, i, problems[i], it == ids_.end() ? -1 : it->second});
    }
    lock.unlock();
    wake_.notify_all();
    lock.lock();
    batch_done_.wait(lock, [&] { return batch.finished == batch.size; });
    if (batch.error) std::rethrow_exception(batch.error);
    return out;
  }

  // Called with mutex_ held.
  void Finish(const Task& task, std::exception_ptr error) {
    if (error && !task.batch->error) task.batch->error = error;
    if (++task.batch->finished == task.batch->size) batch_done_.notify_all();
  }

  void LocalLoop() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (true) {
      ++idle_local_;
      wake_.wait(lock, [&] { return stop_ || !queue_.empty(); });
      --idle_local_;
      if (queue_.empty()) return;
      const Task task = queue_.front();
      queue_.pop_front();
      lock.unlock();
      std::exception_ptr error;
      try {
        (*task.batch->out)[task.index] = task.problem->Evaluate((*task.batch->xs)[task.index]);
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      Finish(task, error);
    }
  }

  // Rank `rank` (-1: the MPI library as a whole) is lost: named on stderr once, with the
  // command that resumes; it gets no more points and its points in flight go back to the queue
  // (an evaluation is a pure function of the point, so another worker gives the same value).
  void RankLost(int rank, const std::string& why) {
    std::vector<int> lost;
    for (int r = 1; r < size_; ++r)
      if ((rank < 0 || r == rank) && !ended_[r]) lost.push_back(r);
    if (lost.empty()) return;
    std::size_t requeued = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (int r : lost) {
        ended_[r] = true;
        free_[r] = 0;
        outbox_.Abandon(r);
      }
      for (auto it = in_flight_.begin(); it != in_flight_.end();) {
        if (ended_[it->second.rank]) {
          queue_.push_front(it->second.task);
          ++requeued;
          it = in_flight_.erase(it);
        } else {
          ++it;
        }
      }
    }
    wake_.notify_all();
    std::string who;
    for (int r : lost) {
      if (!who.empty()) who += ", ";
      who += "rank " + std::to_string(r) + " (pid " + std::to_string(peers_[r].pid) + " on " +
             peers_[r].host + ")";
    }
    std::cerr << "gaitopt: error: " << who << " " << why << "; its " << requeued
              << " point(s) in flight go to the other workers. If mpirun ends the job now, every "
                 "finished result is kept and the same command resumes it, with or without "
                 "mpirun:\n  "
              << resume_ << "\n"
              << std::flush;
  }

  // The one thread that talks MPI while the pool lives.
  void MessengerLoop() {
    std::uint64_t next_key = 0;
    auto next_watch = std::chrono::steady_clock::now() + kWatchPeriod;
    while (true) {
      bool acted = false;
      std::vector<std::pair<int, Buffer>> sends;  // (rank, task message)
      std::vector<Control> control;
      bool stopping;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        control.swap(control_);
        // Hands the oldest remote-able points to the ranks with free workers; while every local
        // thread is busy, also one point ahead to each rank (kept in its MPI queue, so that its
        // worker starts it the moment it answers, without waiting for this thread to notice).
        for (auto it = queue_.begin(); it != queue_.end();) {
          if (it->problem_id < 0) {
            ++it;
            continue;
          }
          int rank = 0;
          for (int r = 1; r < size_; ++r)
            if (free_[r] > 0 && (rank == 0 || free_[r] > free_[rank])) rank = r;
          for (int r = 1; r < size_ && rank == 0 && idle_local_ == 0; ++r)
            if (free_[r] == 0 && !ended_[r]) rank = r;
          if (rank == 0) break;
          if (free_[rank] == threads_) since_[rank] = std::chrono::steady_clock::now();
          --free_[rank];
          sends.emplace_back(rank,
                             EncodeTask({next_key, it->problem_id, (*it->batch->xs)[it->index]}));
          in_flight_.emplace(next_key++, Remote{*it, rank, std::chrono::steady_clock::now()});
          it = queue_.erase(it);
        }
        stopping = stop_ && queue_.empty();
      }
      for (const auto& c : control) {
        for (int r = 1; r < size_; ++r) {
          if (ended_[r]) continue;
          try {
            outbox_.Post(c.message, r, c.tag);
          } catch (const TransportError& e) {
            RankLost(r, std::string("could not be reached: ") + e.what());
          }
        }
      }
      for (auto& [rank, b] : sends) {
        if (ended_[rank]) continue;  // its point went back to the queue
        try {
          outbox_.Post(std::move(b), rank, kTask);
        } catch (const TransportError& e) {
          RankLost(rank, std::string("could not be reached: ") + e.what());
        }
      }
      acted = !control.empty() || !sends.empty();
      // Takes in every answer that has arrived.
      try {
        outbox_.Progress();
        acted = ReceiveAnswers() || acted;
      } catch (const TransportError& e) {
        RankLost(e.Rank(), std::string("could not be reached: ") + e.what());
      }
      if (std::chrono::steady_clock::now() >= next_watch) {
        for (int r = 1; r < size_; ++r)
          if (watched_[r] && !ended_[r] && ProcessEnded(peers_[r].pid))
            RankLost(r, "ended unexpectedly (killed or crashed) while the job ran");
        next_watch = std::chrono::steady_clock::now() + kWatchPeriod;
      }
      if (stopping) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (in_flight_.empty()) break;
      }
      if (!acted) {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait_for(lock, IdleWait());
      }
    }
    for (int r = 1; r < size_; ++r) {
      if (ended_[r]) continue;
      try {
        outbox_.Post(Buffer(), r, kStop);
      } catch (const TransportError&) {
      }
    }
    // Every message delivered before MPI_Finalize (a rank lost meanwhile is given up).
    while (!outbox_.Empty()) {
      try {
        outbox_.Progress();
      } catch (const TransportError& e) {
        if (e.Rank() > 0) outbox_.Abandon(e.Rank());
      }
      std::this_thread::sleep_for(kIdle);
    }
  }

  // How long the messenger may sleep with nothing to do (mutex_ held; woken early by new points,
  // declarations and stop). Waking costs the evaluating threads of this process a context switch,
  // so it looks for answers often only when one is due: from 90 % of the typical time a rank
  // takes per answer after the rank that answered longest ago last answered, every kIdle;
  // before that every kSlowPoll at most (an early answer, e.g. a walk that failed at once, waits
  // that long); with nothing in flight, until woken (or the next look at the workers' processes).
  std::chrono::microseconds IdleWait() const {
    using std::chrono::microseconds;
    if (in_flight_.empty()) return std::chrono::duration_cast<microseconds>(kWatchPeriod);
    auto due = std::chrono::steady_clock::time_point::max();
    for (int r = 1; r < size_; ++r)
      if (free_[r] < threads_ && !ended_[r]) due = std::min(due, since_[r]);
    if (due == std::chrono::steady_clock::time_point::max()) return microseconds(kSlowPoll);
    due += std::chrono::duration_cast<std::chrono::steady_clock::duration>(0.9 * service_);
    const auto now = std::chrono::steady_clock::now();
    if (due <= now) return microseconds(kIdle);
    return std::clamp(std::chrono::duration_cast<microseconds>(due - now), microseconds(kIdle),
                      microseconds(kSlowPoll));
  }

  // Receives every waiting answer; true when there was one.
  bool ReceiveAnswers() {
    bool any = false;
    MPI_Status status;
    while (Probe(MPI_ANY_SOURCE, &status)) {
      any = true;
      const int source = status.MPI_SOURCE;
      Answer answer = DecodeAnswer(status.MPI_TAG, Receive(status));
      std::lock_guard<std::mutex> lock(mutex_);
      const auto found = in_flight_.find(answer.key);
      // An answer of a rank declared lost (its point was handed on) is dropped.
      if (found == in_flight_.end()) continue;
      const Task task = found->second.task;
      // The typical time from a rank's last answer (or the point sent to it idle) to its next
      // answer, as a moving average over the last ~5 answers.
      const auto now = std::chrono::steady_clock::now();
      const std::chrono::duration<double> took = now - std::max(found->second.sent, since_[source]);
      service_ = service_.count() == 0 ? took : 0.8 * service_ + 0.2 * took;
      since_[source] = now;
      in_flight_.erase(found);
      std::exception_ptr error;
      if (answer.ok) {
        (*task.batch->out)[task.index] = std::move(answer.evaluation);
      } else {
        error = std::make_exception_ptr(
            std::runtime_error("rank " + std::to_string(source) + ": " + answer.error));
      }
      ++free_[source];
      Finish(task, error);
    }
    return any;
  }

  const int threads_, size_;
  const std::vector<Peer> peers_;
  const std::string resume_;
  std::mutex mutex_;
  std::condition_variable wake_, batch_done_;
  std::deque<Task> queue_;
  std::vector<Control> control_;
  Outbox outbox_;  // messenger only
  // Per rank: workers without a point (-1: every worker busy and one point ahead).
  std::vector<int> free_;
  // Local threads waiting for a point.
  int idle_local_ = 0;
  // Points on worker ranks, by key (guarded by mutex_).
  std::map<std::uint64_t, Remote> in_flight_;
  // Per rank: lost (no more points); watched (its process is visible from here). Messenger only.
  std::vector<bool> ended_, watched_;
  std::map<const objective::Problem*, int> ids_;
  // Moving average of the time a rank takes from its last answer (or from a point sent to it
  // idle) to its next answer; per rank, when that was (guarded by mutex_).
  std::chrono::duration<double> service_{0};
  std::vector<std::chrono::steady_clock::time_point> since_;
  int next_problem_ = 0;
  bool stop_ = false;
  std::vector<std::thread> local_;
  std::thread messenger_;
};

}  // namespace

std::unique_ptr<objective::Evaluator> MakePool(int threads, std::vector<Peer> peers,
                                               std::string resume) {
  return std::make_unique<Pool>(threads, std::move(peers), std::move(resume));
}

void StopWorkers(int size) {
  const Buffer empty;
  for (int r = 1; r < size; ++r) Send(empty, r, kStop);
}

}  // namespace gaitopt::mpi
