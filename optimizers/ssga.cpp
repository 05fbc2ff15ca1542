#include "optimizers/ssga.hpp"

#include <algorithm>
#include <numeric>
#include <random>

namespace gaitopt::optimizers {

std::optional<objective::InputError> SsgaOptions::Validate() const {
  if (auto problem = ValidateFields("ssga", SsgaFields(), *this)) return problem;
  const int replaced = std::max(1, static_cast<int>(preplacement * population));
  if (replaced > population) {
    return objective::InputError("ssga.preplacement", objective::FormatNumber(preplacement),
                                 "at most the population",
                                 "ssga.preplacement: more replaced than the population holds");
  }
  return std::nullopt;
}

const std::vector<OptionField<SsgaOptions>>& SsgaFields() {
  using O = SsgaOptions;
  static const std::vector<OptionField<O>> fields = {
      IntField<O>("population", "population size", &O::population, 2, 100000),
      RealField<O>("preplacement", "fraction replaced per generation", &O::preplacement, 0, 1,
                   true),
      RealField<O>("pcrossover", "crossover probability per pair", &O::pcrossover, 0, 1),
      RealField<O>("pmutation", "mutation probability per gene", &O::pmutation, 0, 1),
      RealField<O>("sigma", "Gaussian mutation std (gene units)", &O::sigma, 0, 1, true),
      RealField<O>("scaling_multiplier", "linear scaling multiplier", &O::scaling_multiplier, 1,
                   10),
      BoolField<O>("include_centre", "seed the centre (manual gait) into the population",
                   &O::include_centre),
  };
  return fields;
}

std::vector<double> LinearScaling(const std::vector<double>& raw, double multiplier) {
  const double n = static_cast<double>(raw.size());
  const double avg = std::accumulate(raw.begin(), raw.end(), 0.0) / n;
  const double max = *std::max_element(raw.begin(), raw.end());
  const double min = *std::min_element(raw.begin(), raw.end());
  std::vector<double> scaled(raw.size(), 1.0);
  if (max - min <= 1e-300 * std::max(1.0, std::abs(max))) return scaled;  // all equal: uniform
  double a, b;
  if (min > (multiplier * avg - max) / (multiplier - 1.0 + 1e-300)) {
    // Goldberg: scale so that f'max = multiplier * avg and f'avg = avg.
    const double delta = max - avg;
    a = (multiplier - 1.0) * avg / delta;
    b = avg * (max - multiplier * avg) / delta;
  } else {
    // Would go negative: stretch as far as possible, f'min = 0.
    const double delta = avg - min;
    a = avg / delta;
    b = -min * avg / delta;
  }
  for (size_t i = 0; i < raw.size(); ++i) scaled[i] = std::max(0.0, a * raw[i] + b);
  if (std::accumulate(scaled.begin(), scaled.end(), 0.0) <= 0)
    std::fill(scaled.begin(), scaled.end(), 1.0);
  return scaled;
}

namespace {

struct Member {
  std::vector<double> x;
  double cost;  // lower is better (penalized, sense folded in)
};

// Roulette-wheel pick on weights (sum > 0).
size_t Roulette(const std::vector<double>& weights, double total, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, total);
  const double target = u(rng);
  double acc = 0;
  for (size_t i = 0; i < weights.size(); ++i) {
    acc += weights[i];
    if (target < acc) return i;
  }
  return weights.size() - 1;
}

}  // namespace

