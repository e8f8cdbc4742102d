#include <papilio/fill/long_gaps.hpp>

#include <cmath>

#include <fmt/core.h>

#include <papilio/fill/model_fill.hpp>

namespace papilio::fill {

std::vector<GapRun> missing_runs(const Capture& capture) {
  std::vector<GapRun> runs;
  for (std::size_t m = 0; m < capture.n_markers(); ++m) {
    for (std::size_t f = 0; f < capture.n_frames();) {
      if (!capture.is_missing(f, m)) {
        ++f;
        continue;
      }
      std::size_t last = f;
      while (last + 1 < capture.n_frames() && capture.is_missing(last + 1, m)) ++last;
      runs.push_back({m, f, last});
      f = last + 1;
    }
  }
  return runs;
}

double wingbeat_frames(const Capture& capture) {
  if (!(capture.rate_hz() > 0.0)) return 0.0;
  if (const Expected<WingSet> ws = require_wing_set(capture)) {
    const double period = flap_period_frames(capture, *ws);
    if (std::isfinite(period)) return period;
  }
  return capture.rate_hz() / 10.0;
}

void apply_long_gap_policy(Capture& filled, const std::vector<GapRun>& gaps, std::size_t max_gap_frames,
                           double wingbeat, FillReport& report) {
  for (const GapRun& gap : gaps) {
    const std::string& name = filled.marker(gap.marker).name;
    if (max_gap_frames > 0 && gap.length() > max_gap_frames) {
      for (std::size_t f = gap.first; f <= gap.last; ++f) filled.clear(f, gap.marker);
      report.notes.push_back(fmt::format("marker '{}': gap at frames {}-{} ({} frames) left missing "
                                         "(longer than --max-gap-frames {})",
                                         name, gap.first, gap.last, gap.length(), max_gap_frames));
      continue;
    }
    if (wingbeat <= 0.0 || double(gap.length()) <= wingbeat) continue;
    std::size_t n_filled = 0;
    for (std::size_t f = gap.first; f <= gap.last; ++f) n_filled += filled.is_missing(f, gap.marker) ? 0 : 1;
    if (n_filled == 0) continue;
    report.notes.push_back(fmt::format("marker '{}': long gap at frames {}-{} ({} frames, longer than one "
                                       "wingbeat of {:.0f} frames) filled; check it or use --max-gap-frames",
                                       name, gap.first, gap.last, gap.length(), wingbeat));
  }
}

}  // namespace papilio::fill
