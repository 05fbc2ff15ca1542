#include "optimizers/nlopt_catalogue.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "objective/input_error.hpp"
#include "optimizers/nlopt_runner.hpp"

namespace gaitopt::optimizers {
namespace {

// What a catalogue algorithm takes besides the objective.
enum Uses : unsigned { kNothing = 0, kPopulation = 1, kLocal = 2, kXtol = 4 };

// One NLopt algorithm as gaitopt runs it.
struct NloptRow {
  const char* name;
  nlopt::algorithm algorithm;
  // Whether NLopt gets the height constraint natively (else the penalized value).
  bool native_constraints;
  unsigned uses;
  const char* summary;
};

const std::vector<NloptRow>& Table() {
  static const std::vector<NloptRow> table = {
      {"GN_DIRECT", nlopt::GN_DIRECT, false, kNothing, "DIRECT (Jones), deterministic"},
      {"GN_DIRECT_L", nlopt::GN_DIRECT_L, false, kNothing,
       "DIRECT-L (Gablonsky), locally biased, deterministic"},
      {"GN_DIRECT_L_RAND", nlopt::GN_DIRECT_L_RAND, false, kNothing,
       "DIRECT-L with randomized tie-breaking"},
      {"GN_DIRECT_NOSCAL", nlopt::GN_DIRECT_NOSCAL, false, kNothing,
       "DIRECT without rescaling to a unit cube, deterministic"},
      {"GN_DIRECT_L_NOSCAL", nlopt::GN_DIRECT_L_NOSCAL, false, kNothing,
       "DIRECT-L without rescaling, deterministic"},
      {"GN_DIRECT_L_RAND_NOSCAL", nlopt::GN_DIRECT_L_RAND_NOSCAL, false, kNothing,
       "randomized DIRECT-L without rescaling"},
      {"GN_ORIG_DIRECT", nlopt::GN_ORIG_DIRECT, true, kNothing,
       "Gablonsky's original DIRECT code, deterministic"},
      {"GN_ORIG_DIRECT_L", nlopt::GN_ORIG_DIRECT_L, true, kNothing,
       "Gablonsky's original DIRECT-L code, deterministic"},
      {"GN_CRS2_LM", nlopt::GN_CRS2_LM, false, kPopulation,
       "controlled random search with local mutation (NLopt's population; see also crs2)"},
      {"GN_ISRES", nlopt::GN_ISRES, true, kPopulation,
       "improved stochastic ranking evolution strategy (NLopt's population; see also isres)"},
      {"GN_ESCH", nlopt::GN_ESCH, false, kPopulation,
       "ESCH evolutionary algorithm (da Silva Santos)"},
      {"GN_MLSL", nlopt::GN_MLSL, false, kPopulation | kLocal,
       "multi-level single-linkage, pseudo-random starts, local searches by `local`"},
      {"GN_MLSL_LDS", nlopt::GN_MLSL_LDS, false, kPopulation | kLocal,
       "multi-level single-linkage, Sobol low-discrepancy starts, local searches by `local`"},
      {"GN_AGS", nlopt::GN_AGS, true, kNothing, "AGS (Sergeyev), n <= 10"},
      {"LN_COBYLA", nlopt::LN_COBYLA, true, kXtol, "COBYLA (Powell), linear approximations"},
      {"LN_BOBYQA", nlopt::LN_BOBYQA, false, kXtol, "BOBYQA (Powell), bounded quadratic models"},
      {"LN_NEWUOA", nlopt::LN_NEWUOA, false, kXtol,
       "NEWUOA (Powell), quadratic models, unbounded (points clamped into the box)"},
      {"LN_NEWUOA_BOUND", nlopt::LN_NEWUOA_BOUND, false, kXtol,
       "NEWUOA with NLopt's bound constraints"},
      {"LN_PRAXIS", nlopt::LN_PRAXIS, false, kXtol, "PRAXIS (Brent), principal axis"},
      {"LN_NELDERMEAD", nlopt::LN_NELDERMEAD, false, kXtol, "Nelder-Mead simplex"},
      {"LN_SBPLX", nlopt::LN_SBPLX, false, kXtol, "Subplex (Rowan), Nelder-Mead on subspaces"},
      {"AUGLAG", nlopt::AUGLAG, true, kLocal,
       "augmented Lagrangian: the constraint folded in, subproblems solved by `local`"},
  };
  return table;
}

// A catalogue row run under a gaitopt name with gaitopt's population.
struct GaitoptRow {
  const char* name;
  // The catalogue row (NLopt's name) it runs.
  const char* algorithm;
  const char* summary;
  // Auto population: min(per_dimension (n + 1), budget / budget_share), never below n + 1.
  long per_dimension;
  long budget_share;
};

// crs2 and isres: NLopt's 10 (n + 1) and 20 (n + 1) would spend most of a 1,000 budget at n = 65
// on the initial sample, so the budget caps them (at least 80 % of it left to iterations for
// CRS2, at least 10 generations for ISRES).
const std::vector<GaitoptRow>& GaitoptTable() {
  static const std::vector<GaitoptRow> table = {
      {"crs2", "GN_CRS2_LM", "NLopt GN_CRS2_LM controlled random search (penalized constraint)", 10,
       5},
      {"isres", "GN_ISRES", "NLopt GN_ISRES evolution strategy with native inequality constraint",
       20, 10},
  };
  return table;
}

// Whether this NLopt was built with the algorithm (Debian's lacks AGS).
bool Built(const NloptRow& row) {
  return std::strstr(nlopt::algorithm_name(row.algorithm), "NOT COMPILED") == nullptr;
}

const NloptRow& CatalogueRow(const std::string& nlopt_name) {
  for (const auto& row : Table())
    if (nlopt_name == row.name) return row;
  throw std::logic_error("NLopt catalogue has no " + nlopt_name);
}

// The derivative-free local algorithms that may serve MLSL and AUGLAG.
std::vector<std::string> LocalNames() {
  std::vector<std::string> names;
  for (const auto& row : Table())
    if (std::string(row.name).rfind("LN_", 0) == 0) names.push_back(row.name);
  return names;
}

nlopt::algorithm ParseLocal(const std::string& text) {
  for (const auto& row : Table())
    if (text == row.name && text.rfind("LN_", 0) == 0) return row.algorithm;
  throw std::logic_error("NLopt local algorithm '" + text + "' passed validation");
}

OptionField<NloptOptions> PopulationField() {
  return AutoIntField<NloptOptions>("population", "population (auto: NLopt's default)",
                                    &NloptOptions::population, 1, 10000000);
}
OptionField<NloptOptions> XtolField() {
  return RealField<NloptOptions>(
      "xtol_rel", "relative x tolerance; when it is met the runner restarts (0: off)",
      &NloptOptions::xtol_rel, 0, 1, false, true);
}
OptionField<NloptOptions> LocalField() {
  return ChoiceField<NloptOptions>("local", "subsidiary local algorithm", &NloptOptions::local,
                                   LocalNames());
}
OptionField<NloptOptions> LocalXtolField() {
  return RealField<NloptOptions>("local_xtol_rel", "relative x tolerance ending each local search",
                                 &NloptOptions::local_xtol_rel, 0, 1, true, true);
}

// The fields a row uses (a gaitopt row: its population only).
std::vector<OptionField<NloptOptions>> Fields(const NloptRow& row, const GaitoptRow* gaitopt) {
  if (gaitopt) {
    const std::string per = std::to_string(gaitopt->per_dimension);
    const std::string share = std::to_string(gaitopt->budget_share);
    return {AutoIntField<NloptOptions>(
        "population", "population (auto: min(" + per + "(n+1), budget/" + share + "), >= n+1)",
        &NloptOptions::population, 2, 10000000)};
  }
  std::vector<OptionField<NloptOptions>> fields;
  if (row.uses & kPopulation) fields.push_back(PopulationField());
  if (row.uses & kXtol) fields.push_back(XtolField());
  if (row.uses & kLocal) {
    fields.push_back(LocalField());
    fields.push_back(LocalXtolField());
  }
  return fields;
}

// The population a run of dimension n and this budget uses; 0: NLopt's default.
int Population(const NloptOptions& options, const GaitoptRow* gaitopt, int n, long budget) {
  if (options.population || !gaitopt) return options.population.value_or(0);
  return static_cast<int>(std::max<long>(
      n + 1, std::min<long>(gaitopt->per_dimension * (n + 1), budget / gaitopt->budget_share)));
}

// One adapter for every row, under its catalogue name or a gaitopt name.
class NloptOptimizer : public Optimizer {
 public:
  NloptOptimizer(const NloptRow& row, const GaitoptRow* gaitopt, NloptOptions options)
      : row_(row), gaitopt_(gaitopt), options_(CheckedOptions(options)) {}
  std::string Name() const override {
    return gaitopt_ ? gaitopt_->name : std::string("nlopt.") + row_.name;
  }
  OptionValues Options() const override {
    return FieldValues(Name(), Fields(row_, gaitopt_), options_);
  }
  std::optional<long> InitialSampleSize(int dimension, long budget) const override {
    if (!gaitopt_) return std::nullopt;
    return Population(options_, gaitopt_, dimension, budget);
  }
  // CRS2 needs a simplex: at least n + 1 points (NLopt refuses fewer).
  std::optional<std::string> CheckDimension(int dimension) const override {
    if (row_.algorithm != nlopt::GN_CRS2_LM || !options_.population ||
        *options_.population >= dimension + 1) {
      return std::nullopt;
    }
    const std::string minimum = std::to_string(dimension + 1);
    return Name() + ".population = " + std::to_string(*options_.population) +
           " < n + 1 = " + minimum + " (n = " + std::to_string(dimension) +
           ", the problem's dimension): expected auto or an integer >= " + minimum +
           ", the simplex CRS2 needs";
  }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override {
    NloptSetup setup;
    setup.algorithm = row_.algorithm;
    setup.population = Population(options_, gaitopt_, problem.Dimension(), problem.Remaining());
    setup.native_constraints = row_.native_constraints && problem.NumConstraints() > 0;
    // Catalogue rows pass xtol_rel (its default where the row does not list it; DIRECT, CRS2,
    // ISRES, ... may then stop and restart); crs2 and isres run without one.
    if (!gaitopt_) setup.xtol_rel = options_.xtol_rel;
    if (row_.uses & kLocal) {
      setup.local = ParseLocal(options_.local);
      setup.local_xtol_rel = options_.local_xtol_rel;
    }
    return RunNlopt(setup, problem, context);
  }

