#include "optimizers/pagmo/algorithms.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/compass_search.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sea.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/simulated_annealing.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <sstream>
#include <stdexcept>

#include "objective/pagmo/udp.hpp"
#include "objective/parse.hpp"
#include "optimizers/options.hpp"

namespace gaitopt::optimizers {
namespace {

using objective::FormatNumber;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr long kMaxUnsigned = 4000000000L;

// One option of a pagmo algorithm: its pagmo name, default and range, and a check of a value.
struct PagmoOption {
  std::string key, default_value, range, description;
  // The problem with `text` in words, or nullopt when it is valid.
  std::function<std::optional<std::string>(const std::string&)> check;
};

std::string Interval(double lo, double hi, bool lo_open, bool hi_open) {
  auto end = [](double v) {
    return std::isinf(v) ? std::string(v < 0 ? "-inf" : "inf") : FormatNumber(v);
  };
  return (lo_open || std::isinf(lo) ? "(" : "[") + end(lo) + ", " + end(hi) +
         (hi_open || std::isinf(hi) ? ")" : "]");
}

std::optional<std::string> CheckReal(const std::string& text, double lo, double hi, bool lo_open,
                                     bool hi_open, const std::string& range) {
  const auto v = objective::ParseReal(text);
  if (!v || (lo_open ? *v <= lo : *v < lo) || (hi_open ? *v >= hi : *v > hi))
    return "'" + text + "' is out of range: expected a number in " + range;
  return std::nullopt;
}

std::optional<std::string> CheckInteger(const std::string& text, long lo, long hi,
                                        const std::string& range) {
  const auto v = objective::ParseInteger(text);
  if (!v || *v < lo || *v > hi) return "'" + text + "' is out of range: expected " + range;
  return std::nullopt;
}

// A real option in [lo, hi] (open ends when asked).
PagmoOption Real(std::string key, double def, double lo, double hi, std::string description,
                 bool lo_open = false, bool hi_open = false) {
  const std::string range = Interval(lo, hi, lo_open, hi_open);
  return {std::move(key), FormatNumber(def), range, std::move(description),
          [=](const std::string& t) { return CheckReal(t, lo, hi, lo_open, hi_open, range); }};
}

// A real option whose pagmo default -1 means "derived by pagmo": spelled auto here.
PagmoOption AutoReal(std::string key, double lo, double hi, std::string description,
                     bool lo_open = false) {
  const std::string interval = Interval(lo, hi, lo_open, false);
  return {std::move(key), "auto", "auto or a number in " + interval, std::move(description),
          [=](const std::string& t) -> std::optional<std::string> {
            if (t == "auto") return std::nullopt;
            return CheckReal(t, lo, hi, lo_open, false, "auto or " + interval);
          }};
}

// An unsigned option in [lo, hi].
PagmoOption Unsigned(std::string key, long def, long lo, long hi, std::string description) {
  const std::string range = "integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {std::move(key), std::to_string(def), range, std::move(description),
          [=](const std::string& t) { return CheckInteger(t, lo, hi, "an " + range); }};
}

// An unsigned option in [lo, hi] or auto (sized by gaitopt, see the description).
PagmoOption AutoUnsigned(std::string key, long lo, long hi, std::string description) {
  const std::string range =
      "auto or integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {std::move(key), "auto", range, std::move(description),
          [=](const std::string& t) -> std::optional<std::string> {
            if (t == "auto") return std::nullopt;
            return CheckInteger(t, lo, hi, range);
          }};
}

PagmoOption Bool(std::string key, bool def, std::string description) {
  return {std::move(key), def ? "true" : "false", "true or false", std::move(description),
          [](const std::string& t) -> std::optional<std::string> {
            if (t == "true" || t == "false" || t == "1" || t == "0") return std::nullopt;
            return "'" + t + "' is invalid: expected true or false";
          }};
}

PagmoOption Choice(std::string key, std::string def, std::vector<std::string> choices,
                   std::string description) {
  std::string range;
  for (const auto& c : choices) range += (range.empty() ? "" : ", ") + c;
  range = "one of " + range;
  return {std::move(key), std::move(def), range, std::move(description),
          [=](const std::string& t) -> std::optional<std::string> {
            for (const auto& c : choices)
              if (t == c) return std::nullopt;
            return "'" + t + "' is invalid: expected " + range;
          }};
}

std::optional<std::vector<unsigned>> ParseUnsignedList(const std::string& text, long lo, long hi) {
  std::vector<unsigned> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const auto v = objective::ParseInteger(item);
    if (!v || *v < lo || *v > hi) return std::nullopt;
    out.push_back(static_cast<unsigned>(*v));
  }
  if (out.empty()) return std::nullopt;
  return out;
}

