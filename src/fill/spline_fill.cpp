#include <papilio/fill/spline_fill.hpp>

#include <vector>

#include <fmt/core.h>

#include <papilio/core/parallel.hpp>
#include <papilio/core/spline.hpp>

namespace papilio::fill {
namespace {

bool is_wing_set_role(Role role) {
  return role == Role::thorax || role == Role::right_wing || role == Role::left_wing;
}

}  // namespace

SplineFillCount spline_fill_marker(Capture& capture, std::size_t marker, bool extrapolate) {
  SplineFillCount count;
  const FiniteRange known = finite_range(capture.series(marker, 0));
  if (known.empty()) return count;
  std::vector<std::size_t> was_missing;
  for (std::size_t f = 0; f < capture.n_frames(); ++f)
    if (capture.is_missing(f, marker)) was_missing.push_back(f);
  if (was_missing.empty()) return count;
  parallel_for(3, 0, [&](std::size_t axis) { fill_gaps(capture.series(marker, int(axis)), extrapolate); });
  for (std::size_t f : was_missing) {
    if (capture.is_missing(f, marker)) continue;
    const bool inside = f > known.first && f < known.last;
    capture.set_fill(f, marker, inside ? FillMethod::spline : FillMethod::extrapolated);
    ++(inside ? count.interpolated : count.extrapolated);
  }
  return count;
}

Status check_no_empty_wing_markers(const Capture& capture) {
  for (std::size_t m = 0; m < capture.n_markers(); ++m) {
    if (!is_wing_set_role(capture.marker(m).role)) continue;
    if (capture.missing_count(m) == capture.n_frames())
      return bad_data(fmt::format("marker '{}' is missing in every frame; nothing to fill it from",
                                  capture.marker(m).name));
  }
  return {};
}

Expected<FillReport> spline_fill(Capture& capture, const FillOptions& options) {
  PAPILIO_CHECK(check_no_empty_wing_markers(capture));
  FillReport report;
  for (std::size_t m = 0; m < capture.n_markers(); ++m) {
    if (capture.n_frames() > 0 && capture.missing_count(m) == capture.n_frames()) {
      report.notes.push_back(fmt::format("marker '{}' is missing in every frame, left missing", capture.marker(m).name));
      continue;
    }
    spline_fill_marker(capture, m, options.extrapolate);
  }
  return report;
}

}  // namespace papilio::fill
