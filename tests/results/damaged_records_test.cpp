// Damaged campaign records: resume redoes the damaged run and says so, plot and the summaries
// refuse with the file named; a full disk fails cleanly and the same command finishes later.
#include <gtest/gtest.h>
#include <sys/mount.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli_util.hpp"

namespace {

namespace fs = std::filesystem;
using gaitopt::testing_util::FreshDir;
using gaitopt::testing_util::Outcome;
using gaitopt::testing_util::RunGaitopt;
using gaitopt::testing_util::Slurp;

const std::string kArgs =
    "compare --optimizers random,cmaes --objective sphere --dim 3 --budget 30 --seeds 2 "
    "--threads 2 --quiet --out ";

// Every record of a campaign except the damaged/ folder, with what legitimately differs between
// sessions removed: manifest.json (dates, sessions), and run.json's timing and context.
std::map<std::string, std::string> Records(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), dir).string();
    if (rel == "manifest.json" || rel.rfind("damaged/", 0) == 0) continue;
    std::string text = Slurp(e.path().string());
    if (e.path().filename() == "run.json") {
      auto j = nlohmann::json::parse(text);
      // Timing, context, and the threads the run was given (a resumed session with fewer runs
      // left gives each more): none of them changes the results.
      for (const char* key : {"wall_time_s", "evaluation_time_s", "context", "threads"})
        j.erase(key);
      text = j.dump();
    }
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

// Same files with the same contents; names only the files that differ.
void ExpectSameRecords(const std::map<std::string, std::string>& got,
                       const std::map<std::string, std::string>& want) {
  for (const auto& [name, text] : want) {
    const auto it = got.find(name);
    if (it == got.end()) {
      ADD_FAILURE() << name << " is missing";
    } else {
      EXPECT_TRUE(it->second == text) << name << " differs";
    }
  }
  for (const auto& [name, text] : got) EXPECT_TRUE(want.count(name)) << name << " is extra";
}

// A finished campaign in a fresh folder and its records.
std::string FinishedCampaign(const std::string& name, std::map<std::string, std::string>* records) {
  const std::string dir = FreshDir(name);
  const Outcome o = RunGaitopt(kArgs + dir);
  EXPECT_EQ(o.exit_code, 0) << o.err;
  *records = Records(dir);
  return dir;
}

void Write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
}

// Plot and the summaries refuse the damaged folder naming `file`; then the same compare command
// redoes the damaged run, says so, keeps the damaged files, and ends with the original records.
void ExpectRedoneAfterRefusal(const std::string& dir,
                              const std::map<std::string, std::string>& original,
                              const std::string& file) {
  const Outcome plot = RunGaitopt("plot " + dir);
  EXPECT_EQ(plot.exit_code, 2) << plot.err;
  EXPECT_NE(plot.err.find(file), std::string::npos) << plot.err;
  EXPECT_EQ(plot.err.find("internal error"), std::string::npos) << plot.err;

  const Outcome resumed = RunGaitopt(kArgs + dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("redone: cmaes seed 2: "), std::string::npos) << resumed.err;
  EXPECT_NE(resumed.err.find(file), std::string::npos) << resumed.err;
  EXPECT_TRUE(fs::exists(dir + "/damaged/cmaes/2/run.json") ||
              fs::exists(dir + "/damaged/cmaes/2/trace.csv"));
  const auto manifest = nlohmann::json::parse(Slurp(dir + "/manifest.json"));
  EXPECT_EQ(manifest["sessions"].back()["runs_executed"], 1);
  EXPECT_EQ(manifest["sessions"].back()["runs_redone"].size(), 1u);
  ExpectSameRecords(Records(dir), original);
}

TEST(DamagedRecords, TraceTruncatedMidLineIsRefusedByPlotAndRedoneOnResume) {
  std::map<std::string, std::string> original;
  const std::string dir = FinishedCampaign("trunc", &original);
  const std::string trace = dir + "/runs/cmaes/2/trace.csv";
  const std::string text = Slurp(trace);
  Write(trace, text.substr(0, text.size() / 2 + 3));  // cut inside a row
  ASSERT_NE(Slurp(trace).back(), '\n');
  ExpectRedoneAfterRefusal(dir, original, "trace.csv");
}

