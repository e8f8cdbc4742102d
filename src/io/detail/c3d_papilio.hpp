#pragma once
// The PAPILIO parameter group: papilio's fill record inside a C3D file (layout in docs/c3d.md).
//   PAPILIO:VERSION     char    the writing papilio version, e.g. "papilio 0.1.0"
//   PAPILIO:FORMAT      int16   layout version of this group (1)
//   PAPILIO:FILL_NAMES  char    [width, 10] the FillMethod code names, index = code
//   PAPILIO:FILL_RUNS   float   [4, n <= 255] runs (point 1-based, first frame 1-based, frames, code);
//   PAPILIO:FILL_RUNS2, FILL_RUNS3, ...  further runs, 255 per parameter (dimensions are bytes)
// Only samples that have a position and are neither measured nor missing are listed: measured is
// the default of a valid point, missing is the negative residual word.
#include <cstddef>
#include <string>
#include <vector>

#include <papilio/core/capture.hpp>

#include "io/detail/c3d_parameters.hpp"

namespace papilio::io::detail {

struct FillRun {
  std::size_t marker = 0;       // 0-based
  std::size_t first_frame = 0;  // 0-based
  std::size_t n_frames = 0;
  FillMethod method = FillMethod::measured;
};

inline constexpr std::size_t k_runs_per_parameter = 255;

// Maximal runs of equal fill method over consecutive frames of each marker, for samples that have
// a position and whose method is neither measured nor missing.
std::vector<FillRun> fill_runs(const Capture& capture);

// Adds the PAPILIO group (id `group_id`) with the runs split over FILL_RUNS, FILL_RUNS2, ...
void add_papilio_group(C3dParameterWriter& writer, int group_id, const std::vector<FillRun>& runs);

// Restores the fill record from a PAPILIO group: each listed sample that has a position gets its
// method and, as error_mm, its residual (NaN when the residual is 0, i.e. not estimated).
// Returns false when the file has no PAPILIO group; bad runs are skipped with a warning.
bool apply_papilio_group(const C3dParameters& params, Capture& capture, std::vector<std::string>& warnings);

}  // namespace papilio::io::detail
