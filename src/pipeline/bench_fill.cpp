#include <papilio/pipeline/bench_fill.hpp>

#include <set>

#include <fmt/core.h>

namespace papilio::pipeline {
namespace {

bool is_complete(const Capture& c, const WingSet& w, std::size_t f) {
  return !c.is_missing(f, w.thorax) && !c.is_missing(f, w.right) && !c.is_missing(f, w.left);
}

std::vector<std::string> flight_names(const std::vector<std::filesystem::path>& paths) {
  std::vector<std::string> names;
  std::set<std::string> seen;
  bool unique = true;
  for (const auto& p : paths) unique = seen.insert(p.filename().string()).second && unique;
  for (const auto& p : paths) names.push_back(unique ? p.filename().string() : p.string());
  return names;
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

Expected<std::vector<tune::TruthFlight>> load_truth_flights(const std::vector<std::filesystem::path>& paths,
                                                            const io::ReadOptions& read,
                                                            std::vector<std::string>& warnings) {
  if (paths.empty()) return usage_error("no input flights given");
  const auto names = flight_names(paths);
  std::vector<tune::TruthFlight> flights;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    PAPILIO_TRY(Capture capture, io::read_capture(paths[i], read));
    auto stretch = longest_complete_stretch(capture);
    if (!stretch) return bad_data(fmt::format("{}: {}", paths[i].string(), stretch.error().message));
    if (stretch->n_frames < capture.n_frames()) {
      warnings.push_back(fmt::format("{}: {} frames with missing markers; using frames {}-{} ({} of {})", names[i],
                                     capture.n_frames() - stretch->n_frames, stretch->first_frame,
                                     stretch->first_frame + stretch->n_frames - 1, stretch->n_frames,
                                     capture.n_frames()));
      capture = capture.slice(stretch->first_frame, stretch->n_frames);
    }
    flights.push_back({names[i], std::move(capture)});
  }
  return flights;
}

Expected<tune::BenchResult> bench_fill_files(const std::vector<std::filesystem::path>& paths,
                                             const io::ReadOptions& read, const tune::BenchOptions& options,
                                             std::vector<std::string>& warnings) {
  PAPILIO_CHECK(options.validate());
  PAPILIO_TRY(const auto flights, load_truth_flights(paths, read, warnings));
  return tune::run_bench(flights, options);
}

}  // namespace papilio::pipeline
