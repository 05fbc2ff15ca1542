// Declaring an options struct's fields once: key, meaning, range, parsing and printing.
#pragma once

#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "objective/parse.hpp"

namespace gaitopt::optimizers {

// One option of an options struct O.
template <typename O>
struct OptionField {
  std::string key;
  std::string description;
  // Valid range in words ("(0, 1]", "integer >= 2 or auto").
  std::string range;
  std::function<std::string(const O&)> get;
  // Parses and range-checks text; returns the problem in words.
  std::function<std::optional<std::string>(O&, const std::string&)> set;
};

// A real field with lo <= v <= hi (open ends when lo_open/hi_open).
template <typename O>
OptionField<O> RealField(std::string key, std::string description, double O::*member, double lo,
                         double hi, bool lo_open = false, bool hi_open = false) {
  std::ostringstream range;
  range << (lo_open ? "(" : "[") << objective::FormatNumber(lo) << ", "
        << objective::FormatNumber(hi) << (hi_open ? ")" : "]");
  const std::string r = range.str();
  return {key, std::move(description), r,
          [member](const O& o) { return objective::FormatNumber(o.*member); },
          [=](O& o, const std::string& text) -> std::optional<std::string> {
            const auto v = objective::ParseReal(text);
            if (!v || (lo_open ? *v <= lo : *v < lo) || (hi_open ? *v >= hi : *v > hi)) {
              return "'" + text + "' is out of range: expected a number in " + r;
            }
            o.*member = *v;
            return std::nullopt;
          }};
}

// An integer field in [lo, hi].
template <typename O>
OptionField<O> IntField(std::string key, std::string description, int O::*member, int lo, int hi) {
  const std::string r = "integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {key, std::move(description), r,
          [member](const O& o) { return std::to_string(o.*member); },
          [=](O& o, const std::string& text) -> std::optional<std::string> {
            const auto v = objective::ParseInteger(text);
            if (!v || *v < lo || *v > hi) return "'" + text + "' is out of range: expected an " + r;
            o.*member = static_cast<int>(*v);
            return std::nullopt;
          }};
}

// An optional integer field in [lo, hi] or "auto" (derived automatically).
template <typename O>
OptionField<O> AutoIntField(std::string key, std::string description, std::optional<int> O::*member,
                            int lo, int hi) {
  const std::string r =
      "auto or integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {key, std::move(description), r,
          [member](const O& o) {
            return (o.*member) ? std::to_string(*(o.*member)) : std::string("auto");
          },
          [=](O& o, const std::string& text) -> std::optional<std::string> {
            if (text == "auto") {
              o.*member = std::nullopt;
              return std::nullopt;
            }
            const auto v = objective::ParseInteger(text);
            if (!v || *v < lo || *v > hi) return "'" + text + "' is out of range: expected " + r;
            o.*member = static_cast<int>(*v);
            return std::nullopt;
          }};
}

// A boolean field ("true"/"false", "1"/"0").
template <typename O>
OptionField<O> BoolField(std::string key, std::string description, bool O::*member) {
  return {key, std::move(description), "true or false",
          [member](const O& o) { return std::string(o.*member ? "true" : "false"); },
          [=](O& o, const std::string& text) -> std::optional<std::string> {
            if (text == "true" || text == "1") {
              o.*member = true;
            } else if (text == "false" || text == "0") {
              o.*member = false;
            } else {
              return "'" + text + "' is invalid: expected true or false";
            }
            return std::nullopt;
          }};
}

// Every field's value, keys prefixed with "prefix.".
template <typename O>
std::vector<std::pair<std::string, std::string>> FieldValues(
    const std::string& prefix, const std::vector<OptionField<O>>& fields, const O& o) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& f : fields) out.emplace_back(prefix + "." + f.key, f.get(o));
  return out;
}

// Checks every field's value against its range (the same check as setting it from text);
// returns "prefix.KEY = ..." for the first out of range, or nullopt.
template <typename O>
std::optional<std::string> ValidateFields(const std::string& prefix,
                                          const std::vector<OptionField<O>>& fields, const O& o) {
  for (const auto& f : fields) {
    O copy = o;
    if (auto problem = f.set(copy, f.get(o))) return prefix + "." + f.key + " = " + *problem;
  }
  return std::nullopt;
}

// The options when valid; throws std::invalid_argument with the first problem otherwise (every
// optimizer's constructor checks its options, so direct construction gets the registry's checks).
template <typename O>
O CheckedOptions(O options) {
  if (auto problem = options.Validate()) throw std::invalid_argument(*problem);
  return options;
}

// The error for the option `key` under `prefix` that is none of `names` (the option names without
// the prefix): the closest valid name, then every one.
inline std::invalid_argument UnknownOption(const std::string& key, const std::string& prefix,
                                           const std::vector<std::string>& names) {
  std::string known;
  std::vector<std::string> keys;
  for (const auto& n : names) {
    keys.push_back(prefix + "." + n);
    known += (known.empty() ? "" : ", ") + keys.back();
  }
  return std::invalid_argument("unknown option '" + key + "'" + objective::DidYouMean(key, keys) +
                               ": expected " +
                               (known.empty() ? "none (it has no options)" : "one of " + known));
}

// Applies the settings "prefix.KEY" to `options` through its fields, then validates it; throws
// std::invalid_argument naming an unknown key (with the closest and the valid ones) or a bad value
// (with the expected range). Settings with other prefixes are ignored.
template <typename O>
O ApplyFields(const std::string& prefix, const std::vector<OptionField<O>>& fields,
              const std::vector<std::pair<std::string, std::string>>& settings, O options = O()) {
  for (const auto& [key, value] : settings) {
    if (key.rfind(prefix + ".", 0) != 0) continue;
    const std::string name = key.substr(prefix.size() + 1);
    bool found = false;
    for (const auto& f : fields) {
      if (f.key != name) continue;
      found = true;
      if (auto problem = f.set(options, value)) throw std::invalid_argument(key + " = " + *problem);
    }
    if (!found) {
      std::vector<std::string> names;
      for (const auto& f : fields) names.push_back(f.key);
      throw UnknownOption(key, prefix, names);
    }
  }
  if (auto problem = options.Validate()) throw std::invalid_argument(*problem);
  return options;
}

}  // namespace gaitopt::optimizers
