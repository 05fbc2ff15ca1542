// Declaring a struct's settable fields once: key, meaning, range, parsing and printing. The
// optimizers' options and the gait's settings (objective/gait_settings) are declared this way.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"

namespace gaitopt::objective {

// One settable field of a struct O (an optimizer's options, the gait's settings).
template <typename O>
struct Field {
  std::string key;
  std::string description;
  // Valid range in words ("(0, 1]", "integer >= 2 or auto").
  std::string range;
  std::function<std::string(const O&)> get;
  // Parses and range-checks text; returns the problem in words.
  std::function<std::optional<std::string>(O&, const std::string&)> set;
};

// Where a field's value of type T lives in O: a data member (`&O::member`), or a reader and a
// writer (options held by key, as pagmo's are).
template <typename O, typename T>
struct FieldSlot {
  FieldSlot(T O::*member)  // NOLINT(google-explicit-constructor): a member is the usual slot
      : read([member](const O& o) { return o.*member; }),
        write([member](O& o, T v) { o.*member = std::move(v); }) {}
  FieldSlot(std::function<T(const O&)> reader, std::function<void(O&, T)> writer)
      : read(std::move(reader)), write(std::move(writer)) {}
  std::function<T(const O&)> read;
  std::function<void(O&, T)> write;
};

// T itself, in a parameter that template argument deduction skips (so that `&O::member` converts
// to a FieldSlot whose T is the default or given one).
template <typename T>
struct NotDeduced {
  using type = T;
};

// "[lo, hi]", "(lo, hi)", ...; an infinite end is always open ("[0, inf)").
inline std::string IntervalText(double lo, double hi, bool lo_open, bool hi_open) {
  return (lo_open || std::isinf(lo) ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) +
         (hi_open || std::isinf(hi) ? ")" : "]");
}

// Whether v lies in [lo, hi] (an end excluded when open).
inline bool InInterval(double v, double lo, double hi, bool lo_open, bool hi_open) {
  return !(lo_open ? v <= lo : v < lo) && !(hi_open ? v >= hi : v > hi);
}

// A real field with lo <= v <= hi (open ends when lo_open/hi_open).
template <typename O>
Field<O> RealField(std::string key, std::string description, FieldSlot<O, double> slot, double lo,
                   double hi, bool lo_open = false, bool hi_open = false) {
  const std::string r = IntervalText(lo, hi, lo_open, hi_open);
  return {std::move(key), std::move(description), r,
          [slot](const O& o) { return FormatNumber(slot.read(o)); },
          [=](O& o, const std::string& text) -> std::optional<std::string> {
            const auto v = ParseReal(text);
            if (!v || !InInterval(*v, lo, hi, lo_open, hi_open)) {
              return "'" + text + "' is out of range: expected a number in " + r;
            }
            slot.write(o, *v);
            return std::nullopt;
          }};
}

// An optional real field in [lo, hi] or "auto" (derived automatically).
template <typename O>
Field<O> AutoRealField(std::string key, std::string description,
                       FieldSlot<O, std::optional<double>> slot, double lo, double hi,
                       bool lo_open = false, bool hi_open = false) {
  const std::string r = "auto or a number in " + IntervalText(lo, hi, lo_open, hi_open);
  return {std::move(key), std::move(description), r,
          [slot](const O& o) {
            const std::optional<double> v = slot.read(o);
            return v ? FormatNumber(*v) : std::string("auto");
          },
          [=](O& o, const std::string& text) -> std::optional<std::string> {
            if (text == "auto") {
              slot.write(o, std::nullopt);
              return std::nullopt;
            }
            const auto v = ParseReal(text);
            if (!v || !InInterval(*v, lo, hi, lo_open, hi_open)) {
              return "'" + text + "' is out of range: expected " + r;
            }
            slot.write(o, *v);
            return std::nullopt;
          }};
}

// An integer field (int, or e.g. unsigned for pagmo) in [lo, hi].
template <typename O, typename T = int>
Field<O> IntField(std::string key, std::string description,
                  typename NotDeduced<FieldSlot<O, T>>::type slot, long lo, long hi) {
  const std::string r = "integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {std::move(key), std::move(description), r,
          [slot](const O& o) { return std::to_string(slot.read(o)); },
          [=](O& o, const std::string& text) -> std::optional<std::string> {
            const auto v = ParseInteger(text);
            if (!v || *v < lo || *v > hi) return "'" + text + "' is out of range: expected an " + r;
            slot.write(o, static_cast<T>(*v));
            return std::nullopt;
          }};
}

// An optional integer field in [lo, hi] or "auto" (derived automatically).
template <typename O, typename T = int>
Field<O> AutoIntField(std::string key, std::string description,
                      typename NotDeduced<FieldSlot<O, std::optional<T>>>::type slot, long lo,
                      long hi) {
  const std::string r =
      "auto or integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {std::move(key), std::move(description), r,
          [slot](const O& o) {
            const std::optional<T> v = slot.read(o);
            return v ? std::to_string(*v) : std::string("auto");
          },
          [=](O& o, const std::string& text) -> std::optional<std::string> {
            if (text == "auto") {
              slot.write(o, std::nullopt);
              return std::nullopt;
            }
            const auto v = ParseInteger(text);
            if (!v || *v < lo || *v > hi) return "'" + text + "' is out of range: expected " + r;
            slot.write(o, static_cast<T>(*v));
            return std::nullopt;
          }};
}

