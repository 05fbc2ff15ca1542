// The black-box protocol: genomes in, one JSON answer per genome out, as soon as it is known.
#pragma once

#include <functional>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "objective/problem.hpp"

namespace gaitopt::experiments {

// An evaluation as the JSON object `gaitopt evaluate --json` prints, keyed by the names of
// objective::EvaluationFields (non-finite numbers as null); a multi-objective problem's answer
// adds "objectives" and "penalized_objectives", arrays in the order of its ObjectiveNames.
nlohmann::json EvaluationJson(const objective::Problem& problem, const objective::Evaluation& e);

// Parses one input line of the protocol: whitespace-separated numbers forming a point of
// [0,1]^dimension. An empty (or all-blank) line gives an empty vector. Throws
// std::invalid_argument naming the bad value ("value 3 = 'abc' is not a finite number: ...",
// "64 values: expected 65", "x[7] = 1.5 is invalid: ...").
std::vector<double> ParseGenomeLine(const std::string& line, int dimension);

// How EvaluateStream runs.
struct StreamOptions {
  // Evaluations in flight at once (lines already read are evaluated in parallel), >= 1.
  int threads = 1;
  // Called (from a worker thread) to add fields to a good line's answer, e.g. the decoded gait.
  std::function<void(const std::vector<double>& x, nlohmann::json& answer)> decorate;
};

// What EvaluateStream saw.
struct StreamSummary {
  // Lines answered (blank lines get no answer), and how many of them were bad.
  long answered = 0;
  long bad = 0;
  // The first bad line's number (1-based) and message; 0 / "" when none.
  long first_bad_line = 0;
  std::string first_error;
};

// Reads genome lines from `in` until end of input and writes one JSON line per non-blank input
// line to `out`, in input order, flushing after each: an answer is written as soon as it and
// every answer before it are known, so a client may write one genome and wait for its answer.
// A good line gets EvaluationJson; a bad line gets {"line": N, "error": "..."} and the stream
// goes on. Up to `threads` lines that have arrived are evaluated at once; the output does not
// depend on `threads`. `in` must not be read by anyone else meanwhile (its tie is suspended).
StreamSummary EvaluateStream(const objective::Problem& problem, std::istream& in, std::ostream& out,
                             const StreamOptions& options);

}  // namespace gaitopt::experiments
