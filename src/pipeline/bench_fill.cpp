#include <papilio/pipeline/bench_fill.hpp>

#include <numeric>
#include <set>

#include <fmt/core.h>

namespace papilio::pipeline {
namespace {

bool is_complete(const Capture& c, const WingSet& w, std::size_t f) {
  return !c.is_missing(f, w.thorax) && !c.is_missing(f, w.right) && !c.is_missing(f, w.left);
}

}  // namespace

Expected<Stretch> longest_complete_stretch(const Capture& capture) {
  PAPILIO_TRY(const WingSet wings, require_wing_set(capture));
  Stretch best, run;
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    if (!is_complete(capture, wings, f)) {
      run = {f + 1, 0};
      continue;
    }
    ++run.n_frames;
    if (run.n_frames > best.n_frames) best = run;
  }
  if (best.n_frames == 0) return bad_data("no frame has the thorax and both wings");
  return best;
}

std::vector<std::string> flight_names(const std::vector<std::filesystem::path>& paths) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  bool unique = true;
  for (const auto& p : paths) unique = seen.insert(p.filename().string()).second && unique;
  for (const auto& p : paths) names.push_back(unique ? p.filename().string() : p.string());
  return names;
}

Expected<std::vector<tune::TruthFlight>> complete_flights(std::vector<tune::TruthFlight> flights,
                                                          std::vector<std::string>& warnings) {
  for (tune::TruthFlight& flight : flights) {
    Capture& capture = flight.truth;
    auto stretch = longest_complete_stretch(capture);
    if (!stretch) {
      const auto source = capture.metadata.find("source");
      const std::string& where = source != capture.metadata.end() ? source->second : flight.name;
      return bad_data(fmt::format("{}: {}", where, stretch.error().message));
    }
    if (stretch->n_frames == capture.n_frames()) continue;
    warnings.push_back(fmt::format("{}: {} frames with missing markers; using frames {}-{} ({} of {})", flight.name,
                                   capture.n_frames() - stretch->n_frames, stretch->first_frame,
                                   stretch->first_frame + stretch->n_frames - 1, stretch->n_frames,
                                   capture.n_frames()));
    capture = capture.slice(stretch->first_frame, stretch->n_frames);
  }
  return flights;
}

Expected<std::vector<tune::TruthFlight>> load_truth_flights(const std::vector<std::filesystem::path>& paths,
                                                            const io::ReadOptions& read,
                                                            std::vector<std::string>& warnings) {
  if (paths.empty()) return usage_error("no input flights given");
  const auto names = flight_names(paths);
  std::vector<tune::TruthFlight> flights;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    PAPILIO_TRY(Capture capture, io::read_capture(paths[i], read));
    flights.push_back({names[i], std::move(capture)});
  }
  return complete_flights(std::move(flights), warnings);
}

std::vector<std::uint64_t> seed_list(std::uint64_t first, std::size_t n) {
  std::vector<std::uint64_t> seeds(n);
  std::iota(seeds.begin(), seeds.end(), first);
  return seeds;
}

Expected<tune::BenchOptions> make_bench_options(const BenchSettings& settings) {
  const auto protocol = tune::protocol_from_string(settings.protocol);
  if (!protocol)
    return usage_error("--protocol '" + settings.protocol + "' is not a protocol (known: " +
                       std::string(tune::protocol_names()) + ")");
  tune::BenchOptions o;
  o.protocol = *protocol;
  o.seeds = seed_list(settings.first_seed, settings.n_seeds);
  o.methods = settings.methods;
  o.fill.step_m = settings.step_m;
  o.paper_smoothing = {settings.sg_window, settings.sg_order};
  o.smooth_paper = settings.smooth_paper;
  o.n_threads = settings.n_threads;
  PAPILIO_CHECK(o.validate());
  return o;
}

Expected<tune::BenchResult> bench_fill_files(const std::vector<std::filesystem::path>& paths,
                                             const io::ReadOptions& read, const tune::BenchOptions& options,
                                             std::vector<std::string>& warnings) {
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const auto flights, load_truth_flights(paths, read, warnings));
  return tune::run_bench(flights, options);
}

Expected<tune::BenchResult> bench_fill_flights(std::vector<tune::TruthFlight> flights,
                                               const tune::BenchOptions& options, std::vector<std::string>& warnings) {
  PAPILIO_CHECK(options.validate());
  if (flights.empty()) return usage_error("no input flights given");
  PAPILIO_TRY(const auto complete, complete_flights(std::move(flights), warnings));
  return tune::run_bench(complete, options);
}

}  // namespace papilio::pipeline