std::pair<Termination, std::string> Ssga::DoRun(objective::BudgetedProblem& problem,
                                                const RunContext& context) const {
  std::mt19937_64 rng(context.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, options_.sigma);
  const int n = problem.Dimension();
  const int pop_size = options_.population;
  const int replaced = std::max(1, static_cast<int>(options_.preplacement * pop_size));

  // Initial population: random, optionally with the centre (or a chain's start point) first.
  std::vector<std::vector<double>> initial(pop_size, std::vector<double>(n));
  for (auto& x : initial)
    for (auto& v : x) v = unit(rng);
  if (context.x0) {
    initial[0] = *context.x0;
  } else if (options_.include_centre) {
    initial[0] = problem.Inner().Centre();
  }
  const auto scores = problem.EvaluateBatch(initial);
  std::vector<Member> pop;
  for (size_t i = 0; i < scores.size(); ++i) pop.push_back({initial[i], problem.Cost(scores[i])});
  if (static_cast<int>(pop.size()) < pop_size) return {Termination::kBudgetExhausted, ""};

  int idle_generations = 0;
  while (problem.Remaining() > 0) {
    // Fitness to maximize = -cost, shifted so the worst is 0, then linearly scaled.
    double worst = pop[0].cost;
    for (const auto& m : pop) worst = std::max(worst, m.cost);
    std::vector<double> raw;
    for (const auto& m : pop) raw.push_back(worst - m.cost);
    const std::vector<double> weights = LinearScaling(raw, options_.scaling_multiplier);
    const double total = std::accumulate(weights.begin(), weights.end(), 0.0);

    // Children: pairs of parents, crossed with pcrossover, every child mutated.
    std::vector<Member> children;
    std::vector<bool> modified;
    while (static_cast<int>(children.size()) < replaced) {
      const Member& mom = pop[Roulette(weights, total, rng)];
      const Member& dad = pop[Roulette(weights, total, rng)];
      Member a = mom, b = dad;
      bool a_new = false, b_new = false;
      if (unit(rng) < options_.pcrossover) {
        for (int g = 0; g < n; ++g) {
          if (unit(rng) < 0.5) {  // uniform crossover: a coin per gene, complementary children
            a.x[g] = mom.x[g];
            b.x[g] = dad.x[g];
          } else {
            a.x[g] = dad.x[g];
            b.x[g] = mom.x[g];
          }
        }
        a_new = a.x != mom.x;
        b_new = b.x != dad.x;
      }
      for (Member* child : {&a, &b}) {
        bool& changed = child == &a ? a_new : b_new;
        for (int g = 0; g < n; ++g) {
          if (unit(rng) < options_.pmutation) {
            child->x[g] = std::clamp(child->x[g] + gauss(rng), 0.0, 1.0);
            changed = true;
          }
        }
      }
      children.push_back(std::move(a));
      modified.push_back(a_new);
      if (static_cast<int>(children.size()) < replaced) {
        children.push_back(std::move(b));
        modified.push_back(b_new);
      }
    }

    // Evaluate the modified children as one batch (truncated by the budget at the end).
    std::vector<std::vector<double>> to_evaluate;
    std::vector<size_t> where;
    for (size_t i = 0; i < children.size(); ++i) {
      if (modified[i]) {
        to_evaluate.push_back(children[i].x);
        where.push_back(i);
      }
    }
    if (to_evaluate.empty()) {
      if (++idle_generations >= 10000) {
        return {Termination::kStalled,
                "10000 generations in a row produced only unmodified copies (pcrossover and "
                "pmutation too low for this population)"};
      }
    } else {
      idle_generations = 0;
    }
    const auto evaluated = to_evaluate.empty() ? std::vector<objective::Evaluation>{}
                                               : problem.EvaluateBatch(to_evaluate);
    std::vector<Member> next = pop;
    for (size_t i = 0; i < children.size(); ++i) {
      const auto it = std::find(where.begin(), where.end(), i);
      if (it == where.end()) {
        next.push_back(children[i]);  // unmodified copy: keeps its cached score
      } else if (static_cast<size_t>(it - where.begin()) < evaluated.size()) {
        children[i].cost = problem.Cost(evaluated[it - where.begin()]);
        next.push_back(children[i]);
      }  // else: not evaluated because the budget ran out; dropped
    }
    // Remove the worst until the population size is restored (stable: older members first).
    std::stable_sort(next.begin(), next.end(),
                     [](const Member& l, const Member& r) { return l.cost < r.cost; });
    next.resize(pop_size);
    pop = std::move(next);
  }
  return {Termination::kBudgetExhausted, ""};
}

}  // namespace gaitopt::optimizers
