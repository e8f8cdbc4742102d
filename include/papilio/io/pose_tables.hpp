#pragma once
// 3D point tables of the video-digitising and markerless tools (public layouts; docs/formats.md):
// - DLTdv (Hedrick lab) `*xyzpts.csv`: a header `<point>_X,<point>_Y,<point>_Z,...`, one row per
//   frame, NaN (or a blank) for missing; with `*xyzres.csv` beside it (`<point>_dltres,...`, the
//   DLT residual in pixels) read as the residual.
// - Anipose `pose-3d` CSV: `<part>_x,_y,_z,_error,_ncams,_score` per body part, then M_00..M_22,
//   center_0..2 (the axes Anipose applied; kept as metadata) and `fnum` (the frame number); blank
//   cells missing; `_error` (reprojection error, pixels) kept as the residual.
// - DeepLabCut 3D CSV: header rows `scorer`, optional `individuals` (multi-animal projects),
//   `bodyparts`, `coords` (x, y, z), then the frame index and the values; markers are named
//   `<bodypart>` or `<individual>:<bodypart>`.
// None of them states a rate (context.rate_hz is required: a usage error without it) or a unit
// (mm unless --units). Up axis: +Z for DLTdv and Anipose (their calibration decides), -Y for
// DeepLabCut 3D (the first camera's OpenCV frame, +Y down).
#include <optional>
#include <string_view>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/io/parse_context.hpp>

namespace papilio::io {

// Every cell of the first line is `<name>_X`, `<name>_Y`, `<name>_Z` in turn (a last empty cell allowed).
bool looks_like_dltdv_csv(std::string_view head);
// The xyzpts table and, when given, the text of its xyzres file (a residual file whose rows or
// columns do not match is ignored with a warning). Fails (bad_data naming source and line) on a
// header that is not X, Y, Z triples or a cell that is not a number; usage without a rate.
Expected<Capture> parse_dltdv(std::string_view xyzpts, std::optional<std::string_view> xyzres,
                              const ParseContext& context);
// parse_dltdv with the residual file found beside context.path: `NAMExyzpts.csv` -> `NAMExyzres.csv`.
Expected<Capture> parse_dltdv_csv(std::string_view text, const ParseContext& context);

// A header with `<part>_x,<part>_y,<part>_z` and that part's `_error` or `_score`, or a `fnum` column.
bool looks_like_anipose_csv(std::string_view head);
Expected<Capture> parse_anipose_csv(std::string_view text, const ParseContext& context);

// The first cell is `scorer`.
bool looks_like_dlc3d_csv(std::string_view head);
// Fails (bad_data) on a 2D file (coords x, y, likelihood), naming it.
Expected<Capture> parse_dlc3d_csv(std::string_view text, const ParseContext& context);

}  // namespace papilio::io
