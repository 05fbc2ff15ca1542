// A worker rank: rebuilds each declared Problem from its spec with the objective factory and
// returns the values of the points rank 0 sends, on `threads` threads when it says so.
#include "mpi/mpi_worker.hpp"

#include <pthread.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "mpi/mpi_transport.hpp"

namespace gaitopt::mpi {

namespace {

// The answer to one point: (kResult, evaluation) or (kError, message).
std::pair<int, Buffer> Evaluate(std::uint64_t key, const objective::Problem& problem,
                                const std::vector<double>& x) {
  try {
    return {kResult, EncodeResult(key, problem.Evaluate(x))};
  } catch (const std::exception& error) {
    return {kError, EncodeError(key, error.what())};
  } catch (...) {
    return {kError, EncodeError(key, "an exception that is not a std::exception")};
  }
}

int Serve();

}  // namespace

int ServeRankZero() {
  // What goes wrong outside an evaluation (a damaged message, MPI failing) ends this rank with
  // a message naming it, and the job with it (rank 0 cannot go on with a worker in that state).
  try {
    return Serve();
  } catch (const std::exception& error) {
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    std::cerr << "gaitopt: error: worker rank " << rank << ": " << error.what() << "\n"
              << std::flush;
    MPI_Abort(MPI_COMM_WORLD, 1);
    return 1;
  }
}

namespace {

int Serve() {
  ProblemBuilder builder;
  std::map<int, std::unique_ptr<objective::Problem>> problems;
  std::map<int, std::string> unbuildable;  // problem id -> why the builder refused it
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  // With several threads: points wait in `tasks`, answers in `answers` for the MPI thread.
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<std::pair<std::uint64_t, std::pair<const objective::Problem*, std::vector<double>>>>
      tasks;
  std::vector<std::pair<int, Buffer>> answers;
  std::condition_variable answered;  // an evaluating thread has put an answer in `answers`
  bool stop = false;
  std::vector<std::thread> pool;
  // Points given to the threads and not answered yet (MPI thread only).
  std::size_t held = 0;
  auto last_active = std::chrono::steady_clock::now();
  auto work = [&] {
    pthread_setname_np(pthread_self(), "evaluator");
    std::unique_lock<std::mutex> lock(mutex);
    while (true) {
      wake.wait(lock, [&] { return stop || !tasks.empty(); });
      if (tasks.empty()) return;
      auto task = std::move(tasks.front());
      tasks.pop_front();
      lock.unlock();
      auto answer = Evaluate(task.first, *task.second.first, task.second.second);
      lock.lock();
      answers.push_back(std::move(answer));
      answered.notify_one();
    }
  };
  bool running = true;
  while (running) {
    std::vector<std::pair<int, Buffer>> ready;
    {
      std::lock_guard<std::mutex> lock(mutex);
      ready.swap(answers);
    }
    for (const auto& [tag, b] : ready) Send(b, 0, tag);
    held -= ready.size();
    const auto now = std::chrono::steady_clock::now();
    if (!ready.empty()) last_active = now;
    MPI_Status status;
    if (!Probe(0, &status)) {
      if (!ready.empty()) continue;
      // Nothing to do: the longer it has been idle, the less often it looks (a tenth of the idle
      // time so far, kIdle to kSlowPoll), so an idle rank leaves its core to the others. With
      // every thread busy rank 0 sends no point before one is answered, which wakes this thread.
      auto wait = std::clamp(
          std::chrono::duration_cast<std::chrono::microseconds>((now - last_active) / 10),
          std::chrono::microseconds(kIdle), kSlowPoll);
      if (pool.empty()) {
        std::this_thread::sleep_for(wait);
      } else {
        if (held >= pool.size()) wait = kSlowPoll;
        std::unique_lock<std::mutex> lock(mutex);
        answered.wait_for(lock, wait, [&] { return !answers.empty(); });
      }
      continue;
    }
    std::vector<char> bytes = Receive(status);
    switch (status.MPI_TAG) {
      case kStart: {
        const int threads = DecodeStart(std::move(bytes));
        if (threads > 1)
          for (int i = 0; i < threads; ++i) pool.emplace_back(work);
        break;
      }
      case kProblem: {
        // A problem this rank cannot build (e.g. a setting its build refuses) is not fatal: every
        // point of it is answered with the reason, which rank 0 raises in the run that sent it.
        const ProblemMessage message = DecodeProblem(std::move(bytes));
        try {
          problems[message.id] = builder.Build(message);
          unbuildable.erase(message.id);
        } catch (const std::exception& error) {
          problems.erase(message.id);
          unbuildable[message.id] = error.what();
        }
        break;
      }
      case kForget: {
        // Every point of a problem is answered before rank 0 forgets it.
        const int id = DecodeForget(std::move(bytes));
        problems.erase(id);
        unbuildable.erase(id);
        break;
      }
      case kTask: {
        TaskMessage task = DecodeTask(std::move(bytes));
        const auto found = problems.find(task.problem);
        if (found == problems.end()) {
          const auto why = unbuildable.find(task.problem);
          Send(EncodeError(task.key,
                           "rank " + std::to_string(rank) + " could not build problem " +
                               std::to_string(task.problem) + ": " +
                               (why == unbuildable.end() ? "it was never declared" : why->second)),
               0, kError);
          break;
        }
        const objective::Problem& problem = *found->second;
        if (pool.empty()) {
          const auto [tag, answer] = Evaluate(task.key, problem, task.x);
          Send(answer, 0, tag);
        } else {
          {
            std::lock_guard<std::mutex> lock(mutex);
            tasks.push_back({task.key, {&problem, std::move(task.x)}});
          }
          ++held;
          wake.notify_one();
        }
        break;
      }
      case kStop:
        running = false;
        break;
      default:
        throw std::logic_error("unexpected MPI message tag " + std::to_string(status.MPI_TAG));
    }
    // After the message is handled (a point evaluated inline included): the next one is due now.
    last_active = std::chrono::steady_clock::now();
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    stop = true;
  }
  wake.notify_all();
  for (auto& t : pool) t.join();
  return 0;
}

}  // namespace

}  // namespace gaitopt::mpi
