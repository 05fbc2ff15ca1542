// The wire format of the MPI pool (see mpi_wire.hpp).
#include "mpi/mpi_wire.hpp"

#include <algorithm>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "objective/input_error.hpp"
#include "objective/registry.hpp"

namespace gaitopt::mpi {

std::uint64_t Fnv1a(const char* data, std::size_t n, std::uint64_t h) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

void Buffer::PutDoubles(const std::vector<double>& v) {
  Put<std::uint64_t>(v.size());
  if (v.empty()) return;
  const char* p = reinterpret_cast<const char*>(v.data());
  bytes_.insert(bytes_.end(), p, p + v.size() * sizeof(double));
}

void Buffer::PutString(const std::string& s) {
  Put<std::uint64_t>(s.size());
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

std::vector<double> Buffer::GetDoubles() {
  const auto n = Get<std::uint64_t>();
  if (n > (bytes_.size() - at_) / sizeof(double)) Need(bytes_.size() - at_ + 1);
  std::vector<double> v(n);
  if (n)
    std::copy(bytes_.data() + at_, bytes_.data() + at_ + n * sizeof(double),
              reinterpret_cast<char*>(v.data()));
  at_ += n * sizeof(double);
  return v;
}

std::string Buffer::GetString() {
  const auto n = Get<std::uint64_t>();
  if (n > bytes_.size() - at_) Need(bytes_.size() - at_ + 1);
  std::string s(bytes_.data() + at_, n);
  at_ += n;
  return s;
}

void Buffer::ExpectEnd() const {
  if (at_ != bytes_.size()) {
    throw std::runtime_error("MPI message longer than expected: " +
                             std::to_string(bytes_.size() - at_) + " bytes left over");
  }
}

void Buffer::Need(std::size_t n) const {
  if (n > bytes_.size() - at_) throw std::runtime_error("MPI message shorter than expected");
}

namespace {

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
  const auto feasible = b.Get<std::uint8_t>();
  if (feasible > 1) throw std::runtime_error("MPI message with a feasible flag other than 0 or 1");
  e.feasible = feasible != 0;
  e.constraints = b.GetDoubles();
  e.metrics = b.GetDoubles();
  e.failure = b.GetString();
  e.infeasible_reason = b.GetString();
  return e;
}

std::int32_t DecodeId(std::vector<char> bytes) {
  Buffer b(std::move(bytes));
  const auto id = b.Get<std::int32_t>();
  b.ExpectEnd();
  return id;
}

Buffer EncodeId(std::int32_t id) {
  Buffer b;
  b.Put<std::int32_t>(id);
  return b;
}

}  // namespace

Buffer EncodeStart(std::int32_t threads) { return EncodeId(threads); }
std::int32_t DecodeStart(std::vector<char> bytes) { return DecodeId(std::move(bytes)); }
Buffer EncodeForget(std::int32_t id) { return EncodeId(id); }
std::int32_t DecodeForget(std::vector<char> bytes) { return DecodeId(std::move(bytes)); }

Buffer EncodeProblem(std::int32_t id, const objective::ObjectiveSpec& spec) {
  nlohmann::json settings = nlohmann::json::array();
  for (const auto& [k, v] : spec.settings_text) settings.push_back({k, v});
  nlohmann::json j = {{"name", spec.name}, {"dimension", spec.dimension}, {"settings", settings}};
  if (spec.calibration)
    j["calibration"] = objective::CalibrationJson(spec.calibration->fit, spec.calibration->targets);
  Buffer b;
  b.Put<std::int32_t>(id);
  b.PutString(j.dump());
  return b;
}

ProblemMessage DecodeProblem(std::vector<char> bytes) {
  Buffer b(std::move(bytes));
  ProblemMessage m;
  m.id = b.Get<std::int32_t>();
  const std::string text = b.GetString();
  b.ExpectEnd();
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    m.name = j.at("name").get<std::string>();
    m.dimension = j.at("dimension").get<int>();
    for (const auto& kv : j.at("settings"))
      m.settings.emplace_back(kv.at(0).get<std::string>(), kv.at(1).get<std::string>());
    if (j.contains("calibration")) m.calibration = j["calibration"].dump();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("MPI problem message is damaged: ") + e.what());
  }
  return m;
}