TEST(DamagedRecords, TraceMissingWholeRowsIsRefusedByPlotAndRedoneOnResume) {
  std::map<std::string, std::string> original;
  const std::string dir = FinishedCampaign("rows", &original);
  const std::string trace = dir + "/runs/cmaes/2/trace.csv";
  const std::string text = Slurp(trace);
  Write(trace, text.substr(0, text.rfind('\n', text.size() - 2) + 1));  // last row gone
  ExpectRedoneAfterRefusal(dir, original, "trace.csv");
}

TEST(DamagedRecords, EmptyRunJsonIsRefusedByPlotAndRedoneOnResume) {
  std::map<std::string, std::string> original;
  const std::string dir = FinishedCampaign("empty", &original);
  Write(dir + "/runs/cmaes/2/run.json", "");
  ExpectRedoneAfterRefusal(dir, original, "run.json");
}

TEST(DamagedRecords, InvalidRunJsonIsRefusedByPlotAndRedoneOnResume) {
  std::map<std::string, std::string> original;
  const std::string dir = FinishedCampaign("invalid", &original);
  const std::string run = dir + "/runs/cmaes/2/run.json";
  Write(run, Slurp(run).substr(0, 40));  // half-written JSON
  ExpectRedoneAfterRefusal(dir, original, "run.json");
}

TEST(DamagedRecords, RunJsonWithWrongFieldTypesIsRefusedByPlotAndRedoneOnResume) {
  std::map<std::string, std::string> original;
  const std::string dir = FinishedCampaign("types", &original);
  const std::string run = dir + "/runs/cmaes/2/run.json";
  auto j = nlohmann::json::parse(Slurp(run));
  j["evaluations"] = "thirty";
  Write(run, j.dump());
  ExpectRedoneAfterRefusal(dir, original, "run.json");
}

TEST(DamagedRecords, MissingBestJsonIsRefusedByPlotAndRedoneOnResume) {
  std::map<std::string, std::string> original;
  const std::string dir = FinishedCampaign("best", &original);
  fs::remove(dir + "/runs/cmaes/2/best.json");
  ExpectRedoneAfterRefusal(dir, original, "best.json");
}

TEST(DamagedRecords, SummariesNeverUseAHalfWrittenRun) {
  // A run folder without run.json (interrupted) is not a record: the summary counts 2 runs of
  // cmaes after resume, never a third from stray files.
  std::map<std::string, std::string> original;
  const std::string dir = FinishedCampaign("stray", &original);
  fs::create_directories(dir + "/runs/cmaes/7");
  Write(dir + "/runs/cmaes/7/trace.csv", "evaluation,value\n1,0");
  fs::create_directories(dir + "/runs/cmaes/2.old");
  fs::copy(dir + "/runs/cmaes/2", dir + "/runs/cmaes/2.old", fs::copy_options::recursive);
  const Outcome o = RunGaitopt(kArgs + dir);
  ASSERT_EQ(o.exit_code, 0) << o.err;
  auto now = Records(dir);
  now.erase("runs/cmaes/7/trace.csv");
  for (auto it = now.begin(); it != now.end();)
    it = it->first.rfind("runs/cmaes/2.old/", 0) == 0 ? now.erase(it) : std::next(it);
  ExpectSameRecords(now, original);
}

TEST(DamagedRecords, ManifestThatIsNotJsonIsRefusedNamingIt) {
  std::map<std::string, std::string> original;
  const std::string dir = FinishedCampaign("manifest_json", &original);
  Write(dir + "/manifest.json", "{\"config\": {");
  for (const std::string& command : {kArgs + dir, "plot " + dir}) {
    const Outcome o = RunGaitopt(command);
    EXPECT_EQ(o.exit_code, 2) << command << "\n" << o.err;
    EXPECT_NE(o.err.find("manifest.json"), std::string::npos) << o.err;
  }
  ExpectSameRecords(Records(dir), original);  // nothing touched
}

TEST(DamagedRecords, ManifestWithAnEditedBudgetIsRefusedNamingIt) {
  std::map<std::string, std::string> original;
  const std::string dir = FinishedCampaign("manifest_budget", &original);
  auto manifest = nlohmann::json::parse(Slurp(dir + "/manifest.json"));
  manifest["config"]["budget"] = 20;
  Write(dir + "/manifest.json", manifest.dump(2));
  // Resume with the original options: the manifest no longer matches them.
  const Outcome resume = RunGaitopt(kArgs + dir);
  EXPECT_EQ(resume.exit_code, 2) << resume.err;
  EXPECT_NE(resume.err.find("manifest.json"), std::string::npos) << resume.err;
  EXPECT_NE(resume.err.find("budget"), std::string::npos) << resume.err;
  // Plot: the runs' budget differs from the manifest's.
  const Outcome plot = RunGaitopt("plot " + dir);
  EXPECT_EQ(plot.exit_code, 2) << plot.err;
  EXPECT_NE(plot.err.find("differs from manifest.json"), std::string::npos) << plot.err;
  ExpectSameRecords(Records(dir), original);
}

