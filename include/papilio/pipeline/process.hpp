#pragma once
// The paper's processing (Section 4.1-4.2) as one call: fill the gaps by the chosen method, then
// Savitzky-Golay smoothing of every marker's finite runs. What `papilio process` runs.
#include <array>
#include <chrono>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include <papilio/clean/clean.hpp>
#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/fill/options.hpp>
#include <papilio/smooth/savgol.hpp>

namespace papilio::pipeline {

struct ProcessOptions {
  clean::CleanOptions clean;
  bool clean_enabled = true;   // CLI --no-clean clears it: the output is then the fill's alone
  fill::FillOptions fill;
  bool fill_enabled = true;    // CLI --no-fill clears it: nothing is filled (bench/compare.sh's I/O floor)
  smooth::SavgolOptions smooth;
  bool smooth_enabled = true;  // CLI --no-smooth clears it
  // Worker threads of the stages' loops (0 = every core); 1 when the caller runs
  // several captures side by side itself. Never changes the result.
  std::size_t n_threads = 0;
  // Fails (usage) naming the CLI option at fault; clean and smoothing options only when enabled.
  Status validate_fields() const;
  // validate_fields, and settings that only make sense together: the Hankel predictor turned off
  // with a fill method other than papilio is refused (it would change nothing).
  Status validate() const;
};

// Reads {"method": "paper", "step_m": 8, "sg_window": 19, "sg_order": 13, "clean": true} (every key optional)
// over `base`. Fails naming the file: io (unreadable), bad_data (not JSON, not an object, a value of
// the wrong type, an unknown key, which it names), usage (values that fail validate_fields(); the
// combinations validate() checks are left to the caller, after its flags have overridden the file).
Expected<ProcessOptions> load_params(const std::filesystem::path& path, ProcessOptions base = {});
// The same on text already read; `source` names it in messages.
Expected<ProcessOptions> parse_params(std::string_view json_text, const std::string& source, ProcessOptions base = {});

// What a caller sets over the defaults and a params file (CLI flags, Python keywords); unset
// fields keep the value below them.
struct ProcessOverrides {
  std::optional<std::string> method;
  std::optional<std::size_t> step_m, max_gap_frames, sg_window, sg_order, n_threads;
  std::optional<bool> smooth, extrapolate;
  std::optional<bool> fill;                          // the fill on or off (--no-fill)
  std::optional<bool> clean;                         // the clean stage on or off
  std::optional<clean::CleanOptions> clean_options;  // its options
  std::optional<bool> hankel;                        // the Hankel predictor on or off (--no-hankel)
};

// The defaults, then the params file (load_params) when given, then `overrides`; validated.
// Fails as load_params and ProcessOptions::validate do.
Expected<ProcessOptions> resolve_process_options(const std::optional<std::filesystem::path>& params,
                                                 const ProcessOverrides& overrides);

// Per marker: how many samples were missing, how each was filled, how many are still missing.
struct MarkerSummary {
  std::string name;
  std::size_t missing_before = 0;
  std::array<std::size_t, k_fill_method_count> filled{};  // indexed by FillMethod
  std::size_t still_missing = 0;
  // Estimated error (Capture::error_mm) of the filled samples that have one: median and max, mm;
  // NaN when none has an estimate.
  double error_median_mm = k_nan;
  double error_max_mm = k_nan;
  std::size_t filled_by(FillMethod how) const { return filled[std::size_t(how)]; }
};

// Wall-clock seconds from `start` to now (stage timings).
double seconds_since(std::chrono::steady_clock::time_point start);

// Wall-clock seconds of the processing stages (I/O excluded), for the benchmarks.
struct StageSeconds {
  double clean_s = 0.0;   // the clean stage
  double fill_s = 0.0;    // dorsal/ventral merge and gap fill
  double smooth_s = 0.0;  // Savitzky-Golay
};

struct ProcessResult {
  Capture capture;
  std::optional<clean::CleanReport> clean;  // what the clean stage did (none with --no-clean)
  std::vector<MarkerSummary> markers;
  std::vector<std::string> notes;  // end gaps left missing, runs too short to smooth, fallbacks
  StageSeconds seconds;
};

// Cleans (clean::clean_capture, unless clean_enabled is false), fills and smooths `input`. A five-marker capture (dorsal/ventral roles) is first merged into one
// marker per wing (fill::merge_dorsal_ventral, body axis step = step_m). Measured samples are never changed by the fill (smoothing then
// smooths every finite run, measured and filled alike; the fill record is kept). The parameters
// are recorded in capture.metadata ("method", "step_m", "sg_window", "sg_order", "smooth",
// "extrapolate"). Fails: usage (invalid options), bad_data (no frames, smoothing window longer
// than the capture -- suggesting --sg-window --, a thorax or wing marker missing in every frame).
Expected<ProcessResult> process(Capture input, const ProcessOptions& options);

// The fill methods that appear as columns of the summary (those that can fill a sample).
std::vector<FillMethod> summary_fill_methods();

// A plain-text table: marker, missing before, filled by each method, still missing, estimated error
// (median / max mm, when any sample has one); then notes (end gaps, long gaps, fallbacks); then
// what the clean stage changed.
std::string format_summary(const ProcessResult& result);

// The settings a run used: {"clean", "method", "step_m", "max_gap_frames", "extrapolate", "hankel",
// "smooth", "sg_window", "sg_order"}; process and batch summaries carry it.
nlohmann::ordered_json parameters_json(const ProcessOptions& options);

// {"parameters": parameters_json(options), "markers": [{"name", "missing_before", "filled": {"spline": n, ...},
// "still_missing", "error_median_mm", "error_max_mm" (null when none)}], "notes": [...],
// "clean": clean::report_json(...) or null with --no-clean}.
nlohmann::json summary_json(const ProcessResult& result, const ProcessOptions& options);

}  // namespace papilio::pipeline
