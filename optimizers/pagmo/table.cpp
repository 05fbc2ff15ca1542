#include "optimizers/pagmo/table.hpp"

#include <limits>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/maco.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/nspso.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <stdexcept>
#include <utility>

namespace gaitopt::optimizers::pagmo_table {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The slot of `key` in PagmoOptions, holding a T.
template <typename T>
FieldSlot<PagmoOptions, T> Slot(const std::string& key) {
  return {[key](const PagmoOptions& o) { return o.Get<T>(key); },
          [key](PagmoOptions& o, T v) {
            o.values[key] = PagmoValue(std::in_place_type<T>, std::move(v));
          }};
}

// A real option in [lo, hi] (open ends when asked).
PagmoOption Real(const std::string& key, double def, double lo, double hi, std::string description,
                 bool lo_open = false, bool hi_open = false) {
  return {RealField<PagmoOptions>(key, std::move(description), Slot<double>(key), lo, hi, lo_open,
                                  hi_open),
          def};
}

// A real option whose pagmo default -1 means "derived by pagmo": spelled auto here.
PagmoOption AutoReal(const std::string& key, double lo, double hi, std::string description,
                     bool lo_open = false) {
  return {AutoRealField<PagmoOptions>(key, std::move(description), Slot<std::optional<double>>(key),
                                      lo, hi, lo_open),
          std::optional<double>()};
}

// An unsigned option in [lo, hi].
PagmoOption Unsigned(const std::string& key, long def, long lo, long hi, std::string description) {
  return {
      IntField<PagmoOptions, unsigned>(key, std::move(description), Slot<unsigned>(key), lo, hi),
      static_cast<unsigned>(def)};
}

// An unsigned option in [lo, hi] or auto (sized by gaitopt, see the description).
PagmoOption AutoUnsigned(const std::string& key, long lo, long hi, std::string description) {
  return {AutoIntField<PagmoOptions, unsigned>(key, std::move(description),
                                               Slot<std::optional<unsigned>>(key), lo, hi),
          std::optional<unsigned>()};
}

PagmoOption Bool(const std::string& key, bool def, std::string description) {
  return {BoolField<PagmoOptions>(key, std::move(description), Slot<bool>(key)), def};
}

PagmoOption Choice(const std::string& key, const std::string& def, std::vector<std::string> choices,
                   std::string description) {
  return {ChoiceField<PagmoOptions>(key, std::move(description), Slot<std::string>(key),
                                    std::move(choices)),
          def};
}

// A non-empty comma-separated list of integers in [lo, hi].
PagmoOption UnsignedList(const std::string& key, const std::vector<unsigned>& def, long lo, long hi,
                         std::string description) {
  return {UnsignedListField<PagmoOptions>(key, std::move(description),
                                          Slot<std::vector<unsigned>>(key), lo, hi),
          def};
}

PagmoOption Gen(const char* per) {
  return AutoUnsigned("gen", 1, kMaxUnsigned,
                      std::string("generations per evolve call (pagmo's default 1); auto: enough "
                                  "for the remaining budget (") +
                          per + " evaluations each), so one call spends it");
}
PagmoOption Ftol() {
  return Real("ftol", 1e-6, 0, kInf, "stop (then restart) when the fitness spread is below this");
}
PagmoOption Xtol() {
  return Real("xtol", 1e-6, 0, kInf, "stop (then restart) when the decision spread is below this");
}
PagmoOption Memory() { return Bool("memory", false, "keep the adapted state across evolve calls"); }
std::vector<PagmoOption> PsoOptions() {
  return {Gen("population"),
          Real("omega", 0.7298, 0, 1, "inertia weight (or constriction factor)"),
          Real("eta1", 2.05, 0, 4, "social component"),
          Real("eta2", 2.05, 0, 4, "cognitive component"),
          Real("max_vel", 0.5, 0, 1, "maximum velocity, fraction of the box width", true),
          Unsigned("variant", 5, 1, 6, "pagmo's PSO variant (5: FIPS-like canonical)"),
          Unsigned("neighb_type", 2, 1, 4,
                   "swarm topology: 1 gbest, 2 lbest, 3 Von Neumann, 4 "
                   "adaptive random"),
          Unsigned("neighb_param", 4, 1, 1000000, "neighbourhood size (lbest, adaptive random)"),
          Memory()};
}

}  // namespace

