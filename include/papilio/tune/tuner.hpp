#pragma once
// `papilio tune` as a library call: exhaustive grid over (m, n, k), the paper's GA on the same
// scores, and cross-validation so the reported error is for parameters not tuned on the flights
// being scored (paper Section 4.3).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <papilio/core/expected.hpp>
#include <papilio/tune/genetic.hpp>
#include <papilio/tune/grid.hpp>

namespace papilio::tune {

enum class SearchMethod { grid, ga };

struct TuneOptions {
  GridOptions grid;
  SearchMethod search = SearchMethod::grid;  // which answer becomes the chosen parameters
  GaOptions ga;                              // ga.seed is replaced by each of grid.seeds in turn
  Status validate() const;
};

// A configuration with its pooled score on some flights and its rank there (1 = best q).
struct Scored {
  TuneConfig config;
  FlightScore score;
  std::size_t rank = 0;
};

struct GaRun {
  std::uint64_t seed = 0;
  GaResult result;
  Scored answer;  // the GA's best, scored and ranked in the grid on the same flights
};

// Best and ranked answers on one set of flights.
struct SearchOutcome {
  Scored grid_best;
  std::vector<GaRun> ga_runs;  // one per seed
  Scored chosen;               // grid_best, or the best of the GA runs with --search ga
};

struct CvFold {
  std::string group;
  std::vector<std::size_t> test_flights;
  TuneConfig chosen;   // tuned on the other groups
  FlightScore test;    // scored on this group's flights
};

struct TuneResult {
  std::size_t n_configs = 0;
  SearchOutcome all;               // tuned on every flight
  Scored paper_default;            // m = 8, n = 19, k = 13 when inside the space (rank 0 otherwise)
  std::vector<CvFold> folds;       // empty when fewer than two groups
  FlightScore cross_validated;     // pooled over the folds' test flights
  std::vector<FlightScore> per_flight_chosen;  // the chosen parameters, per flight (all seeds)
};

// Rank of `config` among all configurations on `flights` (1 + the number with a smaller mean eps).
std::size_t grid_rank(const ScoreTable& table, const std::vector<std::size_t>& flights, const TuneConfig& config);

// Grid optimum and GA runs on `flights` of an evaluated table.
SearchOutcome search(const ScoreTable& table, const std::vector<std::size_t>& flights, const TuneOptions& options);

// Evaluates the grid and searches it; `groups[i]` is flight i's cross-validation group (flights of one
// group are held out together). Fails as evaluate_grid does, or (usage) when groups and flights differ
// in number.
Expected<TuneResult> tune(const std::vector<TruthFlight>& flights, const std::vector<std::string>& groups,
                          const TuneOptions& options);

}  // namespace papilio::tune
