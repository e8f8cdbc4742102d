#include "io/detail/c3d_papilio.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "io/detail/c3d_clean.hpp"

namespace papilio::io::detail {
namespace {

bool is_listed(const Capture& capture, std::size_t frame, std::size_t marker) {
  const FillMethod how = capture.fill(frame, marker);
  return how != FillMethod::measured && how != FillMethod::missing && !capture.is_missing(frame, marker);
}

void append_marker_runs(const Capture& capture, std::size_t marker, std::vector<FillRun>& runs) {
  std::size_t f = 0;
  while (f < capture.n_frames()) {
    if (!is_listed(capture, f, marker)) {
      ++f;
      continue;
    }
    FillRun run{marker, f, 0, capture.fill(f, marker)};
    while (f < capture.n_frames() && is_listed(capture, f, marker) && capture.fill(f, marker) == run.method) ++f;
    run.n_frames = f - run.first_frame;
    runs.push_back(run);
  }
}

// Applies one run; false when it does not fit the capture or names an unknown method.
bool apply_run(const double* v, Capture& capture) {
  constexpr double k_max_value = 4294967295.0;  // C3D frame counts are 32-bit; beyond it the size_t cast is UB
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(v[i]) || v[i] < 0 || v[i] > k_max_value || v[i] != std::floor(v[i])) return false;
  const auto marker = std::size_t(v[0]), first = std::size_t(v[1]), count = std::size_t(v[2]);
  const auto code = std::size_t(v[3]);
  if (marker < 1 || marker > capture.n_markers() || first < 1 || code >= std::size_t(k_fill_method_count)) return false;
  if (count > capture.n_frames() || first - 1 > capture.n_frames() - count) return false;
  for (std::size_t f = first - 1; f < first - 1 + count; ++f) {
    if (capture.is_missing(f, marker - 1)) continue;
    capture.set_fill(f, marker - 1, FillMethod(code));
    const float residual = capture.has_quality() ? capture.residual(f, marker - 1) : 0.0f;
    capture.set_error_mm(f, marker - 1, residual > 0 ? double(residual) : k_nan);
  }
  return true;
}

// Keys a reader sets for the file it read; written back they would describe the wrong file (the
// up axis of a Motive source, already turned to +Z, would be turned again).
bool is_reader_key(const std::string& key) {
  return key == "format" || key == "source" || key == "units" || key == "processor" || key == "storage" ||
         key == "up_axis" || key == "units_assumed" || key == "residual_units";
}

std::vector<std::string> metadata_entries(const std::map<std::string, std::string>& metadata) {
  std::vector<std::string> entries;
  for (const auto& [key, value] : metadata) {
    if (is_reader_key(key) || key.find('=') != std::string::npos || entries.size() == k_runs_per_parameter) continue;
    entries.push_back((key + "=" + value).substr(0, 255));
  }
  return entries;
}

void restore_metadata(const C3dParameters& params, Capture& capture) {
  for (const std::string& entry : params.strings("PAPILIO", "METADATA")) {
    const std::size_t eq = entry.find('=');
    if (eq == std::string::npos || eq == 0) continue;
    capture.metadata.emplace(entry.substr(0, eq), entry.substr(eq + 1));
  }
}

}  // namespace

std::vector<FillRun> fill_runs(const Capture& capture) {
  std::vector<FillRun> runs;
  for (std::size_t m = 0; m < capture.n_markers(); ++m) append_marker_runs(capture, m, runs);
  return runs;
}

void add_papilio_group(C3dParameterWriter& writer, int group_id, const std::vector<FillRun>& runs,
                       const std::map<std::string, std::string>& metadata) {
  writer.add_group(group_id, "PAPILIO", "papilio fill record (docs/c3d.md)");
  writer.add_strings(group_id, "VERSION", "papilio version that wrote the file",
                     {std::string("papilio ") + PAPILIO_VERSION}, true);
  writer.add_int(group_id, "FORMAT", "layout version of the PAPILIO group", {1}, {});
  std::vector<std::string> names;
  for (int code = 0; code < k_fill_method_count; ++code) names.emplace_back(to_string(FillMethod(code)));
  writer.add_strings(group_id, "FILL_NAMES", "fill method name of each code", names);
  std::vector<float> values;
  for (const FillRun& run : runs)
    for (std::size_t v : {run.marker + 1, run.first_frame + 1, run.n_frames, std::size_t(run.method)})
      values.push_back(float(v));
  add_chunked_floats(writer, group_id, "FILL_RUNS", "point, first frame, frames, fill code of filled runs", values, 4);
  const std::vector<std::string> entries = metadata_entries(metadata);
  if (!entries.empty()) writer.add_strings(group_id, "METADATA", "key=value provenance", entries);
}

bool apply_papilio_group(const C3dParameters& params, Capture& capture, std::vector<std::string>& warnings) {
  if (!params.has_group("PAPILIO")) return false;
  restore_metadata(params, capture);
  const std::vector<double> values = chunked_numbers(params, "PAPILIO", "FILL_RUNS");
  std::size_t n_bad = 0;
  for (std::size_t i = 0; i + 4 <= values.size(); i += 4) n_bad += apply_run(&values[i], capture) ? 0 : 1;
  if (n_bad > 0)
    warnings.push_back(fmt::format("PAPILIO:FILL_RUNS: {} runs outside the capture or with unknown codes were ignored",
                                   n_bad));
  return true;
}

}  // namespace papilio::io::detail
