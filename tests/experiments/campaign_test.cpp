// The comparison campaign through the CLI: files, thread independence, resume, plots, bad input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using gaitopt::testing_util::FreshDir;
using gaitopt::testing_util::Outcome;
using gaitopt::testing_util::RunGaitopt;
using gaitopt::testing_util::Slurp;

const char* kFastGait = " --set sim.step_time=0.1 --set sim.settle_time=0.1";

std::string FirstLine(const std::string& path) {
  const std::string text = Slurp(path);
  return text.substr(0, text.find('\n'));
}

// Every record file of a campaign, with the timing fields that legitimately differ removed.
std::map<std::string, std::string> Records(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel == "manifest.json" || e.path().filename() == "run.json") continue;  // dates, wall time
    std::string text = Slurp(e.path().string());
    if (rel == "summary.csv") {  // drop the last column, median_wall_time_s
      std::string cleaned, line;
      std::istringstream in(text);
      while (std::getline(in, line)) cleaned += line.substr(0, line.rfind(',')) + "\n";
      text = cleaned;
    }
    files[rel] = text;
  }
  return files;
}

TEST(Campaign, SmallCampaignWritesEveryFileWithTheDocumentedColumns) {
  const std::string dir = FreshDir("files");
  const Outcome o = RunGaitopt(
      "compare --optimizers ssga,random --budget 12 --seeds 2 --threads 2 --export ioh --out " +
      dir + kFastGait);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("rank"), std::string::npos);
  for (const char* opt : {"ssga", "random"}) {
    for (const char* seed : {"1", "2"}) {
      const std::string run = dir + "/runs/" + opt + "/" + seed;
      EXPECT_EQ(
          FirstLine(run + "/trace.csv"),
          "evaluation,value,penalized,best,best_feasible,feasible,distance_m,sway_m,min_height_m");
      const auto best = nlohmann::json::parse(Slurp(run + "/best.json"));
      EXPECT_EQ(best.at("x").size(), 65u);
      EXPECT_TRUE(best.contains("gait"));
      const auto record = nlohmann::json::parse(Slurp(run + "/run.json"));
      EXPECT_EQ(record.at("evaluations"), 12);
      EXPECT_EQ(record.at("seed"), std::stoi(seed));
      EXPECT_TRUE(record.at("options").contains(std::string(opt) + "." +
                                                (opt[0] == 's' ? "pmutation" : "batch")));
    }
  }
  const auto manifest = nlohmann::json::parse(Slurp(dir + "/manifest.json"));
  for (const char* key : {"config", "context", "libraries", "start_time", "end_time", "status"})
    EXPECT_TRUE(manifest.contains(key)) << key;
  for (const char* lib : {"ode", "nlopt", "ceres", "eigen", "boost"})
    EXPECT_TRUE(manifest["libraries"].contains(lib)) << lib;
  for (const char* key :
       {"command", "gaitopt_version", "git_revision", "build_type", "compiler", "host", "date"})
    EXPECT_TRUE(manifest["context"].contains(key)) << key;
  EXPECT_EQ(manifest["status"], "complete");
  EXPECT_EQ(FirstLine(dir + "/summary.csv").substr(0, 98),
            "optimizer,runs,feasible_runs,median,iqr,q25,q75,min,max,mean,best_at_10pct,best_at_"
            "25pct,best_at_5");
  EXPECT_NE(FirstLine(dir + "/summary.csv").find("success_0.3,median_evals_0.3,ert_0.3"),
            std::string::npos);
  EXPECT_EQ(FirstLine(dir + "/stats.csv"),
            "optimizer_a,optimizer_b,n_a,n_b,median_a,median_b,u,p,exact,p_holm,significant,a12,"
            "a12_magnitude,better");
  EXPECT_TRUE(fs::exists(dir + "/ioh/ssga/IOHprofiler_f1_gait.info"));
  EXPECT_EQ(FirstLine(dir + "/ioh/ssga/data_f1_gait/IOHprofiler_f1_DIM65.dat"),
            "\"function evaluation\" \"current f(x)\" \"best-so-far f(x)\" \"current af(x)+b\" "
            "\"best af(x)+b\"");
}

