#pragma once
// The main job on the embedded default: a synthetic butterfly capture (about 79% of frames miss a
// marker) is generated with its ground truth, filled and smoothed, written out, and compared with
// the truth for each fill method; the HTML report of the result is written beside them.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <papilio/core/expected.hpp>
#include <papilio/pipeline/process.hpp>

namespace papilio::pipeline {

struct DemoOptions {
  std::filesystem::path out_dir = "papilio-demo";  // created if missing
  std::uint64_t seed = 1;                          // of the synthetic capture
  ProcessOptions process;                          // the pipeline under test (defaults: the paper's)
  std::vector<std::string> compare_methods = {"spline", "paper"};  // also run for the error table
};

// Error of one processed capture against the ground truth, per marker.
struct TruthError {
  std::string marker;
  std::size_t filled_samples = 0;   // samples missing in the capture and filled
  double filled_error_mm = 0;       // mean |r - r_true| over those samples (NaN if none)
  double all_error_mm = 0;          // mean |r - r_true| over every non-missing sample
};

struct MethodComparison {
  std::string method;
  std::vector<TruthError> markers;
};

struct DemoResult {
  std::filesystem::path input_path, truth_path, output_path, report_path;
  std::vector<std::string> report_warnings;
  std::size_t n_frames = 0;
  double missing_frame_fraction = 0;  // frames where at least one marker is missing
  ProcessResult processed;            // with DemoOptions::process
  std::vector<MethodComparison> comparisons;  // the chosen pipeline first, then compare_methods
};

Expected<DemoResult> run_demo(const DemoOptions& options);

// Mean position errors of `processed` against `truth`, over the samples missing in `raw`.
std::vector<TruthError> truth_errors(const Capture& raw, const Capture& processed, const Capture& truth);

// The demo's printout: input, summary table, error table.
std::string format_demo(const DemoResult& result);

}  // namespace papilio::pipeline
