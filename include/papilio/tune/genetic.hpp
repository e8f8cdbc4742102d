#pragma once
// The paper's genetic algorithm (Section 4.3): 20 individuals, 100 generations, 2% mutation, 92%
// crossover, fitness q of Eq. 6. The paper leaves the operators open; papilio uses:
// - selection: tournaments of 2 (the fitter of two uniformly drawn individuals is a parent), plus
//   one elite (the best individual is copied unchanged into the next generation);
// - crossover: with probability 0.92 a pair of parents makes two children by uniform crossover
//   (each gene swapped with probability 1/2), otherwise the children are copies of the parents;
// - mutation: each gene of each child is redrawn uniformly from its range with probability 0.02;
// - repair: k is clamped to min(n - 1, max order) after crossover and mutation.
// Generation 1 is drawn uniformly; 100 generations means 100 evaluated populations.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <papilio/core/expected.hpp>
#include <papilio/tune/search_space.hpp>

namespace papilio::tune {

struct GaOptions {
  std::size_t population = 20;
  std::size_t generations = 100;
  std::size_t tournament_size = 2;
  std::size_t elites = 1;
  double crossover_probability = 0.92;
  double mutation_probability = 0.02;  // per gene
  std::uint64_t seed = 1;
  Status validate() const;
};

struct GaResult {
  TuneConfig best;
  double best_q = 0.0;
  std::vector<double> best_q_per_generation;  // the curve of the paper's Figure 6
  std::size_t evaluations = 0;                // fitness calls (repeats included)
  std::size_t generation_found = 0;           // 1-based generation where `best` first appeared
};

// Fitness: larger is better (q, 1/mm); NaN counts as worst. Deterministic for a seed and fitness.
GaResult run_ga(const SearchSpace& space, const std::function<double(const TuneConfig&)>& fitness,
                const GaOptions& options);

}  // namespace papilio::tune