 private:
  const NloptRow& row_;
  // Set for crs2 and isres.
  const GaitoptRow* gaitopt_;
  NloptOptions options_;
};

OptimizerEntry Entry(const std::string& name, const std::string& summary,
                     const std::vector<OptionField<NloptOptions>>& fields) {
  OptimizerEntry e{name, summary, {}};
  const NloptOptions defaults;
  for (const auto& f : fields)
    e.options.push_back({f.key, f.get(defaults), f.range, f.description});
  return e;
}

}  // namespace

std::optional<objective::InputError> NloptOptions::Validate() const {
  return ValidateFields("", {PopulationField(), XtolField(), LocalField(), LocalXtolField()},
                        *this);
}

const std::vector<OptimizerEntry>& NloptEntries() {
  static const std::vector<OptimizerEntry> entries = [] {
    std::vector<OptimizerEntry> out;
    for (const auto& row : Table()) {
      if (!Built(row)) continue;
      out.push_back(Entry(
          "nlopt." + std::string(row.name),
          std::string("NLopt ") + row.summary +
              (row.native_constraints ? "; height constraint native" : "; penalized constraint"),
          Fields(row, nullptr)));
    }
    return out;
  }();
  return entries;
}

const std::vector<OptimizerEntry>& GaitoptNloptEntries() {
  static const std::vector<OptimizerEntry> entries = [] {
    std::vector<OptimizerEntry> out;
    for (const auto& g : GaitoptTable())
      out.push_back(Entry(g.name, g.summary, Fields(CatalogueRow(g.algorithm), &g)));
    return out;
  }();
  return entries;
}

std::unique_ptr<Optimizer> MakeNloptOptimizer(const std::string& name,
                                              const OptionValues& settings) {
  for (const auto& g : GaitoptTable()) {
    if (name != g.name) continue;
    const NloptRow& row = CatalogueRow(g.algorithm);
    return std::make_unique<NloptOptimizer>(row, &g, ApplyFields(name, Fields(row, &g), settings));
  }
  for (const auto& row : Table()) {
    if (!Built(row) || "nlopt." + std::string(row.name) != name) continue;
    return std::make_unique<NloptOptimizer>(row, nullptr,
                                            ApplyFields(name, Fields(row, nullptr), settings));
  }
  throw objective::InputError("unknown optimizer '" + name + "'");
}

}  // namespace gaitopt::optimizers
