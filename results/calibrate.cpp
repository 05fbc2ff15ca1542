#include "results/calibrate.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "objective/gait_encoding.hpp"
#include "objective/gait_problem.hpp"
#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "objective/thread_pool.hpp"
#include "optimizers/registry.hpp"
#include "results/run_files.hpp"
#include "sim/walk.hpp"

namespace gaitopt::results {

namespace {

using objective::InputError;
namespace fs = std::filesystem;

const std::vector<std::string> kGaitQuantities = {"distance_m", "sway_m", "min_height_m"};
const std::vector<std::string> kRobotQuantities = {"total_mass_kg", "standing_height_m"};

double Number(const nlohmann::json& j, const std::string& where) {
  if (!j.is_number() || !std::isfinite(j.get<double>()))
    throw InputError(where + " = " + j.dump() + " is invalid: expected a finite number");
  return j.get<double>();
}

TargetQuantity ParseQuantity(const std::string& name, const nlohmann::json& j,
                             const std::string& where) {
  if (!j.is_object()) {
    throw InputError(where +
                     " must be an object {\"value\" or \"min\"/\"max\", \"tolerance\"[, "
                     "\"weight\"]}, got " +
                     j.dump());
  }
  TargetQuantity q;
  q.name = name;
  for (const auto& [key, v] : j.items()) {
    const std::string w = where + "." + key;
    if (key == "value") {
      q.value = Number(v, w);
    } else if (key == "min") {
      q.min = Number(v, w);
    } else if (key == "max") {
      q.max = Number(v, w);
    } else if (key == "tolerance") {
      q.tolerance = Number(v, w);
      if (!(q.tolerance > 0)) throw InputError(w + " = " + v.dump() + " is invalid: expected > 0");
    } else if (key == "weight") {
      q.weight = Number(v, w);
      if (!(q.weight >= 0)) throw InputError(w + " = " + v.dump() + " is invalid: expected >= 0");
    } else if (key != "note") {
      throw InputError(where + ": unknown field '" + key +
                       "': expected value, min, max, tolerance, weight or note");
    }
  }
  if (!j.contains("tolerance")) throw InputError(where + " has no tolerance: expected one > 0");
  if (q.value && (q.min || q.max))
    throw InputError(where + " has both a value and bounds: expected one or the other");
  if (!q.value && !q.min && !q.max) throw InputError(where + " has no value, min or max");
  if (q.min && q.max && !(*q.min < *q.max)) {
    throw InputError(where + ": min " + objective::FormatNumber(*q.min) + " >= max " +
                     objective::FormatNumber(*q.max) + ": expected an empty-free range min < max");
  }
  return q;
}

std::vector<TargetQuantity> ParseQuantities(const nlohmann::json& j,
                                            const std::vector<std::string>& allowed,
                                            const std::string& where,
                                            const std::set<std::string>& skip) {
  std::vector<TargetQuantity> out;
  for (const auto& [key, v] : j.items()) {
    if (skip.count(key)) continue;
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where + ": unknown quantity '" + key + "': expected " + list);
    }
    out.push_back(ParseQuantity(key, v, where + "." + key));
  }
  return out;
}

bool IsRealSimKey(const std::string& key) {
  if (key.rfind("sim.", 0) != 0) return false;
  objective::GaitSettings scratch;
  return !objective::ApplySetting(scratch, key, "0.5");
}

}  // namespace

std::string TargetQuantity::TargetText() const {
  if (value) return objective::FormatNumber(*value);
  if (min && max) return objective::FormatNumber(*min) + ".." + objective::FormatNumber(*max);
  if (min) return ">= " + objective::FormatNumber(*min);
  return "<= " + objective::FormatNumber(*max);
}

double TargetQuantity::Error(double simulated) const {
  if (!std::isfinite(simulated)) return std::numeric_limits<double>::quiet_NaN();
  if (value) return (simulated - *value) / tolerance;
  if (min && simulated < *min) return (simulated - *min) / tolerance;
  if (max && simulated > *max) return (simulated - *max) / tolerance;
  return 0.0;
}

