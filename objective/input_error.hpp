// The one exception type for bad input from a caller: a setting, option, spec or file.
#pragma once

#include <stdexcept>

namespace gaitopt::objective {

// Bad input: the message names the bad value and what was expected. Front ends report it as a
// usage error (the command line prints "gaitopt: error: ..." and exits with 2).
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace gaitopt::objective
