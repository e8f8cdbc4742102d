#pragma once
// The fill-record sidecar PATH.fill.tsv written beside formats that cannot hold a fill record
// (txt, QTM TSV, TRC, Vicon CSV). Tab separated; '#' comment lines; a header row
// "frame<TAB><m>_fill<TAB><m>_error_mm..." per marker (m = marker name); then one row per frame:
// the 0-based frame index, per marker the FillMethod name (measured, missing, spline, symmetry, ...)
// and the estimated error in mm (nan = not estimated).
#include <string>
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/number_format.hpp>
#include <papilio/io/format_registry.hpp>

namespace papilio::io {

// True when every sample's record is implied by its value (measured where present, missing where
// NaN) and no error is estimated: then no sidecar is needed.
bool fill_record_is_trivial(const Capture& capture);

std::string format_fill_sidecar(const Capture& capture, const NumberFormat& numbers = {});
// The same through `sink`, in blocks (bounded memory for long captures).
Status write_fill_sidecar(const Capture& capture, const ChunkSink& sink, const NumberFormat& numbers = {});

// Applies a sidecar to `capture`, matching columns to markers by name. Fails (bad_data) naming
// `source` and the line on malformed content. A frame-count mismatch or an unknown marker name is
// a warning (the sidecar, or that column, is ignored). A record that contradicts the data
// (filled but NaN) is corrected to `missing` with a warning.
Status apply_fill_sidecar(std::string_view text, const std::string& source, Capture& capture);

}  // namespace papilio::io
