#include "optimizers/registry.hpp"

#include <deque>
#include <functional>
#include <mutex>
#include <stdexcept>

#include "objective/input_error.hpp"
#include "objective/parse.hpp"
#include "optimizers/ceres_refine.hpp"
#include "optimizers/chain.hpp"
#include "optimizers/cmaes.hpp"
#include "optimizers/corners.hpp"
#include "optimizers/nlopt_catalogue.hpp"
#include "optimizers/pagmo/algorithms.hpp"
#include "optimizers/random_search.hpp"
#include "optimizers/snes.hpp"
#include "optimizers/ssga.hpp"
#include "optimizers/xnes.hpp"

namespace gaitopt::optimizers {
namespace {

template <typename O>
std::vector<OptionDoc> Docs(const std::vector<OptionField<O>>& fields) {
  std::vector<OptionDoc> docs;
  const O defaults;
  for (const auto& f : fields) docs.push_back({f.key, f.get(defaults), f.range, f.description});
  return docs;
}

// Name -> (summary, docs, factory). The one place where optimizers are registered.
struct Registered {
  OptimizerEntry entry;
  std::function<std::unique_ptr<Optimizer>(const OptionValues&)> make;
};

template <typename Opt, typename O>
Registered Register(const std::string& name, const std::string& summary,
                    const std::vector<OptionField<O>>& fields) {
  return {{name, summary, Docs(fields)}, [name, &fields](const OptionValues& settings) {
            return std::unique_ptr<Optimizer>(new Opt(ApplyFields(name, fields, settings)));
          }};
}

// The entries of a family of foreign algorithms, each built by `make` from its name.
void Append(std::vector<Registered>& out, const std::vector<OptimizerEntry>& entries,
            std::unique_ptr<Optimizer> (*make)(const std::string&, const OptionValues&)) {
  for (const auto& entry : entries) {
    out.push_back({entry, [name = entry.name, make](const OptionValues& settings) {
                     return make(name, settings);
                   }});
  }
}

const std::vector<Registered>& Table() {
  static const std::vector<Registered> all = [] {
    std::vector<Registered> out = {
        Register<Ssga>(
            "ssga",
            "GALib steady-state GA (the paper's): roulette, uniform crossover, Gaussian mutation",
            SsgaFields()),
        Register<Cmaes>("cmaes",
                        "CMA-ES, Hansen's tutorial defaults, mirrored box, optional IPOP restarts",
                        CmaesFields()),
        Register<Xnes>("xnes",
                       "exponential NES (Glasmachers 2010): full shape, rank utilities summing to "
                       "zero, mirrored box",
                       XnesFields()),
        Register<Snes>("snes",
                       "separable NES (Schaul 2011): per-coordinate step sizes, rank utilities, "
                       "mirrored box",
                       SnesFields()),
    };
    // crs2 and isres: two rows of the NLopt catalogue with gaitopt's populations.
    Append(out, GaitoptNloptEntries(), MakeNloptOptimizer);
    out.push_back(Register<CeresRefine>(
        "ceres", "Ceres L-BFGS line search, central differences, sine-mapped box", CeresFields()));
    out.push_back(Register<RandomSearch>(
        "random", "uniform random search: the floor every optimizer must beat",
        RandomSearchFields()));
    out.push_back(Register<Corners>(
        "corners",
        "(1+lambda) EA on the box's corners (bit flips), then clamped Gaussian refinement: the "
        "landscape's baseline",
        CornersFields()));
    // The two families of foreign algorithms, each one adapter with one table.
    Append(out, PagmoEntries(), MakePagmoOptimizer);
    Append(out, NloptEntries(), MakeNloptOptimizer);
    return out;
  }();
  return all;
}

std::deque<Registered>& UserTable();

std::string KnownNames() {
  std::string known;
  for (const auto& r : Table()) known += (known.empty() ? "" : ", ") + r.entry.name;
  for (const auto& r : UserTable()) known += (known.empty() ? "" : ", ") + r.entry.name;
  return known + " (or A>B to chain two)";
}

// The optimizers registered from outside (RegisterOptimizer), in registration order.
std::mutex& UserMutex() {
  static std::mutex m;
  return m;
}
// A deque: a registration never moves the entries that Find has handed out.
std::deque<Registered>& UserTable() {
  static std::deque<Registered> user;
  return user;
}

const Registered& Find(const std::string& name) {
  for (const auto& r : Table())
    if (r.entry.name == name) return r;
  {
    std::lock_guard<std::mutex> lock(UserMutex());
    for (const auto& r : UserTable())
      if (r.entry.name == name) return r;
  }
  std::vector<std::string> names;
  for (const auto& r : Table()) names.push_back(r.entry.name);
  for (const auto& r : UserTable()) names.push_back(r.entry.name);
  throw objective::InputError("unknown optimizer '" + name + "'" +
                              objective::DidYouMean(name, names) + ": expected one of " +
                              KnownNames());
}

}  // namespace

std::vector<OptimizerEntry> Registry() {
  // A copy taken under the lock: a registration on another thread never changes what a caller
  // holds.
  std::vector<OptimizerEntry> entries;
  for (const auto& r : Table()) entries.push_back(r.entry);
  std::lock_guard<std::mutex> lock(UserMutex());
  for (const auto& r : UserTable()) entries.push_back(r.entry);
  return entries;
}

void RegisterOptimizer(OptimizerEntry entry, OptimizerFactory make) {
  const std::string& name = entry.name;
  if (name.empty() || name[0] == '.' ||
      name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") !=
          std::string::npos) {
    throw objective::InputError("optimizer", name, "letters, digits, '_', '-' and '.'",
                                "optimizer name '" + name +
                                    "' is invalid: expected letters, digits, '_', '-' and '.' "
                                    "(not first)");
  }
  if (!make) throw objective::InputError("optimizer '" + name + "' has no factory");
  std::lock_guard<std::mutex> lock(UserMutex());
  bool taken = name == "chain";
  for (const auto& r : Table()) taken = taken || r.entry.name == name;
  for (const auto& r : UserTable()) taken = taken || r.entry.name == name;
  if (taken) {
    throw objective::InputError("optimizer", name, "a new name",
                                "optimizer name '" + name + "' is taken: expected a new name");
  }
  UserTable().push_back({std::move(entry), std::move(make)});
}

std::vector<OptionDoc> ChainOptionDocs() { return Docs(ChainFields()); }

std::unique_ptr<Optimizer> MakeOptimizer(const std::string& spec, const OptionValues& settings) {
  const auto gt = spec.find('>');
  if (gt == std::string::npos) return Find(spec).make(settings);
  const std::string first = spec.substr(0, gt), second = spec.substr(gt + 1);
  if (second.find('>') != std::string::npos) {
    throw objective::InputError("optimizer '" + spec + "': a chain joins exactly two (A>B)");
  }
  return std::make_unique<Chain>(Find(first).make(settings), Find(second).make(settings),
                                 ApplyFields("chain", ChainFields(), settings));
}

namespace {

bool IsChain(const std::string& runs) { return runs.find('>') != std::string::npos; }

// The prefix of a variant's settings that its base takes in their place: "small." -> "cmaes." for
// a plain base, "v." -> "" for a chain (its keys already name the chain's parts).
std::pair<std::string, std::string> VariantPrefixes(const OptimizerSpec& spec) {
  return {spec.name + ".", IsChain(spec.base) ? "" : spec.base + "."};
}

}  // namespace

OptimizerSpec ParseOptimizerSpec(const std::string& item) {
  const auto eq = item.find('=');
  if (eq == std::string::npos) return {item, ""};
  OptimizerSpec spec{item.substr(0, eq), item.substr(eq + 1)};
  auto refuse = [&](const std::string& expected, const std::string& why) {
    return objective::InputError(
        "optimizers", item, expected,
        "optimizers item '" + item + "' " + why + ": expected " + expected);
  };
  const std::string kNameExpected =
      "NAME=BASE with NAME of letters, digits, '_', '-' and '.' (not first) that no optimizer has";
  const std::string& name = spec.name;
  if (name.empty() || name[0] == '.' ||
      name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") !=
          std::string::npos) {
    throw refuse(kNameExpected, "names a variant '" + name + "' that is not a valid name");
  }
  if (spec.base.empty()) throw refuse("NAME=BASE with BASE an optimizer or A>B", "has no base");
  if (spec.base.find('=') != std::string::npos)
    throw refuse("NAME=BASE with BASE an optimizer or A>B", "has a variant as its base");
  bool taken = name == "chain";
  std::lock_guard<std::mutex> lock(UserMutex());
  auto clashes = [&](const std::string& other) {
    return other == name || other.rfind(name + ".", 0) == 0;
  };
  for (const auto& r : Table()) taken = taken || clashes(r.entry.name);
  for (const auto& r : UserTable()) taken = taken || clashes(r.entry.name);
  if (taken) {
    throw refuse(kNameExpected, "gives its variant the name '" + name +
                                    "', which is an optimizer's (or starts their names)");
  }
  return spec;
}

std::vector<std::string> OptimizerNames(const std::vector<std::string>& items) {
  std::vector<std::string> names;
  for (const auto& item : items) names.push_back(ParseOptimizerSpec(item).name);
  return names;
}

OptionValues SettingsFor(const OptimizerSpec& spec, const OptionValues& settings) {
  if (!spec.IsVariant()) return settings;
  const auto [mine, theirs] = VariantPrefixes(spec);
  OptionValues out;
  for (const auto& [key, value] : settings)
    if (key.rfind(mine, 0) == 0) out.emplace_back(theirs + key.substr(mine.size()), value);
  return out;
}

OptionValues RecordedOptions(const OptimizerSpec& spec, const OptionValues& options) {
  if (!spec.IsVariant()) return options;
  const auto [mine, theirs] = VariantPrefixes(spec);
  OptionValues out;
  for (const auto& [key, value] : options) {
    const bool ours = key.rfind(theirs, 0) == 0;
    out.emplace_back(mine + (ours ? key.substr(theirs.size()) : key), value);
  }
  return out;
}

std::unique_ptr<Optimizer> MakeOptimizer(const OptimizerSpec& spec, const OptionValues& settings) {
  if (!spec.IsVariant()) return MakeOptimizer(spec.name, settings);
  try {
    return MakeOptimizer(spec.base, SettingsFor(spec, settings));
  } catch (const objective::InputError& e) {
    // An error of one of the variant's options: said with the variant's key.
    const auto [mine, theirs] = VariantPrefixes(spec);
    const std::string field = e.field();
    if (field.empty() || field.rfind(theirs, 0) != 0 || field.find('.') == std::string::npos) throw;
    const std::string renamed = mine + field.substr(theirs.size());
    const std::string message = e.what();
    std::string text = message;
    for (size_t at = text.find(field); at != std::string::npos;
         at = text.find(field, at + renamed.size()))
      text.replace(at, field.size(), renamed);
    throw objective::InputError(renamed, e.value(), e.expected(), text);
  }
}

void CheckOptimizerSettings(const std::vector<std::string>& specs, const OptionValues& settings,
                            std::optional<int> dimension,
                            std::optional<std::pair<std::string, int>> objective) {
  // "pagmo.sga.gen" belongs to "pagmo.sga": names may hold dots, so match whole prefixes.
  auto owns = [](const std::string& name, const std::string& key) {
    return key.rfind(name + ".", 0) == 0;
  };
  for (const auto& [key, value] : settings) {
    bool used = false;
    for (const auto& item : specs) {
      const OptimizerSpec parsed = ParseOptimizerSpec(item);
      if (parsed.IsVariant()) {
        used = used || owns(parsed.name, key);
        continue;
      }
      const std::string& spec = parsed.name;
      const auto gt = spec.find('>');
      if (gt == std::string::npos ? owns(spec, key)
                                  : owns("chain", key) || owns(spec.substr(0, gt), key) ||
                                        owns(spec.substr(gt + 1), key)) {
        used = true;
      }
    }
    if (!used) {
      std::string names;
      for (const auto& s : specs) names += (names.empty() ? "" : ", ") + s;
      throw objective::InputError("setting '" + key + "' names no optimizer of this run (" + names +
                                  "); keys start with sim., objective., or an optimizer's name");
    }
  }
  for (const auto& item : specs) {
    // validates keys and values
    const auto optimizer = MakeOptimizer(ParseOptimizerSpec(item), settings);
    if (objective) {
      if (auto problem = ObjectivesError(*optimizer, objective->first, objective->second))
        throw objective::InputError(*problem);
    }
    if (!dimension) continue;
    if (auto problem = optimizer->CheckDimension(*dimension)) throw objective::InputError(*problem);
  }
}

}  // namespace gaitopt::optimizers