struct ProblemBuilder::ManualWalks {
  // The nominal settings as text -> their manual walk.
  std::map<objective::Settings, sim::WalkResult> walks;
};

ProblemBuilder::ProblemBuilder() : manual_walks_(std::make_unique<ManualWalks>()) {}
ProblemBuilder::~ProblemBuilder() = default;

std::unique_ptr<objective::Problem> ProblemBuilder::Build(const ProblemMessage& message) {
  const objective::ObjectiveEntry* entry = objective::FindObjective(message.name);
  if (entry && !entry->listed) {  // calibration: its fit and targets travel as JSON
    objective::ObjectiveSpec spec;
    spec.name = message.name;
    spec.dimension = message.dimension;
    spec.gait = objective::GaitSettingsFrom(message.settings, nullptr);
    nlohmann::json calibration;
    try {
      calibration = nlohmann::json::parse(message.calibration);
    } catch (const nlohmann::json::exception& e) {
      throw objective::InputError(std::string("calibration description is damaged: ") + e.what());
    }
    auto [fit, targets] = objective::CalibrationFromJson(calibration);
    spec.calibration = objective::CalibrationObjective{std::move(fit), std::move(targets)};
    return objective::MakeProblem(spec);
  }
  std::optional<int> dimension;
  if (!entry || entry->dimension == 0) dimension = message.dimension;
  objective::Settings rest;
  const objective::ObjectiveSpec spec =
      objective::ResolveObjective(message.name, dimension, message.settings, &rest);
  // One robot of the single-objective gait: its nominal manual walk is cached across problems.
  if (!entry || !entry->instances || entry->objectives != 1 ||
      spec.gait.suite.robust != objective::RobustMode::kNone)
    return objective::MakeProblem(spec);
  objective::GaitSettings nominal = spec.gait;
  nominal.suite.instance = 0;
  const objective::Settings key = objective::RecordedSettings(nominal);
  const auto found = manual_walks_->walks.find(key);
  if (found != manual_walks_->walks.end()) {
    try {
      return std::make_unique<objective::GaitProblem>(spec.gait, found->second);
    } catch (const std::invalid_argument& e) {
      throw objective::InputError(e.what());
    }
  }
  auto problem = objective::MakeGaitObjective(spec.gait);
  manual_walks_->walks.emplace(key, problem->ManualWalk());
  return problem;
}

Buffer EncodeTask(const TaskMessage& task) {
  Buffer b;
  b.Put<std::uint64_t>(task.key);
  b.Put<std::int32_t>(task.problem);
  b.PutDoubles(task.x);
  return b;
}

TaskMessage DecodeTask(std::vector<char> bytes) {
  Buffer b(std::move(bytes));
  TaskMessage t;
  t.key = b.Get<std::uint64_t>();
  t.problem = b.Get<std::int32_t>();
  t.x = b.GetDoubles();
  b.ExpectEnd();
  return t;
}

Buffer EncodeResult(std::uint64_t key, const objective::Evaluation& e) {
  Buffer b;
  b.Put(key);
  PutEvaluation(b, e);
  return b;
}

Buffer EncodeError(std::uint64_t key, const std::string& message) {
  Buffer b;
  b.Put(key);
  b.PutString(message);
  return b;
}

Answer DecodeAnswer(int tag, std::vector<char> bytes) {
  if (tag != kResult && tag != kError)
    throw std::runtime_error("unexpected MPI message tag " + std::to_string(tag));
  Buffer b(std::move(bytes));
  Answer a;
  a.key = b.Get<std::uint64_t>();
  a.ok = tag == kResult;
  if (a.ok) {
    a.evaluation = GetEvaluation(b);
  } else {
    a.error = b.GetString();
  }
  b.ExpectEnd();
  return a;
}

}  // namespace gaitopt::mpi