// A non-empty comma-separated list of integers in [lo, hi].
PagmoOption UnsignedList(std::string key, const std::vector<unsigned>& def, long lo, long hi,
                         std::string description) {
  std::string text;
  for (unsigned v : def) text += (text.empty() ? "" : ",") + std::to_string(v);
  const std::string range =
      "comma-separated integers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return {std::move(key), text, range, std::move(description),
          [=](const std::string& t) -> std::optional<std::string> {
            if (ParseUnsignedList(t, lo, hi)) return std::nullopt;
            return "'" + t + "' is invalid: expected " + range;
          }};
}

// The options of one algorithm as validated text, every key present.
class PagmoValues {
 public:
  void Set(const std::string& key, const std::string& text) { text_[key] = text; }
  const std::string& Text(const std::string& key) const { return text_.at(key); }
  bool IsAuto(const std::string& key) const { return Text(key) == "auto"; }
  double Real(const std::string& key) const { return *objective::ParseReal(Text(key)); }
  // pagmo's -1 for auto.
  double AutoReal(const std::string& key) const { return IsAuto(key) ? -1.0 : Real(key); }
  unsigned Unsigned(const std::string& key) const {
    return static_cast<unsigned>(*objective::ParseInteger(Text(key)));
  }
  bool Bool(const std::string& key) const { return Text(key) == "true" || Text(key) == "1"; }
  std::vector<unsigned> UnsignedList(const std::string& key) const {
    return *ParseUnsignedList(Text(key), 0, kMaxUnsigned);
  }

 private:
  std::map<std::string, std::string> text_;
};

// Evaluations one generation costs at least, to size `gen` when it is auto.
enum class GenerationCost { kPopulation, kTwicePopulation, kOne };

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
  std::vector<PagmoOption> options;
  // The algorithm for these options with the given seed and generations per evolve call.
  std::function<pagmo::algorithm(const PagmoValues&, unsigned seed, unsigned gen)> make;
};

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
       [](const PagmoValues& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::sga(gen, v.Real("cr"), v.Real("eta_c"), v.Real("m"),
                                            v.Real("param_m"), v.Unsigned("param_s"),
                                            v.Text("crossover"), v.Text("mutation"),
                                            v.Text("selection"), seed));
       }},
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
       [](const PagmoValues& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::de(gen, v.Real("F"), v.Real("CR"), v.Unsigned("variant"),
                                           v.Real("ftol"), v.Real("xtol"), seed));
       }},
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
       [](const PagmoValues& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::sade(gen, v.Unsigned("variant"),
                                             v.Unsigned("variant_adptv"), v.Real("ftol"),
                                             v.Real("xtol"), v.Bool("memory"), seed));
       }},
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
       [](const PagmoValues& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::de1220(gen, v.UnsignedList("allowed_variants"),
                                               v.Unsigned("variant_adptv"), v.Real("ftol"),
                                               v.Real("xtol"), v.Bool("memory"), seed));
       }},
      {"pso", "pagmo particle swarm optimization", false, 20, 2, "gen", GenerationCost::kPopulation,
       PsoOptions(),
       [](const PagmoValues& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::pso(gen, v.Real("omega"), v.Real("eta1"), v.Real("eta2"),
                                            v.Real("max_vel"), v.Unsigned("variant"),
                                            v.Unsigned("neighb_type"), v.Unsigned("neighb_param"),
                                            v.Bool("memory"), seed));
       }},
      {"pso_gen", "pagmo generational PSO (a swarm evaluated as one parallel batch)", false, 20, 2,
       "gen", GenerationCost::kPopulation, PsoOptions(),
       [](const PagmoValues& v, unsigned seed, unsigned gen) {
         pagmo::pso_gen uda(gen, v.Real("omega"), v.Real("eta1"), v.Real("eta2"), v.Real("max_vel"),
                            v.Unsigned("variant"), v.Unsigned("neighb_type"),
                            v.Unsigned("neighb_param"), v.Bool("memory"), seed);
         uda.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
         return pagmo::algorithm(uda);
       }},
      {"bee_colony",
       "pagmo artificial bee colony (Karaboga)",
       false,
       20,
       2,
       "gen",
       GenerationCost::kTwicePopulation,
       {Gen("2 x population"),
        Unsigned("limit", 20, 1, 1000000, "trials before a food source is abandoned")},
       [](const PagmoValues& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::bee_colony(gen, v.Unsigned("limit"), seed));
       }},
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
       [](const PagmoValues& v, unsigned seed, unsigned gen) {
         pagmo::gaco uda(gen, v.Unsigned("ker"), v.Real("q"), v.Real("oracle"), v.Real("acc"),
                         v.Unsigned("threshold"), v.Unsigned("n_gen_mark"), v.Unsigned("impstop"),
                         v.Unsigned("evalstop"), v.Real("focus"), v.Bool("memory"), seed);
         uda.set_bfe(pagmo::bfe(pagmo::member_bfe{}));
         return pagmo::algorithm(uda);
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
       [](const PagmoValues& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::xnes(gen, v.AutoReal("eta_mu"), v.AutoReal("eta_sigma"),
                                             v.AutoReal("eta_b"), v.AutoReal("sigma0"),
                                             v.Real("ftol"), v.Real("xtol"), v.Bool("memory"),
                                             v.Bool("force_bounds"), seed));
       }},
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
       [](const PagmoValues& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::cmaes(gen, v.AutoReal("cc"), v.AutoReal("cs"),
                                              v.AutoReal("c1"), v.AutoReal("cmu"), v.Real("sigma0"),
                                              v.Real("ftol"), v.Real("xtol"), v.Bool("memory"),
                                              v.Bool("force_bounds"), seed));
       }},
      {"sea",
       "pagmo (N+1) simple evolutionary algorithm: one mutant of the best per generation",
       false,
       20,
       1,
       "gen",
       GenerationCost::kOne,
       {Gen("1")},
       [](const PagmoValues&, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::sea(gen, seed));
       }},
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
       [](const PagmoValues& v, unsigned seed, unsigned) {
         return pagmo::algorithm(pagmo::simulated_annealing(
             v.Real("Ts"), v.Real("Tf"), v.Unsigned("n_T_adj"), v.Unsigned("n_range_adj"),
             v.Unsigned("bin_size"), v.Real("start_range"), seed));
       }},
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
       [](const PagmoValues& v, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::ihs(gen, v.Real("phmcr"), v.Real("ppar_min"),
                                            v.Real("ppar_max"), v.Real("bw_min"), v.Real("bw_max"),
                                            seed));
       }},
      {"gwo",
       "pagmo grey wolf optimizer",
       false,
       20,
       3,
       "gen",
       GenerationCost::kPopulation,
       {Gen("population")},
       [](const PagmoValues&, unsigned seed, unsigned gen) {
         return pagmo::algorithm(pagmo::gwo(gen, seed));
       }},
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
       [](const PagmoValues& v, unsigned, unsigned gen) {
         return pagmo::algorithm(pagmo::compass_search(
             gen, v.Real("start_range"), v.Real("stop_range"), v.Real("reduction_coeff")));
       }},
  };
  return table;
}