TEST(DamagedRecords, ManifestWithoutSessionsOrConfigIsRefusedNamingIt) {
  std::map<std::string, std::string> original;
  const std::string dir = FinishedCampaign("manifest_fields", &original);
  auto manifest = nlohmann::json::parse(Slurp(dir + "/manifest.json"));
  manifest["sessions"] = 3;
  Write(dir + "/manifest.json", manifest.dump(2));
  Outcome o = RunGaitopt(kArgs + dir);
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_NE(o.err.find("manifest.json"), std::string::npos) << o.err;
  Write(dir + "/manifest.json", "[1, 2]");
  for (const std::string& command : {kArgs + dir, "plot " + dir}) {
    o = RunGaitopt(command);
    EXPECT_EQ(o.exit_code, 2) << command << "\n" << o.err;
    EXPECT_NE(o.err.find("manifest.json"), std::string::npos) << o.err;
  }
}

TEST(DamagedRecords, ManifestWithADamagedExternalListIsARecordErrorNamingIt) {
  std::map<std::string, std::string> original;
  const std::string dir = FinishedCampaign("manifest_external", &original);
  auto manifest = nlohmann::json::parse(Slurp(dir + "/manifest.json"));
  for (const nlohmann::json& external :
       {nlohmann::json(5), nlohmann::json::array({7}), nlohmann::json::array({"../escape"})}) {
    manifest["external"] = external;
    Write(dir + "/manifest.json", manifest.dump(2));
    for (const std::string& command : {kArgs + dir, "summarize " + dir, "plot " + dir}) {
      const Outcome o = RunGaitopt(command);
      EXPECT_EQ(o.exit_code, 2) << command << "\n" << o.err;
      EXPECT_NE(o.err.find("manifest.json: field 'external'"), std::string::npos) << command << "\n"
                                                                                  << o.err;
      EXPECT_EQ(o.err.find("internal error"), std::string::npos) << o.err;
    }
  }
}

// A tmpfs mounted for the test's lifetime (needs root and permission to mount).
class Tmpfs {
 public:
  Tmpfs(const std::string& dir, const std::string& size) : dir_(dir) {
    fs::create_directories(dir);
    const std::string options = "size=" + size;
    mounted_ = mount("tmpfs", dir.c_str(), "tmpfs", 0, options.c_str()) == 0;
    if (!mounted_) error_ = std::strerror(errno);
  }
  ~Tmpfs() {
    if (mounted_) umount2(dir_.c_str(), MNT_DETACH);
  }
  bool Mounted() const { return mounted_; }
  const std::string& Error() const { return error_; }

 private:
  std::string dir_;
  bool mounted_ = false;
  std::string error_;
};

TEST(DamagedRecords, FullDiskFailsCleanlyAndTheSameCommandFinishesAfterSpaceIsFreed) {
  std::map<std::string, std::string> whole;
  FinishedCampaign("disk_whole", &whole);
  const std::string mount_point = FreshDir("disk_tmpfs");
  Tmpfs tmpfs(mount_point, "512k");
  if (!tmpfs.Mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (" << tmpfs.Error() << ")";
  // Fill the disk but for a few pages: the campaign cannot write all its records.
  const std::string filler = mount_point + "/filler";
  {
    std::ofstream out(filler, std::ios::binary);
    const std::string block(4096, 'x');
    for (int i = 0; i < 128 - 6; ++i) out << block;
  }
  const std::string dir = mount_point + "/campaign";
  const Outcome full = RunGaitopt(kArgs + dir);
  EXPECT_NE(full.exit_code, 0);
  EXPECT_NE(full.err.find("No space left on device"), std::string::npos) << full.err;
  EXPECT_EQ(full.err.find("internal error"), std::string::npos) << full.err;
  EXPECT_FALSE(fs::exists(dir + "/summary.csv"));

  fs::remove(filler);
  const Outcome resumed = RunGaitopt(kArgs + dir);
  ASSERT_EQ(resumed.exit_code, 0) << resumed.err;
  ExpectSameRecords(Records(dir), whole);
}

}  // namespace
