#pragma once
// The exhaustive evaluation behind `papilio tune`: every (m, n, k) of a search space scored on every
// flight and seed of a gap protocol, as the paper's pipeline would score it (gaps -> `paper` fill
// with step m -> Savitzky-Golay (n, k) of both wings -> Eq. 5 against the truth).
//
// Work is shared across configurations: the fill depends only on m (one fill per flight, seed and
// m); smoothing is linear, so SG(filled) - truth = [SG(truth) - truth] + SG(filled - truth), where
// the first term depends only on (n, k) and the second is non-zero only near the gaps. Each
// configuration then costs a sparse scatter near the gaps and one pass over the frames it reaches.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/tune/metrics.hpp>
#include <papilio/tune/protocol.hpp>
#include <papilio/tune/search_space.hpp>

namespace papilio::tune {

// A complete flight (no missing thorax or wing sample) with its name for reports.
struct TruthFlight {
  std::string name;
  Capture truth;
};

struct GridOptions {
  Protocol protocol = Protocol::random30;
  std::vector<std::uint64_t> seeds{1, 2, 3, 4, 5};
  SearchSpace space;
  std::size_t n_threads = 0;  // 0 = all cores
  // The fill method whose step m is tuned with the smoothing (a fill registry name). "paper": the
  // paper's Section 5.2 experiment; any other method is tuned the same way.
  std::string method = "paper";
  Status validate() const;
};

// The gap layout of flight `flight` for `seed` (what every evaluation of that case removes).
Expected<GapMask> case_gaps(const Capture& truth, const WingSet& wings, Protocol protocol, std::uint64_t seed);

// Scores of every configuration on every (flight, seed) case.
class ScoreTable {
 public:
  ScoreTable(SearchSpace space, std::size_t n_flights, std::size_t n_seeds);

  const SearchSpace& space() const { return m_space; }
  const std::vector<TuneConfig>& configs() const { return m_configs; }
  std::size_t n_flights() const { return m_n_flights; }
  std::size_t n_seeds() const { return m_n_seeds; }
  std::size_t index(const TuneConfig& config) const { return m_index(config); }

  FlightScore& at(std::size_t flight, std::size_t seed, std::size_t config);
  const FlightScore& at(std::size_t flight, std::size_t seed, std::size_t config) const;
  // Sum over all seeds of the given flights (frame-weighted pooling).
  FlightScore pooled(std::size_t config, const std::vector<std::size_t>& flights) const;

 private:
  SearchSpace m_space;
  std::vector<TuneConfig> m_configs;
  ConfigIndex m_index;
  std::size_t m_n_flights, m_n_seeds;
  std::vector<FlightScore> m_scores;  // [(flight * n_seeds + seed) * n_configs + config]
};

// Scores the whole space. Fails (bad_data) naming the flight when one is incomplete, lacks the
// thorax/wing roles, is shorter than the largest window, or cannot hold the protocol's gaps;
// (usage) on invalid options.
Expected<ScoreTable> evaluate_grid(const std::vector<TruthFlight>& flights, const GridOptions& options);

// The same score computed the slow, obvious way (gaps, run_fill `paper`, smooth_capture, score):
// the reference the fast path is tested against.
Expected<FlightScore> evaluate_config_directly(const Capture& truth, const GapMask& mask, const TuneConfig& config,
                                               const std::string& method = "paper");

}  // namespace papilio::tune