// The gaitopt-side option every row has.
PagmoOption PopulationOption(const PagmoRow& row) {
  const std::string what = "population size (pagmo's population, gaitopt's choice)";
  if (!row.population) {
    return AutoUnsigned("population", row.min_population, 1000000,
                        what + "; auto: 4 + floor(3 ln n), CMA-ES's lambda");
  }
  return Unsigned("population", *row.population, row.min_population, 1000000, what);
}

std::vector<PagmoOption> AllOptions(const PagmoRow& row) {
  std::vector<PagmoOption> all = {PopulationOption(row)};
  all.insert(all.end(), row.options.begin(), row.options.end());
  return all;
}

// One adapter for every row: population, seeds, budget and restarts.
class PagmoOptimizer : public Optimizer {
 public:
  PagmoOptimizer(const PagmoRow& row, PagmoValues values) : row_(row), values_(std::move(values)) {}
  std::string Name() const override { return "pagmo." + row_.name; }
  OptionValues Options() const override {
    OptionValues out;
    for (const auto& o : AllOptions(row_))
      out.emplace_back(Name() + "." + o.key, values_.Text(o.key));
    return out;
  }

 protected:
  std::pair<Termination, std::string> DoRun(objective::BudgetedProblem& problem,
                                            const RunContext& context) const override;

 private:
  int Population(int n) const {
    if (!values_.IsAuto("population")) return static_cast<int>(values_.Unsigned("population"));
    return std::max(row_.min_population, 4 + static_cast<int>(std::floor(3.0 * std::log(n))));
  }
  // Generations (or evaluations) for one evolve call over `remaining` evaluations.
  unsigned Generations(long remaining, int population) const {
    if (row_.gen_key.empty()) return 0;
    if (!values_.IsAuto(row_.gen_key)) return values_.Unsigned(row_.gen_key);
    long per = 1;
    if (row_.cost == GenerationCost::kPopulation) per = population;
    if (row_.cost == GenerationCost::kTwicePopulation) per = 2L * population;
    return static_cast<unsigned>(std::min(kMaxUnsigned, remaining / per + 2));
  }

