#pragma once
// The clean stage's record inside the PAPILIO group of a C3D file (layout in docs/c3d.md):
//   PAPILIO:CLEAN_NAMES    char   [width, 5] CleanKind names, index = code
//   PAPILIO:CLEAN_DETAILS  char   [width, n] the details the runs refer to (marker, reason, fragment)
//   PAPILIO:CLEAN_RUNS     float  [5, n <= 255] runs (point 1-based, first frame 1-based, frames,
//                                 kind code, detail index 0-based); CLEAN_RUNS2, ... further runs
//   PAPILIO:CLEAN_RAW      float  [5, n <= 255] the input's coordinates of changed samples (point
//                                 1-based, frame 1-based, x, y, z mm); CLEAN_RAW2, ... further ones
// Only written when the capture has a clean record; samples whose input was missing have no RAW row.
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>

#include "io/detail/c3d_parameters.hpp"

namespace papilio::io::detail {

// Adds the CLEAN_* parameters to group `group_id` (nothing when the record is empty).
void add_clean_parameters(C3dParameterWriter& writer, int group_id, const Capture& capture);

// Restores the clean record from the CLEAN_* parameters, if any; rows that do not fit the capture
// are skipped and counted in one warning.
void apply_clean_parameters(const C3dParameters& params, Capture& capture, std::vector<std::string>& warnings);

// Values in a chunked float parameter NAME, NAME2, NAME3, ... (255 rows of `width` per parameter).
std::vector<double> chunked_numbers(const C3dParameters& params, const std::string& group, const std::string& name);
// Adds `values` (rows of `width`) as NAME, NAME2, ... with at most 255 rows each (at least NAME).
void add_chunked_floats(C3dParameterWriter& writer, int group_id, const std::string& name,
                        const std::string& description, const std::vector<float>& values, std::size_t width);

}  // namespace papilio::io::detail
