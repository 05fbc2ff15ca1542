// The checks of input rules that several front ends and library entry points share: one
// function per rule, so the CLI, the library and Python say the same thing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objective/input_error.hpp"

namespace gaitopt::objective {

// Largest thread count a command or library call accepts.
inline constexpr int kMaxThreads = 256;

// Why x is not a point of the unit box [0,1]^dimension ("64 values: expected 65", "x[3] = 1.5
// is invalid: expected a finite number in [0, 1]"), or nullopt when it is one.
std::optional<std::string> PointError(const std::vector<double>& x, int dimension);

// PointError with the place named: "<where> has 64 values: expected 65", "<where>: x[3] = ...".
std::optional<std::string> PointError(const std::vector<double>& x, int dimension,
                                      const std::string& where);

// "threads 0 is out of range: expected 1..256", or nullopt for 1..kMaxThreads.
std::optional<InputError> ThreadsError(int threads);
// The default thread count of a command: the host's hardware threads, at most kMaxThreads (and
// at least 1 when the host does not say).
int DefaultThreads();
// `threads` when it is in 1..kMaxThreads; throws InputError (ThreadsError's words) otherwise.
int CheckThreads(int threads);

}  // namespace gaitopt::objective
