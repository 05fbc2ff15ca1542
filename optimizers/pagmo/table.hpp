// The table of pagmo2 algorithms that the one adapter (algorithms.cpp) runs: one row each, with
// its options declared as OptionFields over PagmoOptions. Private: it needs pagmo's headers.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <pagmo/algorithm.hpp>
#include <string>
#include <variant>
#include <vector>

#include "objective/input_error.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers::pagmo_table {

// The largest value of pagmo's unsigned options (gen, impstop, ...).
constexpr long kMaxUnsigned = 4000000000L;

struct PagmoRow;

// One option's value: real, auto real, unsigned, auto unsigned, flag, choice, unsigned list.
using PagmoValue = std::variant<double, std::optional<double>, unsigned, std::optional<unsigned>,
                                bool, std::string, std::vector<unsigned>>;

// The options of one pagmo algorithm, by pagmo's names (every key of its row present).
struct PagmoOptions {
  // The algorithm these options are for.
  const PagmoRow* row = nullptr;
  std::map<std::string, PagmoValue> values;

  // The value of `key`, of the type its field declares.
  template <typename T>
  const T& Get(const std::string& key) const {
    return std::get<T>(values.at(key));
  }
  double Real(const std::string& key) const { return Get<double>(key); }
  // pagmo's -1 for auto.
  double AutoReal(const std::string& key) const {
    return Get<std::optional<double>>(key).value_or(-1.0);
  }
  unsigned Unsigned(const std::string& key) const { return Get<unsigned>(key); }
  bool Bool(const std::string& key) const { return Get<bool>(key); }
  const std::string& Text(const std::string& key) const { return Get<std::string>(key); }
  const std::vector<unsigned>& UnsignedList(const std::string& key) const {
    return Get<std::vector<unsigned>>(key);
  }

  // The row's own check (e.g. gaco's ker <= population), then pagmo's constructor's checks of
  // options that depend on each other; the first problem in words, or nullopt.
  std::optional<objective::InputError> Validate() const;
};

// One option of a row: its field and its default.
struct PagmoOption {
  OptionField<PagmoOptions> field;
  PagmoValue default_value;
};

// Evaluations one generation costs at least, to size `gen` when it is auto.
enum class GenerationCost { kPopulation, kTwicePopulation, kOne };

// The numbers of objectives a row's algorithm takes.
enum class RowObjectives { kOne, kTwo, kOneOrTwo };

// One pagmo algorithm: how gaitopt runs it.
struct PagmoRow {
  std::string name, summary;
  // Whether pagmo gets the height constraint natively (else the penalized value).
  bool native_constraints = false;
  // Population: default (nullopt: auto, 4 + floor(3 ln n)) and minimum.
  std::optional<int> population;
  int min_population = 1;
  // The option that bounds one evolve call ("gen", "max_fevals"; "" when none) and what a
  // generation costs; auto sizes it for the whole remaining budget.
  std::string gen_key = "gen";
  GenerationCost cost = GenerationCost::kPopulation;
  // pagmo's options (the population, gaitopt's, comes first in Options(), see Fields()).
  std::vector<PagmoOption> options;
  // The algorithm for these options with the given seed and generations per evolve call.
  std::function<pagmo::algorithm(const PagmoOptions&, unsigned seed, unsigned gen)> make;
  // A check across options that pagmo's constructor does not make; nullopt when they fit.
  std::function<std::optional<std::string>(const PagmoOptions&)> check;
  // Single-objective (the default), two objectives (nsga2, moead, nspso, maco; unconstrained in
  // pagmo, so always given the penalized objectives) or either (ihs).
  RowObjectives objectives = RowObjectives::kOne;
};

// Every row, in `gaitopt list` order.
const std::vector<PagmoRow>& Table();

// The row's options with gaitopt's population first.
std::vector<PagmoOption> AllOptions(const PagmoRow& row);
// Their fields (for ApplyFields, FieldValues).
std::vector<OptionField<PagmoOptions>> Fields(const PagmoRow& row);
// Every option of the row at its default.
PagmoOptions Defaults(const PagmoRow& row);

}  // namespace gaitopt::optimizers::pagmo_table