const std::vector<PagmoRow>& Table() {
  static const std::vector<PagmoRow> table = {
      {"sga",
       "pagmo simple genetic algorithm (tournament, exponential crossover, polynomial mutation)",
       false,
       20,
       2,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population"), Real("cr", 0.9, 0, 1, "crossover probability"),
        Real("eta_c", 1.0, 1, 100, "SBX distribution index"),
        Real("m", 0.02, 0, 1, "mutation probability"),
        Real("param_m", 1.0, 0, 100,
             "mutation parameter: polynomial distribution index in [1, 100], gaussian sigma in "
             "[0, 1]"),
        Unsigned("param_s", 2, 1, 1000000, "tournament size, or the truncation count"),
        Choice("crossover", "exponential", {"exponential", "binomial", "single", "sbx"},
               "crossover operator"),
        Choice("mutation", "polynomial", {"uniform", "gaussian", "polynomial"},
               "mutation operator"),
        Choice("selection", "tournament", {"tournament", "truncated"}, "selection operator")},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::sga(gen, v.Real("cr"), v.Real("eta_c"), v.Real("m"),
                                            v.Real("param_m"), v.Unsigned("param_s"),
                                            v.Text("crossover"), v.Text("mutation"),
                                            v.Text("selection"), seed));
       },
       /*check=*/nullptr},
      {"de",
       "pagmo differential evolution (Storn and Price), 10 variants",
       false,
       20,
       5,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population"), Real("F", 0.8, 0, 1, "weight coefficient"),
        Real("CR", 0.9, 0, 1, "crossover probability"),
        Unsigned("variant", 2, 1, 10, "mutation variant (2: rand/1/exp)"), Ftol(), Xtol()},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::de(gen, v.Real("F"), v.Real("CR"), v.Unsigned("variant"),
                                           v.Real("ftol"), v.Real("xtol"), seed));
       },
       /*check=*/nullptr},
      {"sade",
       "pagmo self-adaptive DE (jDE / iDE adaptation of F and CR)",
       false,
       20,
       7,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population"), Unsigned("variant", 2, 1, 18, "mutation variant"),
        Unsigned("variant_adptv", 1, 1, 2, "adaptation scheme: 1 jDE, 2 iDE"), Ftol(), Xtol(),
        Memory()},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::sade(gen, v.Unsigned("variant"),
                                             v.Unsigned("variant_adptv"), v.Real("ftol"),
                                             v.Real("xtol"), v.Bool("memory"), seed));
       },
       /*check=*/nullptr},
      {"de1220",
       "pagmo DE with self-adaptive variant choice (pDE)",
       false,
       20,
       7,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population"),
        UnsignedList("allowed_variants", pagmo::de1220_statics<void>::allowed_variants, 1, 18,
                     "mutation variants to adapt between"),
        Unsigned("variant_adptv", 1, 1, 2, "adaptation scheme: 1 jDE, 2 iDE"), Ftol(), Xtol(),
        Memory()},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::de1220(gen, v.UnsignedList("allowed_variants"),
                                               v.Unsigned("variant_adptv"), v.Real("ftol"),
                                               v.Real("xtol"), v.Bool("memory"), seed));
       },
       /*check=*/nullptr},
      {"pso", "pagmo particle swarm optimization", false, 20, 2, "gen", GenerationCost::kPopulation,
       PsoOptions(),
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::pso(gen, v.Real("omega"), v.Real("eta1"), v.Real("eta2"),
                                            v.Real("max_vel"), v.Unsigned("variant"),
                                            v.Unsigned("neighb_type"), v.Unsigned("neighb_param"),
                                            v.Bool("memory"), seed));
       },
       /*check=*/nullptr},
      {"pso_gen", "pagmo generational PSO (a swarm evaluated as one parallel batch)", false, 20, 2,
       "gen", GenerationCost::kPopulation, PsoOptions(),
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         pagmo::pso_gen uda(gen, v.Real("omega"), v.Real("eta1"), v.Real("eta2"), v.Real("max_vel"),
                            v.Unsigned("variant"), v.Unsigned("neighb_type"),
                            v.Unsigned("neighb_param"), v.Bool("memory"), seed);
         uda.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
         return pagmo::algorithm(uda);
       },
       /*check=*/nullptr},
      {"bee_colony",
       "pagmo artificial bee colony (Karaboga)",
       false,
       20,
       2,
       "gen",
       GenerationCost::kTwicePopulation,
       {Gen("2 x population"),
        Unsigned("limit", 20, 1, 1000000, "trials before a food source is abandoned")},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::bee_colony(gen, v.Unsigned("limit"), seed));
       },
       /*check=*/nullptr},
      {"gaco",
       "pagmo extended ant colony optimization (oracle penalty for constraints)",
       true,
       63,
       1,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population"),
        Unsigned("ker", 63, 1, 1000000, "solutions kept in the archive (<= population)"),
        Real("q", 1.0, 0, kInf, "convergence speed"),
        Real("oracle", 0.0, -kInf, kInf, "oracle parameter of the penalty method"),
        Real("acc", 0.01, 0, kInf, "accuracy of the standard deviations"),
        Unsigned("threshold", 1, 1, kMaxUnsigned, "generation from which q is set to 0.01"),
        Unsigned("n_gen_mark", 7, 1, kMaxUnsigned, "convergence speed of the standard deviations"),
        Unsigned("impstop", 100000, 1, kMaxUnsigned,
                 "stop after this many generations without "
                 "improvement"),
        Unsigned("evalstop", 100000, 1, kMaxUnsigned,
                 "stop after this many evaluations without improvement"),
        Real("focus", 0.0, 0, kInf, "focus on the best solution"), Memory()},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         pagmo::gaco uda(gen, v.Unsigned("ker"), v.Real("q"), v.Real("oracle"), v.Real("acc"),
                         v.Unsigned("threshold"), v.Unsigned("n_gen_mark"), v.Unsigned("impstop"),
                         v.Unsigned("evalstop"), v.Real("focus"), v.Bool("memory"), seed);
         uda.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
         return pagmo::algorithm(uda);
       },
       [](const PagmoOptions& v) -> std::optional<std::string> {
         if (v.Unsigned("ker") <= v.Unsigned("population")) return std::nullopt;
         return "pagmo.gaco.ker = " + std::to_string(v.Unsigned("ker")) +
                " exceeds pagmo.gaco.population = " + std::to_string(v.Unsigned("population")) +
                ": expected ker <= population";
       }},
      {"xnes",
       "pagmo exponential natural evolution strategies",
       false,
       std::nullopt,
       4,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population"), AutoReal("eta_mu", 0, 1, "learning rate of the mean", true),
        AutoReal("eta_sigma", 0, 1, "learning rate of the step size", true),
        AutoReal("eta_b", 0, 1, "learning rate of the covariance", true),
        AutoReal("sigma0", 0, 1, "initial step size (auto: pagmo's 0.5-based choice)", true),
        Ftol(), Xtol(), Memory(),
        Bool("force_bounds", false, "clip samples to the box (else gaitopt clamps them)")},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::xnes(gen, v.AutoReal("eta_mu"), v.AutoReal("eta_sigma"),
                                             v.AutoReal("eta_b"), v.AutoReal("sigma0"),
                                             v.Real("ftol"), v.Real("xtol"), v.Bool("memory"),
                                             v.Bool("force_bounds"), seed));
       },
       /*check=*/nullptr},
      {"cmaes",
       "pagmo CMA-ES (Hansen), population = lambda",
       false,
       std::nullopt,
       5,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population"), AutoReal("cc", 0, 1, "backward time horizon of the evolution path"),
        AutoReal("cs", 0, 1, "makes partly up for the small variance loss of the step size"),
        AutoReal("c1", 0, 1, "learning rate of the rank-one update"),
        AutoReal("cmu", 0, 1, "learning rate of the rank-mu update"),
        Real("sigma0", 0.5, 0, 1, "initial step size, in units of the box width", true), Ftol(),
        Xtol(), Memory(),
        Bool("force_bounds", true,
             "keep samples in the box (pagmo's default false lets the search drift out, where "
             "the clamped fitness is flat; 10-D sphere: median 2.0 vs random's 2.7)")},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::cmaes(gen, v.AutoReal("cc"), v.AutoReal("cs"),
                                              v.AutoReal("c1"), v.AutoReal("cmu"), v.Real("sigma0"),
                                              v.Real("ftol"), v.Real("xtol"), v.Bool("memory"),
                                              v.Bool("force_bounds"), seed));
       },
       /*check=*/nullptr},
      {"sea",
       "pagmo (N+1) simple evolutionary algorithm: one mutant of the best per generation",
       false,
       20,
       1,
       "gen",
       GenerationCost::kOne,
       {Gen("1")},
       [](const PagmoOptions&, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::sea(gen, seed));
       },
       /*check=*/nullptr},
      {"simulated_annealing",
       "pagmo Corana's simulated annealing from the population's best",
       false,
       1,
       1,
       "",
       GenerationCost::kOne,
       {Real("Ts", 10.0, 0, kInf, "starting temperature", true),
        Real("Tf", 0.1, 0, kInf, "final temperature (< Ts)", true),
        Unsigned("n_T_adj", 10, 1, 1000000, "temperature adjustments"),
        Unsigned("n_range_adj", 1, 1, 1000000, "range adjustments per temperature"),
        Unsigned("bin_size", 20, 1, 1000000, "moves per range adjustment (x n evaluations)"),
        Real("start_range", 1.0, 0, 1, "starting neighbourhood, fraction of the box", true)},
       [](const PagmoOptions& v, unsigned seed, unsigned) {
         return pagmo::algorithm(pagmo::simulated_annealing(
             v.Real("Ts"), v.Real("Tf"), v.Unsigned("n_T_adj"), v.Unsigned("n_range_adj"),
             v.Unsigned("bin_size"), v.Real("start_range"), seed));
       },
       /*check=*/nullptr},
      {"ihs",
       "pagmo improved harmony search (one evaluation per iteration)",
       true,
       20,
       1,
       "gen",
       GenerationCost::kOne,
       {Gen("1"), Real("phmcr", 0.85, 0, 1, "probability of choosing from the harmony memory"),
        Real("ppar_min", 0.35, 0, 1, "minimum pitch adjustment rate"),
        Real("ppar_max", 0.99, 0, 1, "maximum pitch adjustment rate"),
        Real("bw_min", 1e-5, 0, kInf, "minimum distance bandwidth"),
        Real("bw_max", 1.0, 0, kInf, "maximum distance bandwidth")},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::ihs(gen, v.Real("phmcr"), v.Real("ppar_min"),
                                            v.Real("ppar_max"), v.Real("bw_min"), v.Real("bw_max"),
                                            seed));
       },
       /*check=*/nullptr,
       RowObjectives::kOneOrTwo},
      {"gwo",
       "pagmo grey wolf optimizer",
       false,
       20,
       3,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population")},
       [](const PagmoOptions&, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::gwo(gen, seed));
       },
       /*check=*/nullptr},
      {"compass_search",
       "pagmo compass search from the population's best (deterministic)",
       true,
       1,
       1,
       "max_fevals",
       GenerationCost::kOne,
       {AutoUnsigned("max_fevals", 1, kMaxUnsigned,
                     "evaluations per evolve call (pagmo's default 1); auto: the remaining budget"),
        Real("start_range", 0.1, 0, 1, "starting step, fraction of the box width", true),
        Real("stop_range", 0.01, 0, 1, "stop (then restart) when the step is below this"),
        Real("reduction_coeff", 0.5, 0, 1, "step reduction factor", true, true)},
       [](const PagmoOptions& v, unsigned, unsigned gen) {
         return pagmo::algorithm(pagmo::compass_search(
             gen, v.Real("start_range"), v.Real("stop_range"), v.Real("reduction_coeff")));
       },
       /*check=*/nullptr},
      // Multi-objective (two objectives: gait2's distance and sway).
      {"nsga2",
       "pagmo NSGA-II (Deb): non-dominated sorting and crowding, SBX and polynomial mutation",
       false,
       20,
       8,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population"), Real("cr", 0.95, 0, 1, "crossover probability", false, true),
        Real("eta_c", 10.0, 1, 100, "SBX distribution index", false, true),
        Real("m", 0.01, 0, 1, "mutation probability"),
        Real("eta_m", 50.0, 1, 100, "polynomial mutation distribution index", false, true)},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(
             pagmo::nsga2(gen, v.Real("cr"), v.Real("eta_c"), v.Real("m"), v.Real("eta_m"), seed));
       },
       [](const PagmoOptions& v) -> std::optional<std::string> {
         if (v.Unsigned("population") % 4 == 0) return std::nullopt;
         return "pagmo.nsga2.population = " + std::to_string(v.Unsigned("population")) +
                ": pagmo's NSGA-II needs a multiple of 4 (>= 8)";
       },
       RowObjectives::kTwo},
      {"moead",
       "pagmo MOEA/D-DE (Zhang and Li): decomposition into weighted subproblems, DE operator",
       false,
       40,
       3,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population"),
        Choice("weight_generation", "grid", {"grid", "low discrepancy", "random"},
               "how the weight vectors are generated (one per individual)"),
        Choice("decomposition", "tchebycheff", {"tchebycheff", "weighted", "bi"},
               "decomposition of the objectives into scalar subproblems"),
        Unsigned("neighbours", 20, 2, 1000000, "size of a weight's neighbourhood (< population)"),
        Real("CR", 1.0, 0, 1, "DE crossover parameter"), Real("F", 0.5, 0, 1, "DE weight"),
        Real("eta_m", 20.0, 0, 100, "polynomial mutation distribution index"),
        Real("realb", 0.9, 0, 1, "chance that the neighbourhood is used rather than everyone"),
        Unsigned("limit", 2, 0, 1000000, "maximum copies reinserted (preserve_diversity)"),
        Bool("preserve_diversity", true, "Li and Zhang's two diversity mechanisms")},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::moead(
             gen, v.Text("weight_generation"), v.Text("decomposition"), v.Unsigned("neighbours"),
             v.Real("CR"), v.Real("F"), v.Real("eta_m"), v.Real("realb"), v.Unsigned("limit"),
             v.Bool("preserve_diversity"), seed));
       },
       [](const PagmoOptions& v) -> std::optional<std::string> {
         if (v.Unsigned("neighbours") < v.Unsigned("population")) return std::nullopt;
         return "pagmo.moead.neighbours = " + std::to_string(v.Unsigned("neighbours")) +
                " is not below pagmo.moead.population = " +
                std::to_string(v.Unsigned("population")) + ": expected neighbours < population";
       },
       RowObjectives::kTwo},
      {"nspso",
       "pagmo non-dominated sorting PSO (Li)",
       false,
       20,
       2,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population"), Real("omega", 0.6, 0, 1, "particles' inertia weight"),
        Real("c1", 2.0, 0, 4, "magnitude of the force towards the particle's best", true),
        Real("c2", 2.0, 0, 4, "magnitude of the force towards the leader", true),
        Real("chi", 1.0, 0, 4, "velocity scaling factor", true),
        Real("v_coeff", 0.5, 0, 1, "velocity limit, fraction of the box width", true),
        Unsigned("leader_selection_range", 60, 1, 100,
                 "leaders drawn from this top percentage of the non-dominated"),
        Choice("diversity_mechanism", "crowding distance",
               {"crowding distance", "niche count", "max min"}, "niching method"),
        Memory()},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(
             pagmo::nspso(gen, v.Real("omega"), v.Real("c1"), v.Real("c2"), v.Real("chi"),
                          v.Real("v_coeff"), v.Unsigned("leader_selection_range"),
                          v.Text("diversity_mechanism"), v.Bool("memory"), seed));
       },
       /*check=*/nullptr,
       RowObjectives::kTwo},
      {"maco",
       "pagmo multi-objective hypervolume-based ant colony optimization",
       false,
       64,
       1,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population"),
        Unsigned("ker", 63, 1, 1000000, "solutions kept in the archive (<= population)"),
        Real("q", 1.0, 0, kInf, "convergence speed"),
        Unsigned("threshold", 1, 1, kMaxUnsigned, "generation from which q is set to 0.01"),
        Unsigned("n_gen_mark", 7, 1, kMaxUnsigned, "convergence speed of the standard deviations"),
        Unsigned("evalstop", 100000, 1, kMaxUnsigned,
                 "stop after this many evaluations without improvement"),
        Real("focus", 0.0, 0, kInf, "focus on the best solutions"), Memory()},
       [](const PagmoOptions& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::maco(
             gen, v.Unsigned("ker"), v.Real("q"), v.Unsigned("threshold"), v.Unsigned("n_gen_mark"),
             v.Unsigned("evalstop"), v.Real("focus"), v.Bool("memory"), seed));
       },
       [](const PagmoOptions& v) -> std::optional<std::string> {
         if (v.Unsigned("ker") <= v.Unsigned("population")) return std::nullopt;
         return "pagmo.maco.ker = " + std::to_string(v.Unsigned("ker")) +
                " exceeds pagmo.maco.population = " + std::to_string(v.Unsigned("population")) +
                ": expected ker <= population";
       },
       RowObjectives::kTwo},
  };
  return table;
}

