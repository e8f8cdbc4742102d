#include <papilio/tune/bench.hpp>

#include <cmath>
#include <mutex>
#include <optional>

#include <fmt/core.h>

#include <papilio/fill/model_fill.hpp>
#include <papilio/fill/registry.hpp>
#include <papilio/core/parallel.hpp>

namespace papilio::tune {
namespace {

Status check_complete(const TruthFlight& flight) {
  auto wings = require_wing_set(flight.truth);
  if (!wings) return bad_data(flight.name + ": " + wings.error().message);
  for (std::size_t m : {wings->thorax, wings->right, wings->left})
    if (flight.truth.missing_count(m) > 0)
      return bad_data(fmt::format("{}: marker '{}' has {} missing frames; the benchmark needs complete flights",
                                  flight.name, flight.truth.marker(m).name, flight.truth.missing_count(m)));
  return {};
}

std::vector<std::string> chosen_methods(const BenchOptions& options) {
  if (!options.methods.empty()) return options.methods;
  std::vector<std::string> all;
  for (const auto& info : fill::fill_methods()) all.emplace_back(info.name);
  return all;
}

struct CaseResult {
  FlightScore score;
  CaseErrors errors;
};

Expected<CaseResult> run_one(const TruthFlight& flight, const std::string& method, std::uint64_t seed,
                             double period_frames, const BenchOptions& options) {
  const WingSet wings = *require_wing_set(flight.truth);
  PAPILIO_TRY(const GapMask mask, case_gaps(flight.truth, wings, options.protocol, seed));
  Capture estimate = apply_gaps(flight.truth, wings, mask);
  fill::FillOptions fill = options.fill;
  fill.method = method;
  PAPILIO_TRY(const auto report, fill::run_fill(estimate, fill));
  if (method == "paper" && options.smooth_paper) {
    std::vector<std::string> notes;
    PAPILIO_CHECK(smooth::smooth_capture(estimate, options.paper_smoothing, notes));
  }
  return CaseResult{score_flight(flight.truth, estimate, wings, mask),
                    case_errors(flight.truth, estimate, wings, mask, period_frames)};
}

Expected<BenchFlightInfo> flight_info(const TruthFlight& flight, const fill::MirrorOptions& mirror) {
  PAPILIO_TRY(const fill::MirrorReport report, fill::check_mirror(flight.truth, mirror));
  return BenchFlightInfo{flight.name, flight.truth.n_frames(), report.is_mirrored, report.mirrored_share(),
                         report.dominant_step_m, fill::flap_period_frames(flight.truth, *require_wing_set(flight.truth))};
}

std::string describe_run(const BenchOptions& options) {
  std::string s = fmt::format("protocol {}; fill step m = {}", to_string(options.protocol), options.fill.step_m);
  if (options.smooth_paper)
    s += fmt::format("; 'paper' = fill + Savitzky-Golay n = {}, k = {}", options.paper_smoothing.window_frames,
                     options.paper_smoothing.order);
  return s + "; other methods scored as filled";
}

}  // namespace

Status BenchOptions::validate() const {
  if (seeds.empty()) return usage_error("--seeds must be at least 1");
  for (const std::string& m : methods)
    if (!fill::find_fill_method(m))
      return usage_error(fmt::format("--methods: '{}' is not a fill method (known: {})", m, fill::fill_method_names()));
  PAPILIO_CHECK(fill.validate());
  PAPILIO_CHECK(mirror.validate());
  return paper_smoothing.validate();
}

Expected<BenchResult> run_bench(const std::vector<TruthFlight>& flights, const BenchOptions& options) {
  PAPILIO_CHECK(options.validate());
  if (flights.empty()) return usage_error("no flights to benchmark");
  BenchResult result{options.protocol, options.seeds, {}, {}, describe_run(options)};
  for (const auto& flight : flights) {
    PAPILIO_CHECK(check_complete(flight));
    PAPILIO_TRY(BenchFlightInfo info, flight_info(flight, options.mirror));
    result.flights.push_back(std::move(info));
  }
  const auto methods = chosen_methods(options);
  for (const auto& name : methods)
    result.methods.push_back({name,
                              std::vector<std::vector<FlightScore>>(flights.size(), std::vector<FlightScore>(options.seeds.size())),
                              std::vector<std::vector<CaseErrors>>(flights.size(), std::vector<CaseErrors>(options.seeds.size()))});
  const std::size_t n_seeds = options.seeds.size(), per_method = flights.size() * n_seeds;
  std::mutex lock;
  std::optional<Error> failure;
  parallel_for(methods.size() * per_method, thread_count(options.n_threads), [&](std::size_t job) {
    const std::size_t m = job / per_method, f = job % per_method / n_seeds, s = job % n_seeds;
    auto score = run_one(flights[f], methods[m], options.seeds[s], result.flights[f].period_frames, options);
    if (score) {
      result.methods[m].scores[f][s] = score->score;
      result.methods[m].errors[f][s] = std::move(score->errors);
      return;
    }
    const std::lock_guard guard(lock);
    if (!failure) failure = bad_data(fmt::format("{}: {}: {}", flights[f].name, methods[m], score.error().message));
  });
  if (failure) return *failure;
  return result;
}

std::vector<std::size_t> flight_subset(const BenchResult& result, int mirrored) {
  std::vector<std::size_t> out;
  for (std::size_t f = 0; f < result.flights.size(); ++f)
    if (mirrored < 0 || result.flights[f].is_mirrored == (mirrored == 1)) out.push_back(f);
  return out;
}

std::vector<const CaseErrors*> case_records(const MethodScores& method, const std::vector<std::size_t>& flights) {
  std::vector<const CaseErrors*> out;
  for (std::size_t f : flights)
    for (const CaseErrors& c : method.errors[f]) out.push_back(&c);
  return out;
}

BenchSummary summarize(const MethodScores& method, const std::vector<std::size_t>& flights) {
  BenchSummary summary;
  summary.n_flights = flights.size();
  if (flights.empty()) return summary;
  const std::size_t n_seeds = method.scores[flights.front()].size();
  std::vector<FlightScore> per_seed(n_seeds);
  for (std::size_t f : flights)
    for (std::size_t s = 0; s < n_seeds; ++s) per_seed[s] += method.scores[f][s], summary.pooled += method.scores[f][s];
  if (n_seeds < 2) return summary;
  double gap_mean = 0.0, eps_mean = 0.0;
  for (const FlightScore& s : per_seed) gap_mean += s.gap_error_mm() / double(n_seeds), eps_mean += s.eps_mm() / double(n_seeds);
  double gap_var = 0.0, eps_var = 0.0;
  for (const FlightScore& s : per_seed) {
    gap_var += std::pow(s.gap_error_mm() - gap_mean, 2);
    eps_var += std::pow(s.eps_mm() - eps_mean, 2);
  }
  summary.gap_error_sd_mm = std::sqrt(gap_var / double(n_seeds - 1));
  summary.eps_sd_mm = std::sqrt(eps_var / double(n_seeds - 1));
  return summary;
}

}  // namespace papilio::tune
