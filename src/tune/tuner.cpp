#include <papilio/tune/tuner.hpp>

#include <algorithm>
#include <map>
#include <numeric>

namespace papilio::tune {
namespace {

// Pooled scores of every configuration on `flights`, computed once per search.
std::vector<FlightScore> pooled_all(const ScoreTable& table, const std::vector<std::size_t>& flights) {
  std::vector<FlightScore> out(table.configs().size());
  for (std::size_t c = 0; c < out.size(); ++c) out[c] = table.pooled(c, flights);
  return out;
}

std::size_t rank_in(const std::vector<FlightScore>& pooled, std::size_t config) {
  std::size_t better = 0;
  for (const FlightScore& s : pooled) better += s.eps_sum_mm < pooled[config].eps_sum_mm ? 1 : 0;
  return better + 1;
}

Scored scored(const ScoreTable& table, const std::vector<FlightScore>& pooled, const TuneConfig& config) {
  const std::size_t c = table.index(config);
  return {config, pooled[c], rank_in(pooled, c)};
}

// Lowest mean eps (highest q); ties go to the first in (m, n, k) order.
TuneConfig grid_optimum(const ScoreTable& table, const std::vector<FlightScore>& pooled) {
  std::size_t best = 0;
  for (std::size_t c = 1; c < pooled.size(); ++c)
    if (pooled[c].eps_sum_mm < pooled[best].eps_sum_mm) best = c;
  return table.configs()[best];
}

std::vector<std::size_t> all_flights(std::size_t n) {
  std::vector<std::size_t> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

std::vector<CvFold> cross_validate(const ScoreTable& table, const std::vector<std::string>& groups,
                                   const TuneOptions& options) {
  std::map<std::string, std::vector<std::size_t>> members;
  for (std::size_t f = 0; f < groups.size(); ++f) members[groups[f]].push_back(f);
  std::vector<CvFold> folds;
  if (members.size() < 2) return folds;
  for (const auto& [group, test] : members) {
    std::vector<std::size_t> train;
    for (std::size_t f = 0; f < groups.size(); ++f)
      if (groups[f] != group) train.push_back(f);
    const TuneConfig chosen = search(table, train, options).chosen.config;
    folds.push_back({group, test, chosen, table.pooled(table.index(chosen), test)});
  }
  return folds;
}

}  // namespace

Status TuneOptions::validate() const {
  PAPILIO_CHECK(grid.validate());
  return ga.validate();
}

std::size_t grid_rank(const ScoreTable& table, const std::vector<std::size_t>& flights, const TuneConfig& config) {
  return rank_in(pooled_all(table, flights), table.index(config));
}

SearchOutcome search(const ScoreTable& table, const std::vector<std::size_t>& flights, const TuneOptions& options) {
  SearchOutcome out;
  // Pooled q of every configuration once; the GA's fitness is a lookup of the same numbers.
  const std::vector<FlightScore> pooled = pooled_all(table, flights);
  out.grid_best = scored(table, pooled, grid_optimum(table, pooled));
  for (std::uint64_t seed : options.grid.seeds) {
    GaOptions ga = options.ga;
    ga.seed = seed;
    GaRun run{seed, run_ga(table.space(), [&](const TuneConfig& c) { return pooled[table.index(c)].q(); }, ga), {}};
    run.answer = scored(table, pooled, run.result.best);
    out.ga_runs.push_back(std::move(run));
  }
  out.chosen = out.grid_best;
  if (options.search == SearchMethod::ga) {
    const auto best = std::min_element(out.ga_runs.begin(), out.ga_runs.end(), [](const GaRun& a, const GaRun& b) {
      return a.answer.score.eps_sum_mm < b.answer.score.eps_sum_mm;
    });
    out.chosen = best->answer;
  }
  return out;
}

Expected<TuneResult> tune(const std::vector<TruthFlight>& flights, const std::vector<std::string>& groups,
                          const TuneOptions& options) {
  PAPILIO_CHECK(options.validate());
  if (groups.size() != flights.size()) return usage_error("one cross-validation group per flight is needed");
  PAPILIO_TRY(const ScoreTable table, evaluate_grid(flights, options.grid));
  const std::vector<std::size_t> everyone = all_flights(flights.size());
  TuneResult result;
  result.n_configs = table.configs().size();
  result.all = search(table, everyone, options);
  const TuneConfig paper{8, 19, 13};
  if (table.space().contains(paper)) result.paper_default = scored(table, pooled_all(table, everyone), paper);
  result.folds = cross_validate(table, groups, options);
  for (const CvFold& fold : result.folds) result.cross_validated += fold.test;
  for (std::size_t f : everyone) result.per_flight_chosen.push_back(table.pooled(table.index(result.all.chosen.config), {f}));
  return result;
}

}  // namespace papilio::tune
