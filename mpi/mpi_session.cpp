// The MPI pool: rank 0 keeps every count, budget and record; the other ranks rebuild each
// declared Problem from its spec with the objective factory and return values.
#include "mpi/mpi_session.hpp"

#include <mpi.h>

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <vector>

#include "objective/objective_factory.hpp"

namespace gaitopt::mpi {

namespace {

Session* current = nullptr;

// Message tags. Rank 0 -> worker: start, problem, forget, task, stop; worker -> rank 0:
// result, error.
enum Tag : int { kStart = 1, kProblem, kForget, kTask, kStop, kResult, kError };

// Sleep of a polling loop with nothing to do: short against an evaluation (milliseconds for
// the gait), long enough to leave the core to the evaluating threads.
constexpr auto kIdle = std::chrono::microseconds(50);

std::uint64_t Fnv1a(const char* data, std::size_t n, std::uint64_t h = 1469598103934665603ull) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t HashOfFile(const char* path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> buffer(1 << 16);
  std::uint64_t h = 1469598103934665603ull;
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    h = Fnv1a(buffer.data(), static_cast<std::size_t>(in.gcount()), h);
  }
  return h;
}

// A byte buffer written and read in order.
class Buffer {
 public:
  Buffer() = default;
  explicit Buffer(std::vector<char> bytes) : bytes_(std::move(bytes)) {}
  template <typename T>
  void Put(const T& v) {
    const char* p = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void PutDoubles(const std::vector<double>& v) {
    Put<std::uint64_t>(v.size());
    if (v.empty()) return;
    const char* p = reinterpret_cast<const char*>(v.data());
    bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(double));
  }
  void PutString(const std::string& s) {
    Put<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  template <typename T>
  T Get() {
    T v;
    Need(sizeof(T));
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::vector<double> GetDoubles() {
    const auto n = Get<std::uint64_t>();
    Need(n * sizeof(double));
    std::vector<double> v(n);
    if (n) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(double));
    at_ += n * sizeof(double);
    return v;
  }
  std::string GetString() {
    const auto n = Get<std::uint64_t>();
    Need(n);
    std::string s(bytes_.data() + at_, n);
    at_ += n;
    return s;
  }
  const std::vector<char>& Bytes() const { return bytes_; }

 private:
  void Need(std::size_t n) const {
    if (at_ + n > bytes_.size()) throw std::runtime_error("MPI message shorter than expected");
  }
  std::vector<char> bytes_;
  std::size_t at_ = 0;
};

void PutEvaluation(Buffer& b, const objective::Evaluation& e) {
  b.Put(e.value);
  b.Put(e.penalized);
  b.Put<std::uint8_t>(e.feasible ? 1 : 0);
  b.PutDoubles(e.constraints);
  b.PutDoubles(e.metrics);
  b.PutString(e.failure);
  b.PutString(e.infeasible_reason);
}

objective::Evaluation GetEvaluation(Buffer& b) {
  objective::Evaluation e;
  e.value = b.Get<double>();
  e.penalized = b.Get<double>();
  e.feasible = b.Get<std::uint8_t>() != 0;
  e.constraints = b.GetDoubles();
  e.metrics = b.GetDoubles();
  e.failure = b.GetString();
  e.infeasible_reason = b.GetString();
  return e;
}

void Send(const Buffer& b, int rank, int tag) {
  MPI_Send(b.Bytes().data(), static_cast<int>(b.Bytes().size()), MPI_BYTE, rank, tag,
           MPI_COMM_WORLD);
}

// Receives the probed message.
std::vector<char> Receive(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_BYTE, &count);
  std::vector<char> bytes(static_cast<std::size_t>(count));
  MPI_Recv(bytes.data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return bytes;
}

nlohmann::json SpecJson(const objective::ObjectiveSpec& spec) {
  nlohmann::json settings = nlohmann::json::array();
  for (const auto& [k, v] : spec.settings_text) settings.push_back({k, v});
  return {{"name", spec.name}, {"dimension", spec.dimension}, {"settings", settings}};
}

std::unique_ptr<objective::Problem> ProblemFromJson(const nlohmann::json& j) {
  objective::Settings settings;
  for (const auto& kv : j["settings"])
    settings.emplace_back(kv[0].get<std::string>(), kv[1].get<std::string>());
  const std::string name = j["name"].get<std::string>();
  std::optional<int> dimension;
  if (name != "gait") dimension = j["dimension"].get<int>();
  objective::Settings rest;
  return objective::MakeProblem(objective::ResolveObjective(name, dimension, settings, &rest));
}

// Rank 0's evaluator: a queue of points served by `threads` local threads and by every other
// rank's `threads` workers (a rank gets a new point whenever one of its points comes back).
class Pool : public objective::Evaluator {
 public:
  Pool(int threads, int size) : threads_(threads), size_(size), free_(size, threads) {
    Buffer start;
    start.Put<std::int32_t>(threads);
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
    Buffer b;
    b.Put<std::int32_t>(id);
    b.PutString(SpecJson(spec).dump());
    control_.push_back({kProblem, std::move(b)});
  }
  void ForgetProblem(const objective::Problem& problem) override {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = ids_.find(&problem);
    if (it == ids_.end()) return;
    Buffer b;
    b.Put<std::int32_t>(it->second);
    control_.push_back({kForget, std::move(b)});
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
          Buffer b;
          b.Put<std::uint64_t>(next_key);
          b.Put<std::int32_t>(it->batch->problem_id);
          b.PutDoubles((*it->batch->xs)[it->index]);
          in_flight.emplace(next_key++, *it);
          sends.emplace_back(rank, std::move(b));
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
        Buffer b(Receive(status));
        const auto key = b.Get<std::uint64_t>();
        const auto found = in_flight.find(key);
        if (found == in_flight.end()) throw std::logic_error("MPI answer for an unknown point");
        const Task task = found->second;
        in_flight.erase(found);
        std::exception_ptr error;
        if (status.MPI_TAG == kResult) {
          (*task.batch->out)[task.index] = GetEvaluation(b);
        } else {
          error = std::make_exception_ptr(std::runtime_error(
              "rank " + std::to_string(status.MPI_SOURCE) + ": " + b.GetString()));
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
    Buffer empty;
    for (int r = 1; r < size_; ++r) Send(empty, r, kStop);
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

bool LaunchedByMpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(name)) return true;
  return false;
}

}  // namespace

std::string LibraryVersion() {
  char version[MPI_MAX_LIBRARY_VERSION_STRING];
  int length = 0;
  MPI_Get_library_version(version, &length);
  std::string text(version, static_cast<std::size_t>(length));
  const auto comma = text.find(',');
  if (comma != std::string::npos) text.resize(comma);
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

Session::Session(int argc, char** argv) {
  current = this;
  if (!LaunchedByMpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided);
  launched_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  // Same binary, same options on every rank.
  std::string options;
  for (int i = 1; i < argc; ++i) options += std::string(argv[i]) + '\0';
  const std::uint64_t mine[2] = {HashOfFile("/proc/self/exe"),
                                 Fnv1a(options.data(), options.size())};
  std::vector<std::uint64_t> all(2 * static_cast<std::size_t>(size_));
  MPI_Gather(mine, 2, MPI_UINT64_T, all.data(), 2, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  int verdict = 0;
  if (rank_ == 0) {
    for (int r = 1; r < size_ && !verdict; ++r) {
      if (all[2 * r] != all[0]) {
        verdict = 1;
        mismatch_ = "rank " + std::to_string(r) +
                    " runs a different gaitopt binary than rank 0: every rank must run the same "
                    "build";
      } else if (all[2 * r + 1] != all[1]) {
        verdict = 1;
        mismatch_ = "rank " + std::to_string(r) +
                    " was started with other options than rank 0: every rank must get the same "
                    "command line";
      }
    }
  }
  MPI_Bcast(&verdict, 1, MPI_INT, 0, MPI_COMM_WORLD);
  if (verdict && rank_ != 0) mismatch_ = "options or binary differ from rank 0";
}

Session::~Session() {
  Stop();
  if (launched_) MPI_Finalize();
  current = nullptr;
}

objective::Evaluator* Session::ProcessEvaluator(int threads) {
  if (!launched_ || rank_ != 0 || stopped_ || !mismatch_.empty()) return nullptr;
  if (!pool_) pool_ = std::make_unique<Pool>(threads, size_);
  return pool_.get();
}

void Session::Stop() {
  if (!launched_ || rank_ != 0 || stopped_) return;
  stopped_ = true;
  if (pool_) {
    pool_.reset();  // sends stop to every worker
  } else if (mismatch_.empty()) {
    Buffer empty;
    for (int r = 1; r < size_; ++r) Send(empty, r, kStop);
  }
}

int Session::ServeAsWorker() {
  if (!launched_ || rank_ == 0 || !mismatch_.empty()) return mismatch_.empty() ? 0 : 2;
  std::map<int, std::unique_ptr<objective::Problem>> problems;
  int threads = 1;
  // With several threads: points wait in `tasks`, answers in `answers` for the MPI thread.
  std::mutex mutex;
  std::condition_variable wake;
  std::deque<std::pair<std::uint64_t, std::pair<const objective::Problem*, std::vector<double>>>>
      tasks;
  std::vector<std::pair<int, Buffer>> answers;
  bool stop = false;
  std::vector<std::thread> pool;
  auto evaluate = [](std::uint64_t key, const objective::Problem& problem,
                     const std::vector<double>& x) -> std::pair<int, Buffer> {
    Buffer b;
    b.Put(key);
    try {
      const objective::Evaluation e = problem.Evaluate(x);
      PutEvaluation(b, e);
      return {kResult, std::move(b)};
    } catch (const std::exception& error) {
      b.PutString(error.what());
      return {kError, std::move(b)};
    }
  };
  auto work = [&] {
    std::unique_lock<std::mutex> lock(mutex);
    while (true) {
      wake.wait(lock, [&] { return stop || !tasks.empty(); });
      if (tasks.empty()) return;
      auto task = std::move(tasks.front());
      tasks.pop_front();
      lock.unlock();
      auto answer = evaluate(task.first, *task.second.first, task.second.second);
      lock.lock();
      answers.push_back(std::move(answer));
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
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      if (ready.empty()) std::this_thread::sleep_for(kIdle);
      continue;
    }
    Buffer b(Receive(status));
    switch (status.MPI_TAG) {
      case kStart:
        threads = b.Get<std::int32_t>();
        if (threads > 1)
          for (int i = 0; i < threads; ++i) pool.emplace_back(work);
        break;
      case kProblem: {
        const int id = b.Get<std::int32_t>();
        problems[id] = ProblemFromJson(nlohmann::json::parse(b.GetString()));
        break;
      }
      case kForget: {
        // Every point of a problem is answered before rank 0 forgets it.
        problems.erase(b.Get<std::int32_t>());
        break;
      }
      case kTask: {
        const auto key = b.Get<std::uint64_t>();
        const int id = b.Get<std::int32_t>();
        std::vector<double> x = b.GetDoubles();
        const objective::Problem& problem = *problems.at(id);
        if (pool.empty()) {
          const auto [tag, answer] = evaluate(key, problem, x);
          Send(answer, 0, tag);
        } else {
          {
            std::lock_guard<std::mutex> lock(mutex);
            tasks.push_back({key, {&problem, std::move(x)}});
          }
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
  }
  {
    std::lock_guard<std::mutex> lock(mutex);
    stop = true;
  }
  wake.notify_all();
  for (auto& t : pool) t.join();
  return 0;
}

Session* Session::Current() { return current; }

}  // namespace gaitopt::mpi
