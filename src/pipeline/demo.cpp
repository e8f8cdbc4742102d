#include <papilio/pipeline/demo.hpp>

#include <cmath>

#include <fmt/core.h>

#include <papilio/io/capture_io.hpp>
#include <papilio/report/flight_report.hpp>
#include <papilio/synth/synth.hpp>

namespace papilio::pipeline {
namespace fs = std::filesystem;

std::vector<TruthError> truth_errors(const Capture& raw, const Capture& processed, const Capture& truth) {
  std::vector<TruthError> errors;
  for (std::size_t m = 0; m < processed.n_markers(); ++m) {
    TruthError e{processed.marker(m).name, 0, 0, 0};
    double filled_sum = 0, all_sum = 0;
    std::size_t all_count = 0;
    for (std::size_t f = 0; f < processed.n_frames(); ++f) {
      if (processed.is_missing(f, m)) continue;
      const double d = (processed.position(f, m) - truth.position(f, m)).norm();
      all_sum += d;
      ++all_count;
      if (raw.is_missing(f, m)) {
        filled_sum += d;
        ++e.filled_samples;
      }
    }
    e.filled_error_mm = e.filled_samples ? filled_sum / double(e.filled_samples) : k_nan;
    e.all_error_mm = all_count ? all_sum / double(all_count) : k_nan;
    errors.push_back(e);
  }
  return errors;
}

namespace {

double missing_frame_fraction(const Capture& capture) {
  std::size_t frames = 0;
  for (std::size_t f = 0; f < capture.n_frames(); ++f) {
    for (std::size_t m = 0; m < capture.n_markers(); ++m) {
      if (capture.is_missing(f, m)) {
        ++frames;
        break;
      }
    }
  }
  return capture.n_frames() ? double(frames) / double(capture.n_frames()) : 0.0;
}

Status ensure_folder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec)) return io_error(dir.string() + ": cannot create the output folder");
  return {};
}

Expected<MethodComparison> compare(const synth::SynthResult& flight, ProcessOptions options,
                                   const std::string& method) {
  options.fill.method = method;
  PAPILIO_TRY(ProcessResult result, process(flight.observed, options));
  return MethodComparison{method, truth_errors(flight.observed, result.capture, flight.truth)};
}

}  // namespace

Expected<DemoResult> run_demo(const DemoOptions& options) {
  PAPILIO_CHECK(options.process.validate());
  PAPILIO_CHECK(ensure_folder(options.out_dir));
  synth::SynthOptions synth_options;
  synth_options.seed = options.seed;
  PAPILIO_TRY(synth::SynthResult flight, synth::generate(synth_options));

  DemoResult result;
  result.input_path = options.out_dir / "synthetic.txt";
  result.truth_path = options.out_dir / "synthetic.truth.txt";
  result.output_path = options.out_dir / "synthetic.processed.txt";
  result.report_path = options.out_dir / "synthetic.report.html";
  result.n_frames = flight.observed.n_frames();
  result.missing_frame_fraction = missing_frame_fraction(flight.observed);
  PAPILIO_CHECK(io::write_capture(result.input_path, flight.observed));
  PAPILIO_CHECK(io::write_capture(result.truth_path, flight.truth, io::WriteOptions{std::nullopt, io::k_exact_numbers}));

  PAPILIO_TRY(result.processed, process(flight.observed, options.process));
  PAPILIO_CHECK(io::write_capture(result.output_path, result.processed.capture));
  PAPILIO_TRY(report::ReportSummary report,
              report::write_flight_report(result.report_path, result.processed.capture, &flight.observed,
                                          result.input_path.string()));
  result.report_warnings = std::move(report.warnings);
  result.comparisons.push_back({options.process.fill.method + " (this run)",
                                truth_errors(flight.observed, result.processed.capture, flight.truth)});
  for (const std::string& method : options.compare_methods) {
    if (method == options.process.fill.method) continue;
    PAPILIO_TRY(MethodComparison c, compare(flight, options.process, method));
    result.comparisons.push_back(std::move(c));
  }
  return result;
}

std::string format_demo(const DemoResult& result) {
  std::string out = fmt::format(
      "synthetic capture: {} frames at 500 Hz, {:.1f}% of frames miss at least one marker\n"
      "  input  {}\n  truth  {}\n  output {}\n\n",
      result.n_frames, 100.0 * result.missing_frame_fraction, result.input_path.string(),
      result.truth_path.string(), result.output_path.string());
  out += format_summary(result.processed);
  out += "\nerror against the ground truth (mean |r - r_true|, mm; filled = samples that were missing)\n";
  out += fmt::format("  {:<22}", "method");
  for (const TruthError& e : result.comparisons.front().markers) out += fmt::format(" {:>10} {:>8}", e.marker + " filled", "all");
  out += '\n';
  for (const MethodComparison& c : result.comparisons) {
    out += fmt::format("  {:<22}", c.method);
    for (const TruthError& e : c.markers) out += fmt::format(" {:>10.2f} {:>8.2f}", e.filled_error_mm, e.all_error_mm);
    out += '\n';
  }
  out += "\nreport: " + result.report_path.string() + " (open it in a browser; it works offline)\n";
  for (const std::string& w : result.report_warnings) out += "  warning: " + w + "\n";
  return out;
}

}  // namespace papilio::pipeline
