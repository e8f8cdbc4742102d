#pragma once
// The self-contained browser report: one HTML file with every script and style inlined and the
// data embedded as JSON, so it opens offline in any browser (nothing is fetched at view time).
#include <filesystem>
#include <string>

#include <papilio/core/capture.hpp>
#include <papilio/report/report_data.hpp>

namespace papilio::report {

// The data the page reads, as JSON: positions +Y up in mm (capture +Z up converted), rounded to
// 1 micrometre, NaN as null; per-sample fill codes and per-marker counts; the rig (rig.hpp) and
// its meshes when the capture has the wing set (a warning otherwise); the figures and Table 2 row
// of `extras`. `raw` (the capture before fill, may be null) is drawn against `processed` when its
// frame count matches; its markers are matched by name.
std::string report_json(const Capture& processed, const Capture* raw, const ReportData& extras);

// The whole HTML page (about 650 kB of script plus the data).
std::string render_html(const Capture& processed, const Capture* raw, const ReportData& extras);

// Writes render_html(...) to path atomically. Fails (io) naming the path.
Status write_html(const std::filesystem::path& path, const Capture& processed, const Capture* raw,
                  const ReportData& extras);

}  // namespace papilio::report