// A boolean field ("true"/"false", "1"/"0").
template <typename O>
Field<O> BoolField(std::string key, std::string description, FieldSlot<O, bool> slot) {
  return {std::move(key), std::move(description), "true or false",
          [slot](const O& o) { return std::string(slot.read(o) ? "true" : "false"); },
          [=](O& o, const std::string& text) -> std::optional<std::string> {
            if (text == "true" || text == "1") {
              slot.write(o, true);
            } else if (text == "false" || text == "0") {
              slot.write(o, false);
            } else {
              return "'" + text + "' is invalid: expected true or false";
            }
            return std::nullopt;
          }};
}

// A text field that is one of `choices` (a mode kept as text because a library takes it so).
template <typename O>
Field<O> ChoiceField(std::string key, std::string description, FieldSlot<O, std::string> slot,
                     std::vector<std::string> choices) {
  std::string r;
  for (const auto& c : choices) r += (r.empty() ? "" : ", ") + c;
  r = "one of " + r;
  return {std::move(key), std::move(description), r, [slot](const O& o) { return slot.read(o); },
          [=](O& o, const std::string& text) -> std::optional<std::string> {
            if (std::find(choices.begin(), choices.end(), text) == choices.end())
              return "'" + text + "' is invalid: expected " + r;
            slot.write(o, text);
            return std::nullopt;
          }};
}

// The integers of a comma-separated list, each in [lo, hi]; nullopt when one is not, or when
// the list is empty.
inline std::optional<std::vector<unsigned>> ParseUnsignedList(const std::string& text, long lo,
                                                              long hi) {
  std::vector<unsigned> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto v = ParseInteger(item);
    if (!v || *v < lo || *v > hi) return std::nullopt;
    out.push_back(static_cast<unsigned>(*v));
  }
  if (out.empty()) return std::nullopt;
  return out;
}

// A non-empty comma-separated list of integers in [lo, hi] ("1,2,7").
template <typename O>
Field<O> UnsignedListField(std::string key, std::string description,
                           FieldSlot<O, std::vector<unsigned>> slot, long lo, long hi) {
  const std::string r =
      "comma-separated integers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {std::move(key), std::move(description), r,
          [slot](const O& o) {
            std::string text;
            for (unsigned v : slot.read(o)) text += (text.empty() ? "" : ",") + std::to_string(v);
            return text;
          },
          [=](O& o, const std::string& text) -> std::optional<std::string> {
            auto v = ParseUnsignedList(text, lo, hi);
            if (!v) return "'" + text + "' is invalid: expected " + r;
            slot.write(o, std::move(*v));
            return std::nullopt;
          }};
}

// Every field's value, keys prefixed with "prefix.".
template <typename O>
std::vector<std::pair<std::string, std::string>> FieldValues(const std::string& prefix,
                                                             const std::vector<Field<O>>& fields,
                                                             const O& o) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& f : fields) out.emplace_back(prefix + "." + f.key, f.get(o));
  return out;
}

// Checks every field's value against its range (the same check as setting it from text): the
// error for the first out of range, its field "prefix.KEY" (or "KEY" when prefix is empty), or
// nullopt.
template <typename O>
std::optional<InputError> ValidateFields(const std::string& prefix,
                                         const std::vector<Field<O>>& fields, const O& o) {
  for (const auto& f : fields) {
    O copy = o;
    const std::string value = f.get(o);
    if (auto problem = f.set(copy, value)) {
      const std::string key = (prefix.empty() ? "" : prefix + ".") + f.key;
      return InputError(key, value, f.range, key + " = " + *problem);
    }
  }
  return std::nullopt;
}

// The options when valid; throws the InputError of the first problem otherwise (every
// optimizer's constructor checks its options, so direct construction gets the registry's checks).
template <typename O>
O CheckedOptions(O options) {
  if (auto error = options.Validate()) throw *error;
  return options;
}

// The error for the option `key` under `prefix` that is none of `names` (the option names without
// the prefix): the closest valid name, then every one.
inline InputError UnknownOption(const std::string& key, const std::string& prefix,
                                const std::vector<std::string>& names) {
  std::string known;
  std::vector<std::string> keys;
  for (const auto& n : names) {
    keys.push_back(prefix + "." + n);
    known += (known.empty() ? "" : ", ") + keys.back();
  }
  const std::string expected = known.empty() ? "none (it has no options)" : "one of " + known;
  return InputError(
      key, "", expected,
      "unknown option '" + key + "'" + DidYouMean(key, keys) + ": expected " + expected);
}

// Applies the settings "prefix.KEY" to `options` through its fields, then validates it; throws
// InputError naming an unknown key (with the closest and the valid ones) or a bad value (with the
// expected range). Settings with other prefixes are ignored.
template <typename O>
O ApplyFields(const std::string& prefix, const std::vector<Field<O>>& fields,
              const std::vector<std::pair<std::string, std::string>>& settings, O options = O()) {
  for (const auto& [key, value] : settings) {
    if (key.rfind(prefix + ".", 0) != 0) continue;
    const std::string name = key.substr(prefix.size() + 1);
    bool found = false;
    for (const auto& f : fields) {
      if (f.key != name) continue;
      found = true;
      if (auto problem = f.set(options, value))
        throw InputError(key, value, f.range, key + " = " + *problem);
    }
    if (!found) {
      std::vector<std::string> names;
      for (const auto& f : fields) names.push_back(f.key);
      throw UnknownOption(key, prefix, names);
    }
  }
  if (auto error = options.Validate()) throw *error;
  return options;
}

}  // namespace gaitopt::objective