namespace {

// The gaitopt-side option every row has.
PagmoOption PopulationOption(const PagmoRow& row) {
  const std::string what = "population size (pagmo's population, gaitopt's choice)";
  if (!row.population) {
    return AutoUnsigned("population", row.min_population, 1000000,
                        what + "; auto: 4 + floor(3 ln n), CMA-ES's lambda");
  }
  return Unsigned("population", *row.population, row.min_population, 1000000, what);
}

}  // namespace

std::vector<PagmoOption> AllOptions(const PagmoRow& row) {
  std::vector<PagmoOption> all = {PopulationOption(row)};
  all.insert(all.end(), row.options.begin(), row.options.end());
  return all;
}

std::vector<OptionField<PagmoOptions>> Fields(const PagmoRow& row) {
  std::vector<OptionField<PagmoOptions>> fields;
  for (const auto& o : AllOptions(row)) fields.push_back(o.field);
  return fields;
}

PagmoOptions Defaults(const PagmoRow& row) {
  PagmoOptions o;
  o.row = &row;
  for (const auto& option : AllOptions(row)) o.values[option.field.key] = option.default_value;
  return o;
}

std::optional<objective::InputError> PagmoOptions::Validate() const {
  if (row->check) {
    if (auto problem = row->check(*this)) return objective::InputError(*problem);
  }
  try {
    row->make(*this, 1, 1);
  } catch (const std::invalid_argument& e) {
    return objective::InputError("pagmo." + row->name +
                                 ": pagmo refuses these options: " + e.what());
  }
  return std::nullopt;
}

}  // namespace gaitopt::optimizers::pagmo_table