Targets ParseTargets(const nlohmann::json& j, const std::string& what,
                     const std::string& base_dir) {
  if (!j.is_object() || !j.contains("gaits") || !j["gaits"].is_array()) {
    throw InputError(what +
                     " must be a JSON object with a list \"gaits\" (and optionally "
                     "\"robot\")");
  }
  for (const auto& [key, v] : j.items()) {
    if (key != "gaits" && key != "robot" && key != "note") {
      throw InputError(what + ": unknown field '" + key + "': expected gaits, robot or note");
    }
  }
  Targets t;
  t.source = j;
  std::set<std::string> labels;
  for (size_t i = 0; i < j["gaits"].size(); ++i) {
    const auto& g = j["gaits"][i];
    const std::string where = what + ": gaits[" + std::to_string(i) + "]";
    if (!g.is_object() || !g.contains("gait") || !g["gait"].is_string()) {
      throw InputError(where +
                       " must be an object with \"gait\": \"manual\", \"paper-optimized\""
                       " or a genome file");
    }
    TargetGait gait;
    gait.label = g["gait"].get<std::string>();
    if (gait.label == "manual") {
      gait.table = objective::ManualGait();
    } else if (gait.label == "paper-optimized") {
      gait.table = objective::PaperOptimizedGait();
    } else {
      fs::path path(gait.label);
      if (path.is_relative()) path = fs::path(base_dir) / path;
      std::ifstream in(path);
      if (!in) {
        throw InputError(where + ": gait '" + gait.label +
                         "' is neither manual, paper-optimized nor a readable genome file");
      }
      nlohmann::json genome;
      try {
        genome = nlohmann::json::parse(in);
        gait.genome = genome.at("x").get<std::vector<double>>();
      } catch (const nlohmann::json::exception&) {
        throw InputError(where + ": genome file '" + path.string() +
                         "' must hold {\"x\": [65 numbers in [0, 1]]}");
      }
      if (static_cast<int>(gait.genome.size()) != objective::kGaitDimension)
        throw InputError(where + ": genome file '" + path.string() + "' has " +
                         std::to_string(gait.genome.size()) + " values: expected 65");
      for (double v : gait.genome) {
        if (!(v >= 0 && v <= 1))
          throw InputError(where + ": genome file '" + path.string() +
                           "' holds a value outside [0, 1]");
      }
    }
    if (!labels.insert(gait.label).second)
      throw InputError(where + ": gait '" + gait.label + "' is listed twice");
    gait.quantities = ParseQuantities(g, kGaitQuantities, where, {"gait", "note"});
    if (gait.quantities.empty())
      throw InputError(where + " measures nothing: expected distance_m, sway_m or min_height_m");
    t.gaits.push_back(std::move(gait));
  }
  if (t.gaits.empty()) throw InputError(what + ": \"gaits\" is empty: expected at least one gait");
  if (j.contains("robot")) {
    if (!j["robot"].is_object()) throw InputError(what + ": \"robot\" must be an object");
    t.robot = ParseQuantities(j["robot"], kRobotQuantities, what + ": robot", {"note"});
  }
  return t;
}

Targets ReadTargets(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("--targets '" + path + "' cannot be read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError("--targets '" + path + "' is not valid JSON: " + e.what());
  }
  return ParseTargets(j, "targets file " + path, fs::path(path).parent_path().string());
}

double FitParameter::At(double u) const {
  return log ? lo * std::pow(hi / lo, u) : lo + u * (hi - lo);
}

double FitParameter::Position(double value) const {
  const double u = log ? std::log(value / lo) / std::log(hi / lo) : (value - lo) / (hi - lo);
  return std::isfinite(u) ? std::min(1.0, std::max(0.0, u)) : 0.5;
}

std::string FitParameter::Text() const {
  return key + ":" + objective::FormatNumber(lo) + ":" + objective::FormatNumber(hi) +
         (log ? ":log" : "");
}

