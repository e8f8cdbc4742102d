#include <papilio/tune/genetic.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <fmt/core.h>

namespace papilio::tune {
namespace {

struct Individual {
  TuneConfig genes;
  double q = -std::numeric_limits<double>::infinity();
};

class Breeder {
 public:
  Breeder(const SearchSpace& space, const GaOptions& options)
      : m_space(space), m_options(options), m_rng(options.seed) {}

  TuneConfig random_config() {
    TuneConfig c{draw_step(), draw_window(), 1};
    c.order = draw_order(c.window_frames);
    return c;
  }

  const Individual& tournament(const std::vector<Individual>& pop) {
    std::uniform_int_distribution<std::size_t> pick(0, pop.size() - 1);
    const Individual* best = &pop[pick(m_rng)];
    for (std::size_t i = 1; i < m_options.tournament_size; ++i) {
      const Individual* other = &pop[pick(m_rng)];
      if (other->q > best->q) best = other;
    }
    return *best;
  }

  // Two children of two parents: uniform crossover, then per-gene mutation and repair.
  std::pair<TuneConfig, TuneConfig> children(TuneConfig a, TuneConfig b) {
    if (chance(m_options.crossover_probability)) {
      if (chance(0.5)) std::swap(a.step_m, b.step_m);
      if (chance(0.5)) std::swap(a.window_frames, b.window_frames);
      if (chance(0.5)) std::swap(a.order, b.order);
    }
    return {mutate(a), mutate(b)};
  }

 private:
  bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(m_rng) < p; }
  std::size_t draw_step() { return std::uniform_int_distribution<std::size_t>(1, m_space.max_step_m)(m_rng); }
  std::size_t draw_window() {
    const std::size_t i = std::uniform_int_distribution<std::size_t>(0, m_space.n_windows() - 1)(m_rng);
    return m_space.min_window_frames + 2 * i;
  }
  std::size_t draw_order(std::size_t window) {
    return std::uniform_int_distribution<std::size_t>(1, m_space.max_order_for(window))(m_rng);
  }

  TuneConfig mutate(TuneConfig c) {
    const double p = m_options.mutation_probability;
    if (chance(p)) c.step_m = draw_step();
    if (chance(p)) c.window_frames = draw_window();
    if (chance(p)) c.order = draw_order(c.window_frames);
    c.order = std::min(c.order, m_space.max_order_for(c.window_frames));  // repair: k < n
    return c;
  }

  const SearchSpace& m_space;
  const GaOptions& m_options;
  std::mt19937_64 m_rng;
};

void evaluate(std::vector<Individual>& pop, const std::function<double(const TuneConfig&)>& fitness,
              GaResult& result, std::size_t generation) {
  for (auto& ind : pop) {
    const double q = fitness(ind.genes);
    ind.q = std::isnan(q) ? -std::numeric_limits<double>::infinity() : q;
    ++result.evaluations;
    if (result.evaluations == 1 || ind.q > result.best_q) {
      result.best = ind.genes, result.best_q = ind.q, result.generation_found = generation;
    }
  }
  result.best_q_per_generation.push_back(result.best_q);
}

}  // namespace

Status GaOptions::validate() const {
  if (population < 2) return usage_error(fmt::format("GA population must be >= 2, got {}", population));
  if (generations < 1) return usage_error("GA needs at least 1 generation");
  if (tournament_size < 1) return usage_error("GA tournament size must be >= 1");
  if (elites >= population) return usage_error("GA elites must be fewer than the population");
  if (!(crossover_probability >= 0 && crossover_probability <= 1) || !(mutation_probability >= 0 && mutation_probability <= 1))
    return usage_error("GA probabilities must be in 0..1");
  return {};
}

GaResult run_ga(const SearchSpace& space, const std::function<double(const TuneConfig&)>& fitness,
                const GaOptions& options) {
  Breeder breeder(space, options);
  GaResult result;
  std::vector<Individual> pop(options.population);
  for (auto& ind : pop) ind.genes = breeder.random_config();
  evaluate(pop, fitness, result, 1);
  for (std::size_t gen = 2; gen <= options.generations; ++gen) {
    std::stable_sort(pop.begin(), pop.end(), [](const Individual& a, const Individual& b) { return a.q > b.q; });
    std::vector<Individual> next(pop.begin(), pop.begin() + std::ptrdiff_t(options.elites));
    while (next.size() < options.population) {
      const TuneConfig a = breeder.tournament(pop).genes;
      const TuneConfig b = breeder.tournament(pop).genes;
      const auto [c1, c2] = breeder.children(a, b);
      next.push_back({c1});
      if (next.size() < options.population) next.push_back({c2});
    }
    pop = std::move(next);
    evaluate(pop, fitness, result, gen);  // elites are re-evaluated: fitness is deterministic
  }
  return result;
}

}  // namespace papilio::tune
