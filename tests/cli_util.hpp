// Running the gaitopt binary from tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace gaitopt::testing_util {

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

inline std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `gaitopt <args>` through the shell, optionally feeding `input` on stdin.
inline Outcome RunGaitopt(const std::string& args, const std::string& input = "") {
  // Unique per process: ctest runs the test cases as parallel processes.
  const std::string dir = ::testing::TempDir() + "/gaitopt_cli_" + std::to_string(getpid());
  const std::string in_path = dir + "_in.txt", out_path = dir + "_out.txt",
                    err_path = dir + "_err.txt";
  std::ofstream(in_path) << input;
  const std::string command = std::string(GAITOPT_BINARY) + " " + args + " <" + in_path + " >" +
                              out_path + " 2>" + err_path;
  const int status = std::system(command.c_str());
  Outcome o;
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = Slurp(out_path);
  o.err = Slurp(err_path);
  return o;
}

// A usage error: exit code 2, nothing on standard output, and `mentions` in the message.
inline void ExpectUsageError(const Outcome& o, const std::string& mentions) {
  EXPECT_EQ(o.exit_code, 2) << o.err;
  EXPECT_TRUE(o.out.empty()) << o.out;
  EXPECT_NE(o.err.find(mentions), std::string::npos) << o.err;
}

inline std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + std::to_string(getpid()) + "_" + name;
  std::ofstream(path) << text;
  return path;
}

// An empty scratch folder path unique to this test process (removed first if present).
inline std::string FreshDir(const std::string& name) {
  const std::string dir =
      ::testing::TempDir() + "/gaitopt_" + std::to_string(getpid()) + "_" + name;
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace gaitopt::testing_util