FitParameter ParseFitParameter(const std::string& text) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, ':')) parts.push_back(part);
  if (parts.size() < 3 || parts.size() > 4 || (parts.size() == 4 && parts[3] != "log")) {
    throw InputError("--fit '" + text + "' is malformed: expected KEY:lo:hi or KEY:lo:hi:log");
  }
  FitParameter p;
  p.key = parts[0];
  objective::GaitSettings scratch;
  const auto problem = objective::ApplySetting(scratch, p.key, "0.5");
  if (problem && problem->rfind("unknown setting", 0) == 0) throw InputError("--fit: " + *problem);
  if (!IsRealSimKey(p.key)) {
    throw InputError("--fit '" + text + "': '" + p.key +
                     "' cannot be fitted: expected a real-valued sim.* setting");
  }
  const auto lo = objective::ParseReal(parts[1]), hi = objective::ParseReal(parts[2]);
  if (!lo || !hi) {
    throw InputError("--fit '" + text + "': range ends must be finite numbers, got '" + parts[1] +
                     "' and '" + parts[2] + "'");
  }
  p.lo = *lo;
  p.hi = *hi;
  p.log = parts.size() == 4;
  if (!(p.lo < p.hi)) {
    throw InputError("--fit '" + text + "': the range " + parts[1] + ".." + parts[2] +
                     " is empty: expected lo < hi");
  }
  if (p.log && !(p.lo > 0)) {
    throw InputError("--fit '" + text + "': a log range needs lo > 0, got " + parts[1]);
  }
  return p;
}

CalibrationProblem::CalibrationProblem(objective::GaitSettings base, std::vector<FitParameter> fit,
                                       Targets targets)
    : base_(std::move(base)), fit_(std::move(fit)), targets_(std::move(targets)) {
  if (fit_.empty()) throw InputError("--fit: no setting to fit: expected at least one");
  std::set<std::string> keys;
  for (const auto& p : fit_) {
    if (!keys.insert(p.key).second) throw InputError("--fit: '" + p.key + "' is fitted twice");
    for (double end : {p.lo, p.hi}) {
      objective::GaitSettings s = base_;
      objective::ApplySetting(s, p.key, objective::FormatNumber(end));
      if (auto problem = s.Validate()) {
        throw InputError("--fit '" + p.Text() + "': the range end " + objective::FormatNumber(end) +
                         " is invalid: " + *problem);
      }
    }
  }
}

std::vector<std::string> CalibrationProblem::MetricNames() const {
  std::vector<std::string> names;
  bool manual = false;
  for (const auto& g : targets_.gaits) {
    manual = manual || g.label == "manual";
    for (const auto& q : g.quantities) names.push_back(g.label + "." + q.name);
  }
  for (const auto& q : targets_.robot) names.push_back("robot." + q.name);
  if (manual) {
    for (const auto& g : targets_.gaits)
      if (g.label != "manual") names.push_back(g.label + ".fitness");
  }
  return names;
}

std::vector<double> CalibrationProblem::Centre() const {
  std::vector<double> x;
  for (const auto& p : fit_) {
    double value = 0;
    for (const auto& k : objective::SettingKeys()) {
      if (k.key == p.key) value = *objective::ParseReal(k.get(base_));
    }
    x.push_back(p.Position(value));
  }
  return x;
}

objective::GaitSettings CalibrationProblem::SettingsAt(const std::vector<double>& x) const {
  objective::GaitSettings s = base_;
  for (size_t i = 0; i < fit_.size(); ++i)
    objective::ApplySetting(s, fit_[i].key, objective::FormatNumber(fit_[i].At(x.at(i))));
  return s;
}

