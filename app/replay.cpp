// gaitopt replay: one gait simulated and recorded in full, for pictures of the walk.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app/cli.hpp"
#include "app/commands.hpp"
#include "app/run_setup.hpp"
#include "objective/gait_problem.hpp"
#include "objective/parse.hpp"
#include "results/run_files.hpp"

namespace gaitopt::app {

namespace fs = std::filesystem;

namespace {

std::string Csv(double v) { return results::CsvNumber(v); }

}  // namespace

int RunReplay(int argc, char** argv) {
  po::options_description options("gaitopt replay options");
  AddGenomeChoice(options);
  options.add_options()("out", po::value<std::string>()->required(),
                        "DIR: new folder for trajectory.csv, steps.csv, replay.json")(
      "every", po::value<int>()->default_value(1), "N: record every N-th physics step (>= 1)");
  AddSettingOptions(options);
  po::variables_map vm;
  if (!ParseCommandLine(argc, argv, options,
                        "Usage: gaitopt replay (--manual | --paper-optimized | --genome FILE | "
                        "--run DIR) --out DIR",
                        &vm, nullptr, SettingsHelp())) {
    return 0;
  }
  const objective::GaitSettings settings = GaitSettingsFrom(CollectSettings(vm), nullptr);
  std::string source;
  const std::vector<double> x = ChooseGenome(vm, settings, &source);
  const int every = vm["every"].as<int>();
  if (every < 1)
    throw UsageError("--every " + std::to_string(every) + " is invalid: expected >= 1");
  const std::string out = vm["out"].as<std::string>();
  CheckFreshOutput(out);
  const objective::GaitProblem problem = MakeGaitProblem(settings);

  const sim::Gait gait = problem.Decode(x);
  std::vector<sim::TrajectorySample> samples;
  const sim::WalkResult walk =
      sim::SimulateWalk(settings.robot, settings.sim, gait, {&samples, every});
  const objective::Evaluation e = problem.Evaluate(x);

  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) throw UsageError("cannot create --out '" + out + "': " + ec.message());
  std::ostringstream traj;
  traj << "time_s,step";
  for (const char* body : sim::BodyNames())
    for (const char* c : {"x", "y", "z", "qw", "qx", "qy", "qz"}) traj << "," << body << "." << c;
  for (int l = 1; l <= sim::kLegs; ++l) traj << ",foot" << l << ".contact";
  for (int j = 1; j <= sim::kJoints; ++j) traj << ",joint" << j << ".target,joint" << j << ".angle";
  traj << "\n";
  for (const auto& s : samples) {
    traj << Csv(s.time_s) << "," << s.step + 1;  // steps 1..16 (0 while settling)
    for (const auto& b : s.bodies)
      for (double v : b) traj << "," << Csv(v);
    for (bool c : s.foot_contact) traj << "," << (c ? 1 : 0);
    for (int j = 0; j < sim::kJoints; ++j)
      traj << "," << Csv(s.target[j]) << "," << Csv(s.angle[j]);
    traj << "\n";
  }
  std::ostringstream steps;
  steps << "step,lateral_range_m,min_height_m,foot1_contact_fraction,foot2_contact_fraction,foot3_"
           "contact_fraction\n";
  const double per_step = settings.sim.PhysicsStepsPerGaitStep();
  for (size_t i = 0; i < walk.steps.size(); ++i) {
    const auto& m = walk.steps[i];
    steps << i + 1 << "," << Csv(m.lateral_range_m) << "," << Csv(m.min_height_m);
    for (int c : m.foot_contact_steps) steps << "," << Csv(c / per_step);
    steps << "\n";
  }
  nlohmann::json body_geometry = {{"body_circumradius", settings.robot.body_circumradius},
                                  {"foot_radius", settings.robot.foot_radius}};
  nlohmann::json summary = {{"source", source},
                            {"x", x},
                            {"fitness", results::JsonNumber(e.value)},
                            {"feasible", e.feasible},
                            {"distance_m", walk.distance_m},
                            {"sway_m", walk.sway_m},
                            {"min_height_m", walk.min_height_m},
                            {"max_tilt_rad", walk.max_tilt_rad},
                            {"flipped", walk.flipped},
                            {"failure", sim::FailureName(walk.failure)},
                            {"start_position", walk.start_position},
                            {"end_position", walk.end_position},
                            {"step_time_s", settings.sim.step_time},
                            {"settle_time_s", settings.sim.settle_time},
                            {"geometry", body_geometry},
                            {"gait", results::GaitJson(gait)},
                            {"context", results::ContextBlock({"gaitopt", "replay"})}};
  results::WriteFileAtomically(out + "/trajectory.csv", traj.str());
  results::WriteFileAtomically(out + "/steps.csv", steps.str());
  results::WriteFileAtomically(out + "/replay.json", summary.dump(2) + "\n");
  std::cout << source << ": distance " << walk.distance_m << " m, sway " << walk.sway_m
            << " m, min height " << walk.min_height_m << " m, fitness " << e.value << "\nwrote "
            << out << "/{trajectory.csv,steps.csv,replay.json} (" << samples.size()
            << " samples)\n";
  return 0;
}

}  // namespace gaitopt::app
