#include <papilio/fill/registry.hpp>

#include <array>
#include <cmath>

#include <fmt/core.h>

#include <papilio/fill/long_gaps.hpp>
#include <papilio/fill/model_fill.hpp>
#include <papilio/fill/spline_fill.hpp>
#include <papilio/fill/symmetric.hpp>
#include <papilio/fill/xgboost_fill.hpp>

namespace papilio::fill {
namespace {

// Every fill method; later methods (xgboost, papilio's own) add one line here.
const std::array k_methods = {
    FillMethodInfo{"paper", "the paper's method: spline for the thorax and both-wing gaps, "
                            "mirror of the other wing for one-wing gaps (Section 4.1, Eq. 1-4)",
                   &paper_fill},
    FillMethodInfo{"papilio", "papilio's fill: mirror + residual, neighbouring wingbeats and spline, averaged per gap "
                              "by a cross-check on hidden measured frames, with error estimates (docs/algorithms.md)",
                   &model_fill},
    FillMethodInfo{"spline", "per-coordinate not-a-knot cubic spline of every gap (baseline)", &spline_fill, false},
    FillMethodInfo{"xgboost", "gradient-boosted trees learning one wing from the other in the body frame "
                              "(baseline, Section 5.1; docs/benchmark.md)", &xgboost_method},
};

std::string frame_range(std::size_t first, std::size_t last) {
  return first == last ? fmt::format("frame {}", first) : fmt::format("frames {}-{}", first, last);
}

// Notes the leading and trailing missing runs of every marker that has some known sample.
void note_end_gaps(const Capture& capture, bool extrapolate, FillReport& report) {
  const std::size_t n = capture.n_frames();
  const char* why = extrapolate ? "could not be filled" : "left missing (no --extrapolate)";
  for (std::size_t m = 0; m < capture.n_markers(); ++m) {
    std::size_t lead = 0, trail = 0;
    while (lead < n && capture.is_missing(lead, m)) ++lead;
    if (lead == n) continue;
    while (trail < n && capture.is_missing(n - 1 - trail, m)) ++trail;
    const std::string& name = capture.marker(m).name;
    if (lead > 0)
      report.notes.push_back(fmt::format("marker '{}': {} before its first known frame {}", name,
                                         frame_range(0, lead - 1), why));
    if (trail > 0)
      report.notes.push_back(fmt::format("marker '{}': {} after its last known frame {}", name,
                                         frame_range(n - trail, n - 1), why));
  }
}

}  // namespace

std::span<const FillMethodInfo> fill_methods() { return k_methods; }

const FillMethodInfo* find_fill_method(std::string_view name) {
  for (const FillMethodInfo& info : k_methods)
    if (info.name == name) return &info;
  return nullptr;
}

std::string fill_method_names() {
  std::string names;
  for (const FillMethodInfo& info : k_methods) names += (names.empty() ? "" : ", ") + std::string(info.name);
  return names;
}

Status FillOptions::validate() const {
  if (find_fill_method(method) == nullptr)
    return usage_error(fmt::format("--method '{}' is not a fill method (known: {})", method, fill_method_names()));
  if (step_m == 0) return usage_error("--step-m must be at least 1 frame");
  if (!(plane_height_mm > 0.0) || !std::isfinite(plane_height_mm))
    return usage_error(fmt::format("plane height h must be a positive number of mm (got {})", plane_height_mm));
  return {};
}

Expected<FillReport> run_fill(Capture& capture, const FillOptions& options) {
  PAPILIO_CHECK(options.validate());
  const std::vector<GapRun> gaps = missing_runs(capture);
  const double wingbeat = wingbeat_frames(capture);
  PAPILIO_TRY(FillReport report, find_fill_method(options.method)->run(capture, options));
  apply_long_gap_policy(capture, gaps, options.max_gap_frames, wingbeat, report);
  note_end_gaps(capture, options.extrapolate, report);
  return report;
}

}  // namespace papilio::fill