std::vector<double> CalibrationProblem::Simulate(const std::vector<double>& x,
                                                 std::string* failure) const {
  const objective::GaitSettings s = SettingsAt(x);
  std::vector<double> out;
  failure->clear();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (auto problem = s.Validate()) *failure = "invalid settings: " + *problem;
  std::optional<sim::WalkResult> manual;
  std::vector<sim::WalkResult> walks;
  for (const auto& g : targets_.gaits) {
    sim::WalkResult w;
    if (failure->empty()) {
      const sim::Gait gait =
          g.table ? *g.table : objective::Decode(g.genome, s.encoding, s.robot.joint_limit);
      w = sim::SimulateWalk(s.robot, s.sim, gait);
      if (w.failure != sim::Failure::kNone) {
        *failure = g.label + ": " + sim::FailureName(w.failure) + ": " + w.failure_reason;
      }
    }
    const bool ok = failure->empty();
    for (const auto& q : g.quantities) {
      if (!ok) {
        out.push_back(nan);
      } else if (q.name == "distance_m") {
        out.push_back(w.distance_m);
      } else if (q.name == "sway_m") {
        out.push_back(w.sway_m);
      } else {
        out.push_back(w.min_height_m);
      }
    }
    if (g.label == "manual") manual = w;
    walks.push_back(w);
  }
  for (const auto& q : targets_.robot)
    out.push_back(q.name == "total_mass_kg" ? s.robot.TotalMass() : s.robot.StandingHeight());
  if (manual) {
    for (size_t i = 0; i < targets_.gaits.size(); ++i) {
      if (targets_.gaits[i].label == "manual") continue;
      const auto& w = walks[i];
      const double f =
          failure->empty() && manual->distance_m > 0 && manual->sway_m > 0
              ? objective::Fitness(
                    objective::DistanceFitness(w.distance_m, manual->distance_m, s.fitness),
                    objective::SwayFitness(w.sway_m, manual->sway_m, s.fitness), s.fitness)
              : nan;
      out.push_back(f);
    }
  }
  return out;
}

objective::Evaluation CalibrationProblem::Evaluate(const std::vector<double>& x) const {
  objective::Evaluation e;
  e.metrics = Simulate(x, &e.failure);
  if (!e.failure.empty()) {
    e.value = std::numeric_limits<double>::quiet_NaN();
    e.penalized = kFailedCalibrationLoss;
    e.feasible = false;
    e.infeasible_reason = "simulation failed: " + e.failure;
    return e;
  }
  double loss = 0;
  size_t m = 0;
  for (const auto& g : targets_.gaits) {
    for (const auto& q : g.quantities) {
      const double err = q.Error(e.metrics[m++]);
      loss += q.weight * err * err;
    }
  }
  for (const auto& q : targets_.robot) {
    const double err = q.Error(e.metrics[m++]);
    loss += q.weight * err * err;
  }
  e.value = loss;
  e.penalized = std::isfinite(loss) ? loss : kFailedCalibrationLoss;
  return e;
}

std::optional<std::string> CalibrateSpec::Validate() const {
  if (budget < 1) return "--budget " + std::to_string(budget) + " is invalid: expected >= 1";
  if (threads < 1 || threads > 256)
    return "--threads " + std::to_string(threads) + " is out of range: expected 1..256";
  if (fit.empty()) return "--fit: no setting to fit: expected at least one KEY:lo:hi";
  try {
    optimizers::CheckOptimizerSettings({optimizer}, optimizer_settings);
  } catch (const std::invalid_argument& e) {
    return std::string(e.what());
  }
  if (out.empty()) return "--out is empty: expected a new folder";
  return std::nullopt;
}

std::string FitCsv(const std::vector<FitRow>& rows) {
  std::string out = "gait,quantity,target,tolerance,simulated,error,weight\n";
  for (const auto& r : rows) {
    out += r.gait + "," + r.quantity + "," + r.target + "," + CsvNumber(r.tolerance) + "," +
           CsvNumber(r.simulated) + "," + CsvNumber(r.error) + "," + CsvNumber(r.weight) + "\n";
  }
  return out;
}

