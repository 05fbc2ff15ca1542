// The black-box protocol: answers in input order as soon as known, bad lines answered in place.
#include "experiments/evaluation_stream.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "objective/evaluation_fields.hpp"
#include "objective/gait_problem.hpp"
#include "objective/test_functions.hpp"

namespace {

using gaitopt::experiments::EvaluateStream;
using gaitopt::experiments::StreamOptions;
using gaitopt::experiments::StreamSummary;
using gaitopt::objective::TestFunction;
using gaitopt::objective::TestProblem;

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

std::string Row(const std::vector<double>& x) {
  std::ostringstream s;
  s.precision(17);
  for (size_t i = 0; i < x.size(); ++i) s << (i ? " " : "") << x[i];
  return s.str();
}

TEST(EvaluationStream, BadLinesGetErrorObjectsWithTheirLineNumberAndTheStreamGoesOn) {
  const TestProblem sphere(TestFunction::kSphere, 2);
  std::istringstream in("0.75 0.75\n\n0.5 abc\n0.5\n0.5 1.5\n  \n0.5 0.5\n");
  std::ostringstream out;
  const StreamSummary summary = EvaluateStream(sphere, in, out, StreamOptions{});
  const std::vector<std::string> lines = Lines(out.str());
  ASSERT_EQ(lines.size(), 5u) << out.str();
  EXPECT_EQ(nlohmann::json::parse(lines[0])["fitness"].get<double>(), 0.0);
  EXPECT_EQ(lines[1],
            R"({"error":"value 2 = 'abc' is not a finite number: expected a number in [0, 1]",)"
            R"("line":3})");
  EXPECT_EQ(lines[2], R"({"error":"1 values: expected 2","line":4})");
  EXPECT_EQ(lines[3],
            R"({"error":"x[1] = 1.5 is invalid: expected a finite number in [0, 1]","line":5})");
  // (4*0.5 - 3)^2 per coordinate.
  EXPECT_EQ(nlohmann::json::parse(lines[4])["fitness"].get<double>(), 2.0);
  EXPECT_EQ(summary.answered, 5);
  EXPECT_EQ(summary.bad, 3);
  EXPECT_EQ(summary.first_bad_line, 3);
}

TEST(EvaluationStream, OutputIsTheSameOnOneAndFourThreads) {
  const TestProblem rastrigin(TestFunction::kRastrigin, 5);
  std::string input;
  for (int i = 0; i < 60; ++i) {
    std::vector<double> x(5);
    for (int k = 0; k < 5; ++k) x[k] = ((i * 7 + k * 13) % 29) / 28.0;
    input += (i == 17 ? std::string("oops") : Row(x)) + "\n";
  }
  std::string outputs[2];
  for (int t : {0, 1}) {
    std::istringstream in(input);
    std::ostringstream out;
    StreamOptions options;
    options.threads = t == 0 ? 1 : 4;
    EvaluateStream(rastrigin, in, out, options);
    outputs[t] = out.str();
  }
  EXPECT_EQ(Lines(outputs[0]).size(), 60u);
  EXPECT_EQ(outputs[0], outputs[1]);
  EXPECT_NE(outputs[0].find(R"("line":18})"), std::string::npos);
}

TEST(EvaluationStream, GaitAnswerIsKeyedByTheProblemsOwnNames) {
  const gaitopt::objective::GaitProblem gait{gaitopt::objective::GaitSettings{}};
  const gaitopt::objective::Evaluation e = gait.Evaluate(std::vector<double>(65, 0.5));
  const nlohmann::json j = gaitopt::experiments::EvaluationJson(gait, e);
  EXPECT_EQ(j["fitness"].get<double>(), e.value);
  EXPECT_EQ(j["violation_m"].get<double>(), e.constraints[0]);
  const std::vector<std::string> names = gait.MetricNames();
  for (size_t i = 0; i < names.size(); ++i)
    EXPECT_EQ(j[names[i]].get<double>(), e.metrics[i]) << names[i];
  EXPECT_EQ(j.size(), gaitopt::objective::FixedFieldNames(gait).size());
  EXPECT_EQ(j["ks"].get<double>(), 10.0);
}

// A child `gaitopt evaluate --stdin` with both ends of its stdio as pipes.
class Child {
 public:
  explicit Child(const std::vector<std::string>& args) {
    int in_pipe[2], out_pipe[2];
    if (pipe(in_pipe) != 0 || pipe(out_pipe) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ == 0) {
      dup2(in_pipe[0], 0);
      dup2(out_pipe[1], 1);
      close(in_pipe[0]);
      close(in_pipe[1]);
      close(out_pipe[0]);
      close(out_pipe[1]);
      std::vector<char*> argv{const_cast<char*>(GAITOPT_BINARY)};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(GAITOPT_BINARY, argv.data());
      _exit(127);
    }
    close(in_pipe[0]);
    close(out_pipe[1]);
    to_child_ = in_pipe[1];
    from_child_ = out_pipe[0];
  }
  ~Child() {
    CloseInput();
    if (from_child_ >= 0) close(from_child_);
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  void Write(const std::string& text) {
    ASSERT_EQ(write(to_child_, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  }
  // The next output line, or "<timeout>" when none comes within `seconds`.
  std::string ReadLine(int seconds) {
    while (buffer_.find('\n') == std::string::npos) {
      pollfd p{from_child_, POLLIN, 0};
      if (poll(&p, 1, seconds * 1000) <= 0) return "<timeout>";
      char chunk[4096];
      const ssize_t n = read(from_child_, chunk, sizeof chunk);
      if (n <= 0) return "<eof>";
      buffer_.append(chunk, static_cast<size_t>(n));
    }
    const size_t newline = buffer_.find('\n');
    std::string line = buffer_.substr(0, newline);
    buffer_.erase(0, newline + 1);
    return line;
  }
  void CloseInput() {
    if (to_child_ >= 0) close(to_child_);
    to_child_ = -1;
  }
  // Exit code after the input was closed.
  int Wait() {
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

 private:
  pid_t pid_ = -1;
  int to_child_ = -1, from_child_ = -1;
  std::string buffer_;
};

TEST(EvaluationStream, ClientGetsEachAnswerBeforeWritingTheNextGenomeThroughAPipe) {
  signal(SIGPIPE, SIG_IGN);
  Child child({"evaluate", "--stdin", "--threads", "2"});
  std::vector<std::string> answers;
  for (int i = 0; i < 20; ++i) {
    std::vector<double> x(65, 0.5);
    x[2 + i] = 0.5 + 0.02 * (i % 5);
    child.Write(Row(x) + "\n");
    const std::string answer = child.ReadLine(120);
    ASSERT_NE(answer, "<timeout>") << "no answer to genome " << i + 1 << " while input is open";
    const nlohmann::json j = nlohmann::json::parse(answer);
    EXPECT_TRUE(j.contains("fitness")) << answer;
    answers.push_back(answer);
    if (i == 9) {  // a malformed line in the middle: its error object, then the stream goes on
      child.Write("0.5 0.5 zebra\n");
      const nlohmann::json error = nlohmann::json::parse(child.ReadLine(120));
      EXPECT_EQ(error["line"].get<long>(), 11);
      EXPECT_NE(error["error"].get<std::string>().find("'zebra'"), std::string::npos);
    }
  }
  child.CloseInput();
  EXPECT_EQ(child.ReadLine(60), "<eof>");
  EXPECT_EQ(child.Wait(), 2);  // one line was bad
  // Genomes 1, 6, 11 and 16 are the manual gait (fitness 0.2); genome 2 moved one gene.
  EXPECT_NEAR(nlohmann::json::parse(answers[0])["fitness"].get<double>(), 0.2, 1e-12);
  EXPECT_EQ(answers[0], answers[5]);
  EXPECT_EQ(answers[0], answers[15]);
  EXPECT_NE(answers[0], answers[1]);
}

}  // namespace
