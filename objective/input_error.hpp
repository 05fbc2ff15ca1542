// The one exception type for bad input from a caller: a setting, option, spec or file.
#pragma once

#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>

namespace gaitopt::objective {

// Bad input: the message names the bad value and what was expected. Front ends report it as a
// usage error (the command line prints "gaitopt: error: ..." and exits with 2).
//
// When the bad value belongs to a declared field (a spec's member such as "budget", a setting key
// such as "sim.friction", an optimizer option such as "cmaes.sigma0"), field() names it, value()
// gives the value as text and expected() what was expected, and the message starts with the
// field's name. A front end that has its own name for a field (the command line's flag) finds it
// from field() alone and replaces the name at the start of the message with it (Renamed); it never
// reads the message's words. A message that names other fields the caller may set (a way out:
// "set `extend` to add their runs") writes each in backquotes, which a front end turns into its
// own name for it (the command line's --extend) or leaves as they are.
class InputError : public std::invalid_argument {
 public:
  // An error that names no single field (a file that cannot be read, a folder of another kind).
  explicit InputError(const std::string& message) : std::invalid_argument(message) {}
  // A bad value of `field`; `message` must start with `field`.
  InputError(std::string field, std::string value, std::string expected, const std::string& message)
      : std::invalid_argument(message),
        field_(std::move(field)),
        value_(std::move(value)),
        expected_(std::move(expected)) {}

  // The field's name ("" when the error names no field).
  const std::string& field() const noexcept { return field_; }
  // The bad value as text ("" when unknown or when several fields are involved).
  const std::string& value() const noexcept { return value_; }
  // What was expected, in words ("an integer >= 1", "[0, 1]").
  const std::string& expected() const noexcept { return expected_; }

  // The message with the field's name at its start replaced by `name` (a flag such as
  // "--budget"); the message itself when the error names no field.
  std::string Renamed(const std::string& name) const {
    const std::string message = what();
    if (field_.empty() || message.compare(0, field_.size(), field_) != 0) return message;
    return name + message.substr(field_.size());
  }

 private:
  std::string field_, value_, expected_;
};

// Prints the message (for test diagnostics and logs).
inline std::ostream& operator<<(std::ostream& out, const InputError& error) {
  return out << error.what();
}

// The usual error for a field: "FIELD VALUE is out of range: expected EXPECTED".
inline InputError OutOfRange(const std::string& field, const std::string& value,
                             const std::string& expected) {
  return InputError(field, value, expected,
                    field + " " + value + " is out of range: expected " + expected);
}

// An error for a field with a message of its own ("FIELD" + rest, rest starting with a space or
// a colon): "out is empty: expected a new folder".
inline InputError FieldError(const std::string& field, const std::string& value,
                             const std::string& expected, const std::string& rest) {
  return InputError(field, value, expected, field + rest);
}

}  // namespace gaitopt::objective
