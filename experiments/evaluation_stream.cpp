#include "experiments/evaluation_stream.hpp"

#include <condition_variable>
#include <deque>
#include <istream>
#include <mutex>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "objective/budgeted_problem.hpp"
#include "objective/evaluation_fields.hpp"
#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "results/run_files.hpp"

namespace gaitopt::experiments {

using results::JsonNumber;

nlohmann::json EvaluationJson(const objective::Problem& problem, const objective::Evaluation& e) {
  nlohmann::json j = nlohmann::json::object();
  for (const objective::EvaluationField& f : objective::EvaluationFields(problem, e)) {
    switch (f.kind) {
      case objective::EvaluationField::Kind::kNumber:
        j[f.name] = JsonNumber(f.number);
        break;
      case objective::EvaluationField::Kind::kFlag:
        j[f.name] = f.flag;
        break;
      case objective::EvaluationField::Kind::kText:
        j[f.name] = f.text;
        break;
    }
  }
  if (problem.NumObjectives() > 1 &&
      e.objectives.size() == static_cast<size_t>(problem.NumObjectives())) {
    // In the order of the problem's ObjectiveNames, real signs (as the Python module gives them).
    nlohmann::json objectives = nlohmann::json::array(), penalized = nlohmann::json::array();
    for (double v : e.objectives) objectives.push_back(JsonNumber(v));
    for (double v : e.penalized_objectives) penalized.push_back(JsonNumber(v));
    j["objectives"] = objectives;
    j["penalized_objectives"] = penalized;
  }
  return j;
}

std::vector<double> ParseGenomeLine(const std::string& line, int dimension) {
  std::istringstream fields(line);
  std::vector<double> x;
  std::string token;
  while (fields >> token) {
    const auto v = objective::ParseReal(token);
    if (!v) {
      throw objective::InputError("value " + std::to_string(x.size() + 1) + " = '" + token +
                                  "' is not a finite number: expected a number in [0, 1]");
    }
    x.push_back(*v);
  }
  if (x.empty()) return x;
  if (auto problem = objective::PointError(x, dimension)) throw objective::InputError(*problem);
  return x;
}

namespace {

std::string ErrorLine(long line, const std::string& error) {
  return nlohmann::json{{"line", line}, {"error", error}}.dump();
}

// One non-blank input line on its way to the output.
struct Pending {
  long line = 0;
  bool ready = false, bad = false;
  // The answer's JSON text once ready; the message when bad.
  std::string text, error;
};

// A good line waiting for a worker.
struct StreamJob {
  long sequence = 0, line = 0;
  std::vector<double> x;
};

}  // namespace

StreamSummary EvaluateStream(const objective::Problem& problem, std::istream& in, std::ostream& out,
                             const StreamOptions& options) {
  if (options.threads < 1) {
    throw objective::InputError("threads", "", "",
                                "threads = " + std::to_string(options.threads) + ": expected >= 1");
  }
  const int dimension = problem.Dimension();
  // Lines read but not yet written; bounds memory when input arrives faster than answers.
  const size_t window = static_cast<size_t>(std::max(64, 16 * options.threads));

  std::mutex mutex;
  std::condition_variable work_ready, answer_ready, space_free;
  std::deque<Pending> pending;  // pending[i] has sequence number written + i
  std::deque<StreamJob> jobs;
  long written = 0, sequence = 0;
  bool input_done = false;

  // std::cin is tied to std::cout: reading would flush the output from the reader thread.
  std::ostream* const saved_tie = in.tie(nullptr);

  std::thread reader([&] {
    std::string line;
    long number = 0;
    try {
      while (std::getline(in, line)) {
        ++number;
        std::vector<double> x;
        std::string error;
        try {
          x = ParseGenomeLine(line, dimension);
          if (x.empty()) continue;  // blank lines get no answer
        } catch (const std::invalid_argument& e) {
          error = e.what();
        }
        std::unique_lock<std::mutex> lock(mutex);
        space_free.wait(lock, [&] { return pending.size() < window; });
        Pending p;
        p.line = number;
        if (!error.empty()) {
          p.ready = p.bad = true;
          p.error = error;
          p.text = ErrorLine(number, error);
        } else {
          jobs.push_back(StreamJob{sequence, number, std::move(x)});
          work_ready.notify_one();
        }
        pending.push_back(std::move(p));
        ++sequence;
        answer_ready.notify_one();
      }
    } catch (const std::exception&) {
      // An input stream that throws ends the input; what was read is still answered.
    }
    std::lock_guard<std::mutex> lock(mutex);
    input_done = true;
    work_ready.notify_all();
    answer_ready.notify_all();
  });

  std::vector<std::thread> workers;
  for (int t = 0; t < options.threads; ++t) {
    workers.emplace_back([&] {
      while (true) {
        StreamJob job;
        {
          std::unique_lock<std::mutex> lock(mutex);
          work_ready.wait(lock, [&] { return !jobs.empty() || input_done; });
          if (jobs.empty()) return;
          job = std::move(jobs.front());
          jobs.pop_front();
        }
        std::string text, error;
        try {
          nlohmann::json answer = EvaluationJson(problem, problem.Evaluate(job.x));
          if (options.decorate) options.decorate(job.x, answer);
          text = answer.dump();
        } catch (const std::exception& e) {
          error = std::string("evaluation failed: ") + e.what();
          text = ErrorLine(job.line, error);
        }
        std::lock_guard<std::mutex> lock(mutex);
        Pending& p = pending[static_cast<size_t>(job.sequence - written)];
        p.ready = true;
        p.bad = !error.empty();
        p.error = std::move(error);
        p.text = std::move(text);
        answer_ready.notify_all();
      }
    });
  }

  StreamSummary summary;
  while (true) {
    Pending next;
    {
      std::unique_lock<std::mutex> lock(mutex);
      answer_ready.wait(lock, [&] {
        return (!pending.empty() && pending.front().ready) || (input_done && pending.empty());
      });
      if (pending.empty()) break;
      next = std::move(pending.front());
      pending.pop_front();
      ++written;
      space_free.notify_one();
    }
    out << next.text << '\n';
    out.flush();
    ++summary.answered;
    if (next.bad) {
      if (summary.bad++ == 0) {
        summary.first_bad_line = next.line;
        summary.first_error = next.error;
      }
    }
  }
  reader.join();
  for (std::thread& w : workers) w.join();
  in.tie(saved_tie);
  return summary;
}

}  // namespace gaitopt::experiments
