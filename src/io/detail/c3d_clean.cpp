#include "io/detail/c3d_clean.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

namespace papilio::io::detail {
namespace {

constexpr std::size_t k_rows_per_parameter = 255;  // parameter dimensions are single bytes

std::string chunk_name(const std::string& name, std::size_t chunk) {
  return chunk == 0 ? name : name + std::to_string(chunk + 1);
}

struct CleanRun {
  std::size_t marker = 0, first_frame = 0, n_frames = 0;
  CleanKind kind = CleanKind::none;
  std::uint16_t detail = 0;
};

// Maximal runs of consecutive frames with the same kind and detail, per marker.
std::vector<CleanRun> clean_runs(const CleanRecord& record) {
  std::vector<CleanRun> runs;
  for (std::size_t m = 0; m < record.n_marker_slots(); ++m)
    for (const auto& [frame, entry] : record.marker_entries(m)) {
      CleanRun* last = runs.empty() ? nullptr : &runs.back();
      if (last && last->marker == m && last->first_frame + last->n_frames == frame && last->kind == entry.kind &&
          last->detail == entry.detail) {
        ++last->n_frames;
        continue;
      }
      runs.push_back({m, frame, 1, entry.kind, entry.detail});
    }
  return runs;
}

bool is_index(double v, double limit) { return std::isfinite(v) && v >= 0 && v < limit && v == std::floor(v); }

// One CLEAN_RUNS row applied; false when it does not fit.
bool apply_run(const double* v, const std::vector<std::string>& details, Capture& capture) {
  const double n_frames = double(capture.n_frames());
  if (!is_index(v[0] - 1, double(capture.n_markers())) || !is_index(v[1] - 1, n_frames) ||
      !is_index(v[2], n_frames + 1) || v[1] - 1 + v[2] > n_frames || !is_index(v[3], k_clean_kind_count) ||
      !is_index(v[4], double(details.size())))
    return false;
  const auto marker = std::size_t(v[0]) - 1, first = std::size_t(v[1]) - 1;
  for (std::size_t f = first; f < first + std::size_t(v[2]); ++f)
    capture.clean.set(f, marker, CleanKind(int(v[3])), details[std::size_t(v[4])], Eigen::Vector3d::Constant(k_nan));
  return true;
}

// One CLEAN_RAW row applied to an existing entry; false when it does not fit.
bool apply_raw(const double* v, Capture& capture) {
  if (!is_index(v[0] - 1, double(capture.n_markers())) || !is_index(v[1] - 1, double(capture.n_frames()))) return false;
  const auto marker = std::size_t(v[0]) - 1, frame = std::size_t(v[1]) - 1;
  return capture.clean.set_raw(frame, marker, {v[2], v[3], v[4]});
}

}  // namespace

std::vector<double> chunked_numbers(const C3dParameters& params, const std::string& group, const std::string& name) {
  std::vector<double> values;
  for (std::size_t chunk = 0; params.find(group, chunk_name(name, chunk)); ++chunk) {
    const auto more = params.numbers(group, chunk_name(name, chunk));
    values.insert(values.end(), more.begin(), more.end());
  }
  return values;
}

void add_chunked_floats(C3dParameterWriter& writer, int group_id, const std::string& name,
                        const std::string& description, const std::vector<float>& values, std::size_t width) {
  const std::size_t n_rows = values.size() / width;
  for (std::size_t chunk = 0; chunk == 0 || chunk * k_rows_per_parameter < n_rows; ++chunk) {
    const std::size_t first = chunk * k_rows_per_parameter, last = std::min(n_rows, first + k_rows_per_parameter);
    const std::vector<float> rows(values.begin() + std::ptrdiff_t(std::min(first, n_rows) * width),
                                  values.begin() + std::ptrdiff_t(last * width));
    writer.add_float(group_id, chunk_name(name, chunk), description, rows, {width, rows.size() / width});
  }
}

void add_clean_parameters(C3dParameterWriter& writer, int group_id, const Capture& capture) {
  const CleanRecord& record = capture.clean;
  if (record.empty()) return;
  std::vector<std::string> kinds;
  for (int code = 0; code < k_clean_kind_count; ++code) kinds.emplace_back(to_string(CleanKind(code)));
  writer.add_strings(group_id, "CLEAN_NAMES", "clean kind name of each code", kinds);
  writer.add_strings(group_id, "CLEAN_DETAILS", "details the clean runs refer to", record.details());
  std::vector<float> runs, raw;
  for (const CleanRun& r : clean_runs(record))
    for (std::size_t v : {r.marker + 1, r.first_frame + 1, r.n_frames, std::size_t(r.kind), std::size_t(r.detail)})
      runs.push_back(float(v));
  add_chunked_floats(writer, group_id, "CLEAN_RUNS", "point, first frame, frames, kind, detail of cleaned runs", runs, 5);
  for (std::size_t m = 0; m < record.n_marker_slots(); ++m)
    for (const auto& [frame, entry] : record.marker_entries(m)) {
      if (!entry.raw_mm.allFinite()) continue;
      for (double v : {double(m + 1), double(frame + 1), entry.raw_mm.x(), entry.raw_mm.y(), entry.raw_mm.z()})
        raw.push_back(float(v));
    }
  add_chunked_floats(writer, group_id, "CLEAN_RAW", "point, frame, x, y, z (mm) as the input held them", raw, 5);
}

void apply_clean_parameters(const C3dParameters& params, Capture& capture, std::vector<std::string>& warnings) {
  if (!params.find("PAPILIO", "CLEAN_RUNS")) return;
  const std::vector<std::string> details = params.strings("PAPILIO", "CLEAN_DETAILS");
  const std::vector<double> runs = chunked_numbers(params, "PAPILIO", "CLEAN_RUNS");
  const std::vector<double> raw = chunked_numbers(params, "PAPILIO", "CLEAN_RAW");
  std::size_t n_bad = 0;
  for (std::size_t i = 0; i + 5 <= runs.size(); i += 5) n_bad += apply_run(&runs[i], details, capture) ? 0 : 1;
  for (std::size_t i = 0; i + 5 <= raw.size(); i += 5) n_bad += apply_raw(&raw[i], capture) ? 0 : 1;
  if (n_bad > 0)
    warnings.push_back(fmt::format("PAPILIO:CLEAN_RUNS/CLEAN_RAW: {} rows outside the capture were ignored", n_bad));
}

}  // namespace papilio::io::detail
