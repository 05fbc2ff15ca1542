// Helpers shared by the libFuzzer targets: what counts as a finding besides a sanitizer report.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

namespace gaitopt::fuzz {

// A broken promise of the code under test (not the input's fault): print and abort, so that
// libFuzzer records the input as a crash.
[[noreturn]] inline void Fail(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

inline void Expect(bool condition, const std::string& what) {
  if (!condition) Fail(what);
}

// Runs `body`; the documented error type `Expected` is a refusal of bad input (fine), any other
// exception escaping is a finding.
template <class Expected, class Body>
void Expecting(Body&& body) {
  try {
    body();
  } catch (const Expected&) {
  } catch (const std::exception& e) {
    Fail(std::string("unexpected exception: ") + e.what());
  }
}

}  // namespace gaitopt::fuzz