// Names with a dot (pagmo.*, nlopt.*) are valid run folders: the summaries read them back.
TEST(Campaign, PagmoAndNloptOptimizersAreSummarizedAndPlotted) {
  const std::string dir = FreshDir("dotted");
  const Outcome o = RunGaitopt(
      "compare --objective sphere --dim 4 --optimizers pagmo.de,nlopt.LN_SBPLX,random "
      "--budget 40 --seeds 2 --quiet --out " +
      dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string summary = Slurp(dir + "/summary.csv");
  EXPECT_NE(summary.find("\npagmo.de,2,"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\nnlopt.LN_SBPLX,2,"), std::string::npos) << summary;
  EXPECT_EQ(RunGaitopt("plot " + dir).exit_code, 0);
}

TEST(Campaign, OneAndTwoThreadsGiveIdenticalRecords) {
  const std::string a = FreshDir("t1"), b = FreshDir("t2");
  const std::string args =
      "compare --optimizers ssga,cmaes,isres --objective rastrigin --dim 4 --budget 150 --seeds 3 "
      "--quiet";
  ASSERT_EQ(RunGaitopt(args + " --threads 1 --out " + a).exit_code, 0);
  ASSERT_EQ(RunGaitopt(args + " --threads 2 --out " + b).exit_code, 0);
  const auto ra = Records(a), rb = Records(b);
  EXPECT_EQ(ra.size(), 9u * 2 + 3);  // trace + best per run, summary, stats, manifest.json.lock
  EXPECT_EQ(ra, rb);
}

TEST(Campaign, KilledCampaignResumesToRecordsIdenticalToAnUninterruptedOne) {
  const std::string whole = FreshDir("whole"), killed = FreshDir("killed");
  const std::string args =
      std::string("compare --optimizers ssga,cmaes --budget 40 --seeds 3 --threads 2 --quiet") +
      kFastGait;
  ASSERT_EQ(RunGaitopt(args + " --out " + whole).exit_code, 0);

  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string command = "exec " + std::string(GAITOPT_BINARY) + " " + args + " --out " +
                                killed + " >/dev/null 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill -9 once the first run is recorded, while others are in progress.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  bool some_done = false;
  while (!some_done && std::chrono::steady_clock::now() < deadline) {
    if (fs::exists(killed + "/runs")) {
      for (const auto& e : fs::recursive_directory_iterator(killed + "/runs"))
        if (e.path().filename() == "run.json") some_done = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(some_done);
  EXPECT_FALSE(fs::exists(killed + "/summary.csv"));  // killed before the end
  // What a kill in the middle of a write leaves (Linux pids are below 4194304: a dead one).
  fs::create_directories(killed + "/runs/ssga/3");
  std::ofstream(killed + "/runs/ssga/3/trace.csv.tmp.4194305") << "evaluation,val";

  const Outcome resumed = RunGaitopt(args + " --out " + killed);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  const auto manifest = nlohmann::json::parse(Slurp(killed + "/manifest.json"));
  EXPECT_EQ(manifest["sessions"].size(), 2u);
  const auto rw = Records(whole), rk = Records(killed);
  for (const auto& [name, text] : rk)  // the killed session's temporary files are removed
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
  EXPECT_EQ(rw, rk);
}

void ExpectRefused(const std::string& args, const std::string& mentions) {
  const Outcome o = RunGaitopt(args);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find(mentions), std::string::npos) << o.err;
}

TEST(Campaign, PlotWritesTheThreePngs) {
  const std::string dir = FreshDir("plot");
  ASSERT_EQ(RunGaitopt("compare --optimizers ssga,cmaes --budget 10 --seeds 2 --quiet --out " +
                       dir + kFastGait)
                .exit_code,
            0);
  const Outcome o = RunGaitopt("plot " + dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* png : {"convergence.png", "final.png", "ecdf.png"}) {
    ASSERT_TRUE(fs::exists(dir + "/" + png)) << png;
    EXPECT_GT(fs::file_size(dir + "/" + png), 10000u) << png;
    EXPECT_EQ(Slurp(dir + "/" + png).substr(1, 3), "PNG");
  }
  // --optimizers draws a subset; a name without runs is refused, nothing redrawn.
  const std::string all = Slurp(dir + "/final.png");
  const Outcome bad = RunGaitopt("plot " + dir + " --optimizers cmaes,xnes");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--optimizers item 'xnes' has no finished runs in " + dir +
                         ": expected some of ssga, cmaes"),
            std::string::npos)
      << bad.err;
  EXPECT_EQ(Slurp(dir + "/final.png"), all);
  ExpectRefused("plot " + dir + " --optimizers cmaes,cmaes", "--optimizers lists 'cmaes' twice");
  const Outcome some = RunGaitopt("plot " + dir + " --optimizers cmaes");
  ASSERT_EQ(some.exit_code, 0) << some.err;
  EXPECT_NE(some.out.find("drawn: cmaes (1 of its 2 optimizers)"), std::string::npos) << some.out;
  EXPECT_NE(Slurp(dir + "/final.png"), all);
}

TEST(Campaign, BadInputIsRefusedWithExit2AndNothingWritten) {
  const std::string dir = FreshDir("bad");
  const std::string base =
      "compare --objective sphere --dim 2 --budget 20 --seeds 1 --quiet --out " + dir;
  ExpectRefused(base + " --optimizers ssga,nope",
                "unknown optimizer 'nope': expected one of ssga, cmaes");
  ExpectRefused("compare --budget 0 --out " + dir, "--budget 0");
  ExpectRefused("compare --seeds 0 --out " + dir, "--seeds 0");
  ExpectRefused(base + " --optimizers ssga --set cmaes.sigma0=0.1",
                "names no optimizer of this run");
  EXPECT_FALSE(fs::exists(dir));  // nothing written by any of these
  ExpectRefused("compare --objective sphere --quiet --out /proc/gaitopt_cannot_write", "cannot");

  // A finished campaign in DIR, then another configuration: refused, the old one untouched.
  ASSERT_EQ(RunGaitopt(base + " --optimizers random").exit_code, 0);
  const std::string before = Slurp(dir + "/manifest.json");
  ExpectRefused(base + " --optimizers random --set random.batch=3", "different configuration");
  EXPECT_EQ(Slurp(dir + "/manifest.json"), before);
  // --fresh starts afresh next to it instead.
  const Outcome fresh = RunGaitopt(base + " --optimizers random --set random.batch=3 --fresh");
  EXPECT_EQ(fresh.exit_code, 0) << fresh.err;
  EXPECT_TRUE(fs::exists(dir + ".1/manifest.json"));
  EXPECT_EQ(Slurp(dir + "/manifest.json"), before);
  fs::remove_all(dir + ".1");
}

TEST(Campaign, ResumeOfAFailedCampaignSaysWithWhatItFailed) {
  const std::string dir = FreshDir("failed");
  const std::string args =
      "compare --optimizers random --objective sphere --dim 2 --budget 20 --seeds 1 --out " + dir;
  ASSERT_EQ(RunGaitopt(args + " --quiet").exit_code, 0);
  // As a session that failed leaves it (tests/results/records_test.cpp makes one fail for real).
  auto manifest = nlohmann::json::parse(Slurp(dir + "/manifest.json"));
  manifest["status"] = "failed";
  manifest["error"] = "cannot write 'x': No space left on device";
  std::ofstream(dir + "/manifest.json") << manifest.dump(2);
  for (const char* quiet : {" --quiet", ""}) {
    const Outcome again = RunGaitopt(args + quiet);
    EXPECT_EQ(again.exit_code, 0) << again.err;
    const bool first = std::string(quiet).empty() == false;
    EXPECT_EQ(again.err.find("previous run of this campaign failed with: cannot write 'x': No "
                             "space left on device") != std::string::npos,
              first)
        << again.err;
  }
  EXPECT_EQ(nlohmann::json::parse(Slurp(dir + "/manifest.json"))["status"], "complete");
}

TEST(Campaign, SameCommandAgainSkipsFinishedRuns) {
  const std::string dir = FreshDir("again");
  const std::string args =
      "compare --optimizers random --objective sphere --dim 2 --budget 20 --seeds 2 --out " + dir;
  ASSERT_EQ(RunGaitopt(args + " --quiet").exit_code, 0);
  const std::string trace = Slurp(dir + "/runs/random/1/trace.csv");
  const Outcome again = RunGaitopt(args);
  EXPECT_EQ(again.exit_code, 0);
  EXPECT_NE(again.err.find("(2 resumed)"), std::string::npos) << again.err;
  EXPECT_EQ(Slurp(dir + "/runs/random/1/trace.csv"), trace);
}

}  // namespace

namespace {

TEST(Campaign, ExtendAddsOptimizersKeepingTheRunsAsIfRunWhole) {
  const std::string dir = FreshDir("extend"), whole = FreshDir("extend_whole");
  const std::string base = " --objective sphere --dim 3 --budget 30 --seeds 2 --quiet --out ";
  ASSERT_EQ(RunGaitopt("compare --optimizers random --export ioh" + base + dir).exit_code, 0);
  const std::string manifest = Slurp(dir + "/manifest.json");
  const std::string trace = Slurp(dir + "/runs/random/2/trace.csv");

  // More optimizers without --extend: refused, naming them and the way to add them.
  ExpectRefused("compare --optimizers random,cmaes,xnes" + base + dir, "without cmaes, xnes");
  ExpectRefused("compare --optimizers random,cmaes,xnes" + base + dir, "--extend");
  EXPECT_EQ(Slurp(dir + "/manifest.json"), manifest);
  // --extend adds optimizers only: another budget, a recorded optimizer's options changed or
  // an optimizer left out are the usual "different configuration".
  for (const std::string& other :
       {std::string("compare --optimizers random,cmaes --budget 31 --objective sphere --dim 3 "
                    "--seeds 2 --quiet --out "),
        "compare --optimizers random,cmaes --set random.batch=3" + base,
        "compare --optimizers cmaes" + base}) {
    ExpectRefused(other + dir + " --extend", "different configuration");
  }
  ExpectRefused("compare --optimizers random,cmaes --fresh --extend" + base + dir,
                "--fresh and --extend exclude each other");
  EXPECT_EQ(Slurp(dir + "/manifest.json"), manifest);
  EXPECT_FALSE(fs::exists(dir + ".1"));

  const Outcome extended =
      RunGaitopt("compare --optimizers random,cmaes,xnes --extend" + base + dir);
  ASSERT_EQ(extended.exit_code, 0) << extended.err;
  EXPECT_EQ(Slurp(dir + "/runs/random/2/trace.csv"), trace);  // kept, not rerun
  const auto m = nlohmann::json::parse(Slurp(dir + "/manifest.json"));
  EXPECT_EQ(m["config"]["optimizers"], nlohmann::json({"random", "cmaes", "xnes"}));
  EXPECT_EQ(m["sessions"].size(), 2u);
  EXPECT_EQ(m["sessions"][1]["extended_with"], nlohmann::json({"cmaes", "xnes"}));
  EXPECT_EQ(m["status"], "complete");
  // The IOH export made by the first session now holds the added optimizers too.
  EXPECT_TRUE(fs::exists(dir + "/ioh/xnes/IOHprofiler_f1_sphere.info")) << extended.err;

  // The extended campaign holds what the whole campaign run at once holds, bit for bit.
  ASSERT_EQ(
      RunGaitopt("compare --optimizers random,cmaes,xnes --export ioh" + base + whole).exit_code,
      0);
  EXPECT_EQ(Records(dir), Records(whole));
  // Now it is that campaign: the same command resumes it, with or without --extend.
  for (const char* flag : {"", " --extend"}) {
    const Outcome again = RunGaitopt("compare --optimizers random,cmaes,xnes" + base + dir + flag);
    EXPECT_EQ(again.exit_code, 0) << again.err;
  }
  EXPECT_EQ(Records(dir), Records(whole));
}

}  // namespace

namespace {

TEST(Campaign, SummarizeControlWritesTheControlsTestsAndRefusesAnUnknownOne) {
  const std::string dir = FreshDir("control");
  ASSERT_EQ(RunGaitopt("compare --optimizers random,cmaes,xnes --objective sphere --dim 3 "
                       "--budget 40 --seeds 3 --quiet --out " +
                       dir)
                .exit_code,
            0);
  const std::string summary = Slurp(dir + "/summary.csv");
  const Outcome bad = RunGaitopt("summarize " + dir + " --control nope");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("control 'nope' has no runs in this campaign: expected one of random, "
                         "cmaes, xnes"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/stats_vs_nope.csv"));
  const Outcome o = RunGaitopt("summarize " + dir + " --control cmaes");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.out.find("cmaes (median "), std::string::npos) << o.out;
  EXPECT_NE(o.out.find("Holm over 2 pairs"), std::string::npos) << o.out;
  const std::string csv = Slurp(dir + "/stats_vs_cmaes.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), FirstLine(dir + "/stats.csv"));
  EXPECT_NE(csv.find("\ncmaes,random,3,3,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\ncmaes,xnes,3,3,"), std::string::npos) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3);
  EXPECT_EQ(Slurp(dir + "/summary.csv"), summary);  // the same records, the same summary
  ExpectRefused("summarize " + dir + " --control ''", "control is empty");
  // The control is recorded: extending the campaign rewrites its file with the new optimizer.
  ASSERT_EQ(RunGaitopt("compare --optimizers random,cmaes,xnes,snes --extend --objective sphere "
                       "--dim 3 --budget 40 --seeds 3 --quiet --out " +
                       dir)
                .exit_code,
            0);
  EXPECT_EQ(nlohmann::json::parse(Slurp(dir + "/manifest.json"))["controls"],
            nlohmann::json({"cmaes"}));
  const std::string extended = Slurp(dir + "/stats_vs_cmaes.csv");
  EXPECT_NE(extended.find("\ncmaes,snes,3,3,"), std::string::npos) << extended;
  EXPECT_EQ(std::count(extended.begin(), extended.end(), '\n'), 4);
}

}  // namespace
