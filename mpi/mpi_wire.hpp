// The wire format of the MPI pool: what rank 0 and the workers send each other, as bytes. Pure
// C++ (no MPI), so that it is tested alone; a damaged message is refused, never half-read.
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "objective/objective_factory.hpp"
#include "objective/problem.hpp"

namespace gaitopt::mpi {

// Message tags. Rank 0 -> worker: start, problem, forget, task, stop; worker -> rank 0:
// result, error.
enum Tag : int { kStart = 1, kProblem, kForget, kTask, kStop, kResult, kError };

// FNV-1a over n bytes, continuing from h (the hash of the binary and of the options).
std::uint64_t Fnv1a(const char* data, std::size_t n, std::uint64_t h = 1469598103934665603ull);

// A byte buffer written and read in order (native byte order: every rank runs the same binary).
// Reading past the end throws std::runtime_error.
class Buffer {
 public:
  Buffer() = default;
  explicit Buffer(std::vector<char> bytes) : bytes_(std::move(bytes)) {}
  template <typename T>
  void Put(const T& v) {
    const std::size_t at = bytes_.size();
    bytes_.resize(at + sizeof(T));
    std::memcpy(bytes_.data() + at, &v, sizeof(T));
  }
  void PutDoubles(const std::vector<double>& v);
  void PutString(const std::string& s);
  template <typename T>
  T Get() {
    T v;
    Need(sizeof(T));
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::vector<double> GetDoubles();
  std::string GetString();
  // Throws std::runtime_error when bytes are left over (a message longer than its content).
  void ExpectEnd() const;
  const std::vector<char>& Bytes() const { return bytes_; }

 private:
  void Need(std::size_t n) const;
  std::vector<char> bytes_;
  std::size_t at_ = 0;
};

// kStart: the threads every worker rank runs.
Buffer EncodeStart(std::int32_t threads);
std::int32_t DecodeStart(std::vector<char> bytes);

// kProblem: a problem's id and what it is rebuilt from (the objective's name, the dimension of a
// test function, every setting as text and, for a calibration, what it fits and measures).
struct ProblemMessage {
  std::int32_t id = 0;
  std::string name;
  int dimension = 0;
  objective::Settings settings;
  // objective::CalibrationJson of a calibration, as text; empty otherwise.
  std::string calibration;
};
Buffer EncodeProblem(std::int32_t id, const objective::ObjectiveSpec& spec);
// Throws on a damaged message (bytes or JSON).
ProblemMessage DecodeProblem(std::vector<char> bytes);

// Builds the problems a worker evaluates (the objective factory's). The nominal robot's manual
// walk, which normalizes every gait problem, is simulated once per nominal settings and reused
// for every robot instance of them (a transfer declares one problem per held-out robot).
class ProblemBuilder {
 public:
  ProblemBuilder();
  ~ProblemBuilder();
  // Throws objective::InputError when the message describes no valid objective.
  std::unique_ptr<objective::Problem> Build(const ProblemMessage& message);

 private:
  struct ManualWalks;
  std::unique_ptr<ManualWalks> manual_walks_;
};

// kForget: the id of a problem every point of which has been answered.
Buffer EncodeForget(std::int32_t id);
std::int32_t DecodeForget(std::vector<char> bytes);

// kTask: one point of a declared problem, with the key its answer carries back.
struct TaskMessage {
  std::uint64_t key = 0;
  std::int32_t problem = 0;
  std::vector<double> x;
};
Buffer EncodeTask(const TaskMessage& task);
TaskMessage DecodeTask(std::vector<char> bytes);

// kResult / kError: the answer to the task with `key`: its evaluation, or the error message.
struct Answer {
  std::uint64_t key = 0;
  bool ok = true;
  objective::Evaluation evaluation;
  std::string error;
};
Buffer EncodeResult(std::uint64_t key, const objective::Evaluation& e);
Buffer EncodeError(std::uint64_t key, const std::string& message);
// Decodes a kResult or kError message; throws std::runtime_error for another tag or damage.
Answer DecodeAnswer(int tag, std::vector<char> bytes);

}  // namespace gaitopt::mpi