CalibrateOutcome RunCalibrate(const CalibrateSpec& spec) {
  if (auto problem = spec.Validate()) throw InputError(*problem);
  const auto optimizer = optimizers::MakeOptimizer(spec.optimizer, spec.optimizer_settings);
  Targets targets = ReadTargets(spec.targets_path);
  const objective::GaitSettings base = objective::GaitSettingsFrom(spec.fixed, nullptr);
  const CalibrationProblem problem(base, spec.fit, targets);

  // The calibration's identity: everything its records depend on (not the thread count).
  nlohmann::json identity = {{"targets", targets.source},
                             {"optimizer", optimizer->Name()},
                             {"options", optimizer->Options()},
                             {"seed", spec.seed},
                             {"budget", spec.budget}};
  for (const auto& p : spec.fit) identity["fit"].push_back(p.Text());
  for (const auto& k : objective::SettingKeys()) identity["base"][k.key] = k.get(base);
  const fs::path out(spec.out);
  const fs::path identity_file = out / "calibration_spec.json";
  CalibrateOutcome outcome;
  outcome.optimizer = optimizer->Name();
  std::error_code ec;
  if (fs::exists(identity_file, ec)) {
    nlohmann::json recorded;
    try {
      std::ifstream in(identity_file);
      recorded = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception&) {
    }
    if (recorded != identity) {
      throw InputError("--out '" + spec.out +
                       "' holds a different calibration: choose a new folder; existing results "
                       "are never overwritten");
    }
    if (fs::exists(out / "calibration.json", ec)) {
      std::ifstream in(out / "calibration.json");
      outcome.calibration = nlohmann::json::parse(in);
      outcome.already_complete = true;
      return outcome;
    }
    // Incomplete (interrupted): redo it in place.
    for (const char* f : {"trace.csv", "best.json", "run.json", "fit.csv", "targets.json"})
      fs::remove(out / f, ec);
  } else {
    CheckFreshOutput(spec.out);
  }
  fs::create_directories(out, ec);
  if (ec) throw std::runtime_error("cannot create '" + spec.out + "': " + ec.message());
  WriteFileAtomically(identity_file.string(), identity.dump(2) + "\n");

  objective::ThreadPool pool(spec.threads);
  TraceRecorder trace(problem);
  objective::BudgetedProblem budgeted(problem, spec.budget, &pool, &trace);
  outcome.result = optimizer->Run(budgeted, {spec.seed, std::nullopt});
  RunDescription run{
      optimizer->Name(), optimizer->Options(), "calibration", problem.Dimension(), {},
      spec.seed,         spec.budget,          spec.threads};
  for (const auto& p : spec.fit) run.objective_settings.emplace_back("fit." + p.key, p.Text());
  for (const auto& [k, v] : spec.fixed) run.objective_settings.emplace_back(k, v);
  RecordRun(spec.out, problem, run, trace, outcome.result, ContextBlock(spec.command));

  // The fit at the best point (the loss has no constraints: best = best by penalized value).
  const std::vector<double>& x = outcome.result.best_x;
  const std::vector<double>& sim = outcome.result.best.metrics;
  size_t m = 0;
  auto add_rows = [&](const std::string& gait, const std::vector<TargetQuantity>& qs) {
    for (const auto& q : qs) {
      const double s = sim.at(m++);
      outcome.rows.push_back({gait, q.name, q.TargetText(), q.tolerance, s, q.Error(s), q.weight});
    }
  };
  for (const auto& g : targets.gaits) add_rows(g.label, g.quantities);
  add_rows("robot", targets.robot);
  for (; m < sim.size(); ++m) {
    const std::string name = problem.MetricNames()[m];
    outcome.fitness.emplace_back(name.substr(0, name.rfind('.')), sim[m]);
  }
  nlohmann::json calibration = nlohmann::json::object();
  for (const auto& [k, v] : spec.fixed) calibration[k] = v;
  for (size_t i = 0; i < spec.fit.size(); ++i) {
    const double v = spec.fit[i].At(x.at(i));
    outcome.fitted.emplace_back(spec.fit[i].key, v);
    calibration[spec.fit[i].key] = v;
  }
  outcome.calibration = calibration;
  WriteFileAtomically((out / "targets.json").string(), targets.source.dump(2) + "\n");
  WriteFileAtomically((out / "fit.csv").string(), FitCsv(outcome.rows));
  WriteFileAtomically((out / "calibration.json").string(), calibration.dump(2) + "\n");
  return outcome;
}

}  // namespace gaitopt::results
