#pragma once
// The fill-record sidecar PATH.fill.tsv written beside formats that cannot hold a fill record
// (txt, QTM TSV, TRC, Vicon CSV). Tab separated; '#' comment lines; a header row
// "frame<TAB><m>_fill<TAB><m>_error_mm..." per marker (m = marker name); then one row per frame:
// the 0-based frame index, per marker the FillMethod name (measured, missing, spline, symmetry, ...)
// and the estimated error in mm (nan = not estimated). When the clean stage changed anything, four
// more columns per marker follow all the pairs: <m>_clean ("relabelled:LW", "rejected:spike",
// "fragment:Unlabeled 3", empty when untouched) and <m>_raw_x, _raw_y, _raw_z (the input's
// coordinates of a changed sample, empty otherwise). Readers ignore other trailing columns.
#include <string>
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/format_registry.hpp>

namespace papilio::io {

// True when every sample's record is implied by its value (measured where present, missing where
// NaN), no error is estimated and nothing was cleaned: then no sidecar is needed.
bool fill_record_is_trivial(const Capture& capture);

std::string format_fill_sidecar(const Capture& capture);
// The same through `sink`, in blocks (bounded memory for long captures).
Status write_fill_sidecar(const Capture& capture, const ChunkSink& sink);

// Applies a sidecar to `capture`, matching columns to markers by name. Fails (bad_data) naming
// `source` and the line on malformed content. A frame-count mismatch or an unknown marker name is
// a warning (the sidecar, or that column, is ignored). A record that contradicts the data
// (filled but NaN) is corrected to `missing` with a warning.
Status apply_fill_sidecar(std::string_view text, const std::string& source, Capture& capture);

}  // namespace papilio::io
