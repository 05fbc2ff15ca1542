#include "optimizers/nlopt_catalogue.hpp"

#include <cstring>
#include <stdexcept>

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

// Whether this NLopt was built with the algorithm (Debian's lacks AGS).
bool Built(const NloptRow& row) {
  return std::strstr(nlopt::algorithm_name(row.algorithm), "NOT COMPILED") == nullptr;
}

// The derivative-free local algorithms that may serve MLSL and AUGLAG.
std::optional<nlopt::algorithm> ParseLocal(const std::string& text) {
  for (const auto& row : Table())
    if (text == row.name && text.rfind("LN_", 0) == 0) return row.algorithm;
  return std::nullopt;
}

OptionField<NloptOptions> LocalField() {
  std::string choices;
  for (const auto& row : Table())
    if (std::string(row.name).rfind("LN_", 0) == 0)
      choices += (choices.empty() ? "" : ", ") + std::string(row.name);
  const std::string range = "one of " + choices;
  return {"local", "subsidiary local algorithm", range,
          [](const NloptOptions& o) { return o.local; },
          [range](NloptOptions& o, const std::string& text) -> std::optional<std::string> {
            if (!ParseLocal(text)) return "'" + text + "' is invalid: expected " + range;
            o.local = text;
            return std::nullopt;
          }};
}

// The fields a row uses.
std::vector<OptionField<NloptOptions>> Fields(const NloptRow& row) {
  std::vector<OptionField<NloptOptions>> fields;
  if (row.uses & kPopulation) {
    fields.push_back(AutoIntField<NloptOptions>("population", "population (auto: NLopt's default)",
                                                &NloptOptions::population, 1, 10000000));
  }
  if (row.uses & kXtol) {
    fields.push_back(RealField<NloptOptions>(
        "xtol_rel", "relative x tolerance; when it is met the runner restarts (0: off)",
        &NloptOptions::xtol_rel, 0, 1, false, true));
  }
  if (row.uses & kLocal) {
    fields.push_back(LocalField());
    fields.push_back(RealField<NloptOptions>("local_xtol_rel",
                                             "relative x tolerance ending each local search",
                                             &NloptOptions::local_xtol_rel, 0, 1, true, true));
  }
  return fields;
}

// One adapter for every row.
class NloptOptimizer : public Optimizer {
 public:
  NloptOptimizer(const NloptRow& row, NloptOptions options) : row_(row), options_(options) {}
  std::string Name() const override { return std::string("nlopt.") + row_.name; }
  OptionValues Options() const override { return FieldValues(Name(), Fields(row_), options_); }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override {
    NloptSetup setup;
    setup.algorithm = row_.algorithm;
    setup.population = options_.population.value_or(0);
    setup.native_constraints = row_.native_constraints && problem.NumConstraints() > 0;
    setup.xtol_rel = options_.xtol_rel;
    if (row_.uses & kLocal) {
      setup.local = ParseLocal(options_.local);
      setup.local_xtol_rel = options_.local_xtol_rel;
    }
    return RunNlopt(setup, problem, context);
  }

 private:
  const NloptRow& row_;
  NloptOptions options_;
};

const NloptRow& FindRow(const std::string& name) {
  for (const auto& row : Table())
    if (Built(row) && "nlopt." + std::string(row.name) == name) return row;
  throw std::invalid_argument("unknown optimizer '" + name + "'");
}

}  // namespace

const std::vector<OptimizerEntry>& NloptEntries() {
  static const std::vector<OptimizerEntry> entries = [] {
    std::vector<OptimizerEntry> out;
    const NloptOptions defaults;
    for (const auto& row : Table()) {
      if (!Built(row)) continue;
      OptimizerEntry e;
      e.name = "nlopt." + std::string(row.name);
      e.summary =
          std::string("NLopt ") + row.summary +
          (row.native_constraints ? "; height constraint native" : "; penalized constraint");
      for (const auto& f : Fields(row))
        e.options.push_back({f.key, f.get(defaults), f.range, f.description});
      out.push_back(std::move(e));
    }
    return out;
  }();
  return entries;
}

std::unique_ptr<Optimizer> MakeNloptOptimizer(const std::string& name,
                                              const OptionValues& settings) {
  const NloptRow& row = FindRow(name);
  const NloptOptions options = ApplyFields(name, Fields(row), settings);
  return std::make_unique<NloptOptimizer>(row, options);
}

}  // namespace gaitopt::optimizers