  const PagmoRow& row_;
  PagmoValues values_;
};

std::pair<Termination, std::string> PagmoOptimizer::DoRun(objective::BudgetedProblem& problem,
                                                          const RunContext& context) const {
  const pagmo::problem prob(pagmo_bridge::Udp(
      &problem, row_.native_constraints ? pagmo_bridge::ConstraintMode::kNative
                                        : pagmo_bridge::ConstraintMode::kPenalized));
  const int population = Population(problem.Dimension());
  const bool auto_gen = !row_.gen_key.empty() && values_.IsAuto(row_.gen_key);
  long restarts = 0, evolves = 0;
  for (std::uint64_t attempt = 0; problem.Remaining() > 0; ++attempt) {
    // A fresh population (the first one holds the chain's start point when given), evaluated as
    // one batch; the budget may end inside it.
    const auto pop_seed = static_cast<unsigned>(DeriveSeed(context.seed, 2 * attempt));
    const auto algo_seed = static_cast<unsigned>(DeriveSeed(context.seed, 2 * attempt + 1));
    const bool with_x0 = attempt == 0 && context.x0.has_value();
    pagmo::population pop(prob, pagmo::bfe(pagmo::member_bfe{}),
                          static_cast<pagmo::population::size_type>(population - (with_x0 ? 1 : 0)),
                          pop_seed);
    if (with_x0) pop.push_back(*context.x0);
    if (attempt > 0) ++restarts;
    pagmo::algorithm algo =
        row_.make(values_, algo_seed, Generations(problem.Remaining(), population));
    // Evolve until the budget ends (BudgetExhausted leaves evolve mid-generation). An evolve that
    // returns with budget left stopped on its own criterion (auto gen) or ran its gen: restart
    // from a fresh population in the first case, continue in the second, restart if it stalled.
    while (problem.Remaining() > 0) {
      const long before = problem.Used();
      pop = algo.evolve(pop);
      ++evolves;
      if (auto_gen || problem.Used() == before) break;
    }
  }
  return {Termination::kBudgetExhausted, "pagmo " + row_.name + ": " + std::to_string(evolves) +
                                             " evolve calls, " + std::to_string(restarts) +
                                             " restarts from a fresh population"};
}

const PagmoRow& FindRow(const std::string& name) {
  for (const auto& row : Table())
    if ("pagmo." + row.name == name) return row;
  throw std::invalid_argument("unknown optimizer '" + name + "'");
}

}  // namespace

const std::vector<OptimizerEntry>& PagmoEntries() {
  static const std::vector<OptimizerEntry> entries = [] {
    std::vector<OptimizerEntry> out;
    for (const auto& row : Table()) {
      OptimizerEntry e;
      e.name = "pagmo." + row.name;
      e.summary = row.summary + (row.native_constraints ? "; height constraint native"
                                                        : "; penalized constraint");
      for (const auto& o : AllOptions(row))
        e.options.push_back({o.key, o.default_value, o.range, o.description});
      out.push_back(std::move(e));
    }
    return out;
  }();
  return entries;
}

std::unique_ptr<Optimizer> MakePagmoOptimizer(const std::string& name,
                                              const OptionValues& settings) {
  const PagmoRow& row = FindRow(name);
  const std::vector<PagmoOption> options = AllOptions(row);
  PagmoValues values;
  for (const auto& o : options) values.Set(o.key, o.default_value);
  for (const auto& [key, value] : settings) {
    if (key.rfind(name + ".", 0) != 0) continue;
    const std::string option = key.substr(name.size() + 1);
    bool found = false;
    for (const auto& o : options) {
      if (o.key != option) continue;
      found = true;
      if (auto problem = o.check(value)) throw std::invalid_argument(key + " = " + *problem);
      values.Set(o.key, value);
    }
    if (!found) {
      std::vector<std::string> names;
      for (const auto& o : options) names.push_back(o.key);
      throw UnknownOption(key, name, names);
    }
  }
  if (row.name == "gaco" && values.Unsigned("ker") > values.Unsigned("population")) {
    throw std::invalid_argument("pagmo.gaco.ker = " + values.Text("ker") +
                                " exceeds pagmo.gaco.population = " + values.Text("population") +
                                ": expected ker <= population");
  }
  // pagmo's own checks (ranges that depend on each other) before any run.
  try {
    row.make(values, 1, 1);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + ": pagmo refuses these options: " + e.what());
  }
  return std::make_unique<PagmoOptimizer>(row, std::move(values));
}

}  // namespace gaitopt::optimizers
