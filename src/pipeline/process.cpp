#include <papilio/pipeline/process.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/core.h>

#include <papilio/core/parallel.hpp>
#include <papilio/fill/merge_wings.hpp>
#include <papilio/fill/registry.hpp>
#include <papilio/io/roles.hpp>

namespace papilio::pipeline {
namespace {

void record_parameters(Capture& capture, const ProcessOptions& options) {
  capture.metadata["method"] = options.fill_enabled ? options.fill.method : "none";
  capture.metadata["step_m"] = std::to_string(options.fill.step_m);
  capture.metadata["max_gap_frames"] = std::to_string(options.fill.max_gap_frames);
  capture.metadata["extrapolate"] = options.fill.extrapolate ? "true" : "false";
  if (!options.fill.hankel) capture.metadata["hankel"] = "false";
  capture.metadata["smooth"] = options.smooth_enabled ? "savgol" : "none";
  capture.metadata["sg_window"] = std::to_string(options.smooth.window_frames);
  capture.metadata["sg_order"] = std::to_string(options.smooth.order);
}

// Median and max by selection, not a sort (a 1 M-frame wing has ~400 k estimates).
void summarize_errors(std::vector<double> errors, MarkerSummary& s) {
  if (errors.empty()) return;
  const std::size_t h = errors.size() / 2;
  const auto middle = errors.begin() + std::ptrdiff_t(h);
  std::nth_element(errors.begin(), middle, errors.end());
  // With an even count the other middle value is the largest of the lower half.
  s.error_median_mm = errors.size() % 2 ? *middle : 0.5 * (*std::max_element(errors.begin(), middle) + *middle);
  s.error_max_mm = *std::max_element(middle, errors.end());
}

// From the fill record alone: a sample not measured was missing before the fill (so process
// needs no copy of its input).
std::vector<MarkerSummary> summarize(const Capture& after) {
  std::vector<MarkerSummary> summary(after.n_markers());
  for (std::size_t m = 0; m < after.n_markers(); ++m) {
    MarkerSummary& s = summary[m];
    s.name = after.marker(m).name;
    std::vector<double> errors;
    for (std::size_t f = 0; f < after.n_frames(); ++f) {
      const FillMethod how = after.fill(f, m);
      if (is_measured(how)) continue;
      ++s.missing_before;
      if (how == FillMethod::missing) {
        ++s.still_missing;
        continue;
      }
      ++s.filled[std::size_t(how)];
      if (std::isfinite(after.error_mm(f, m))) errors.push_back(after.error_mm(f, m));
    }
    summarize_errors(std::move(errors), s);
  }
  return summary;
}

std::string format_error(double mm) { return std::isfinite(mm) ? fmt::format("{:.1f}", mm) : "-"; }

nlohmann::json error_json(double mm) { return std::isfinite(mm) ? nlohmann::json(mm) : nlohmann::json(nullptr); }

Status check_window_fits(const Capture& capture, const ProcessOptions& options) {
  if (capture.n_frames() == 0) return bad_data("the capture has no frames");
  if (options.smooth_enabled && options.smooth.window_frames > capture.n_frames())
    return bad_data(fmt::format("the {}-frame smoothing window is longer than the capture ({} frames); "
                                "use a smaller --sg-window (or --no-smooth)",
                                options.smooth.window_frames, capture.n_frames()));
  return {};
}

// A fill that works on thorax and wings, on a capture without them (a foreign capture whose roles
// were not guessed): the error says which markers there are and how to name them.
Status check_fill_roles(const Capture& capture, const ProcessOptions& options) {
  const fill::FillMethodInfo* method = fill::find_fill_method(options.fill.method);
  if (method == nullptr || !method->needs_wing_set) return {};
  const Expected<WingSet> wings = require_wing_set(capture);
  if (wings) return {};
  return bad_data(fmt::format("{} (the {} fill works on a thorax and two wings); {}, or use --method spline, which "
                              "fills any capture", wings.error().message, options.fill.method, io::describe_roles(capture)));
}

bool has_dorsal_ventral(const Capture& capture) {
  for (const Marker& m : capture.markers())
    if (m.role == Role::right_wing_dorsal || m.role == Role::right_wing_ventral || m.role == Role::left_wing_dorsal ||
        m.role == Role::left_wing_ventral)
      return true;
  return false;
}

}  // namespace

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

Expected<ProcessResult> process(Capture input, const ProcessOptions& options) {
  PAPILIO_CHECK(options.validate());
  const ThreadLimit limit(options.n_threads);
  const auto clean_start = std::chrono::steady_clock::now();
  std::optional<clean::CleanReport> cleaned;
  if (options.clean_enabled) {
    PAPILIO_TRY(cleaned, clean::clean_capture(input, options.clean));
  }
  const double clean_s = seconds_since(clean_start);
  const auto fill_start = std::chrono::steady_clock::now();
  if (has_dorsal_ventral(input)) {
    fill::MergeOptions merge;
    merge.axis_step_frames = int(options.fill.step_m);
    PAPILIO_TRY(input, fill::merge_dorsal_ventral(input, merge));
  }
  PAPILIO_CHECK(check_window_fits(input, options));
  if (options.fill_enabled) PAPILIO_CHECK(check_fill_roles(input, options));
  ProcessResult result{std::move(input), std::move(cleaned), {}, {}, {}};
  result.seconds.clean_s = clean_s;
  if (options.fill_enabled) {
    PAPILIO_TRY(fill::FillReport report, fill::run_fill(result.capture, options.fill));
    result.notes = std::move(report.notes);
  }
  result.seconds.fill_s = seconds_since(fill_start);
  const auto smooth_start = std::chrono::steady_clock::now();
  if (options.smooth_enabled) PAPILIO_CHECK(smooth::smooth_capture(result.capture, options.smooth, result.notes));
  result.seconds.smooth_s = seconds_since(smooth_start);
  result.markers = summarize(result.capture);
  record_parameters(result.capture, options);
  return result;
}

std::vector<FillMethod> summary_fill_methods() {
  std::vector<FillMethod> methods;
  for (int i = 0; i < k_fill_method_count; ++i) {
    const auto how = FillMethod(i);
    if (how != FillMethod::missing && !is_measured(how)) methods.push_back(how);
  }
  return methods;
}

namespace {

// Columns: spline, symmetry and extrapolated always; other methods only when they filled something.
std::vector<FillMethod> shown_methods(const ProcessResult& result) {
  std::vector<FillMethod> shown;
  for (FillMethod how : summary_fill_methods()) {
    const bool always = how == FillMethod::spline || how == FillMethod::symmetry || how == FillMethod::extrapolated;
    const bool used = std::any_of(result.markers.begin(), result.markers.end(),
                                  [how](const MarkerSummary& s) { return s.filled_by(how) > 0; });
    if (always || used) shown.push_back(how);
  }
  return shown;
}

}  // namespace

std::string format_summary(const ProcessResult& result) {
  const std::vector<FillMethod> shown = shown_methods(result);
  std::size_t name_width = 6;
  for (const MarkerSummary& s : result.markers) name_width = std::max(name_width, s.name.size());
  std::string out = fmt::format("{:<{}}  {:>8}", "marker", name_width, "missing");
  for (FillMethod how : shown) out += fmt::format("  {:>12}", to_string(how));
  const bool errors = std::any_of(result.markers.begin(), result.markers.end(),
                                  [](const MarkerSummary& s) { return std::isfinite(s.error_max_mm); });
  out += fmt::format("  {:>13}", "still missing");
  out += errors ? fmt::format("  {:>14}  {:>11}\n", "est.err med mm", "est.err max") : "\n";
  for (const MarkerSummary& s : result.markers) {
    out += fmt::format("{:<{}}  {:>8}", s.name, name_width, s.missing_before);
    for (FillMethod how : shown) out += fmt::format("  {:>12}", s.filled_by(how));
    out += fmt::format("  {:>13}", s.still_missing);
    out += errors ? fmt::format("  {:>14}  {:>11}\n", format_error(s.error_median_mm), format_error(s.error_max_mm))
                  : "\n";
  }
  for (const std::string& note : result.notes) out += "note: " + note + "\n";
  if (result.clean) out += clean::format_report(*result.clean);
  return out;
}

nlohmann::ordered_json parameters_json(const ProcessOptions& options) {
  return {{"clean", options.clean_enabled},
          {"method", options.fill.method},
          {"step_m", options.fill.step_m},
          {"max_gap_frames", options.fill.max_gap_frames},
          {"extrapolate", options.fill.extrapolate},
          {"hankel", options.fill.hankel},
          {"smooth", options.smooth_enabled},
          {"sg_window", options.smooth.window_frames},
          {"sg_order", options.smooth.order}};
}

nlohmann::json summary_json(const ProcessResult& result, const ProcessOptions& options) {
  nlohmann::json markers = nlohmann::json::array();
  for (const MarkerSummary& s : result.markers) {
    nlohmann::json filled = nlohmann::json::object();
    for (FillMethod how : summary_fill_methods()) filled[std::string(to_string(how))] = s.filled_by(how);
    markers.push_back({{"name", s.name}, {"missing_before", s.missing_before}, {"filled", filled},
                       {"still_missing", s.still_missing},
                       {"error_median_mm", error_json(s.error_median_mm)}, {"error_max_mm", error_json(s.error_max_mm)}});
  }
  return {{"parameters", parameters_json(options)}, {"frames", result.capture.n_frames()}, {"markers", markers},
          {"notes", result.notes},
          {"clean", result.clean ? clean::report_json(*result.clean, options.clean) : nlohmann::json(nullptr)}};
}

}  // namespace papilio::pipeline
