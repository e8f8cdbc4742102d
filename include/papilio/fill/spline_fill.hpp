#pragma once
// Per-coordinate cubic spline fill (paper Section 4.1 for the thorax and for frames with both wings
// missing; the `spline` baseline of Section 5.1 for everything).
#include <cstddef>

#include <papilio/core/capture.hpp>
#include <papilio/fill/registry.hpp>

namespace papilio::fill {

struct SplineFillCount {
  std::size_t interpolated = 0;  // samples between two known frames (FillMethod::spline)
  std::size_t extrapolated = 0;  // samples beyond the known frames (FillMethod::extrapolated)
};

// Fills the missing samples of one marker by a not-a-knot cubic spline of each coordinate through
// all its known (finite) samples, whatever their fill record. Samples before the first / after the
// last known frame are filled only if `extrapolate`. A marker with no known sample is unchanged.
SplineFillCount spline_fill_marker(Capture& capture, std::size_t marker, bool extrapolate);

// The `spline` method: spline_fill_marker on every marker. Fails (bad_data) when a thorax or wing
// marker is missing in every frame; other all-missing markers are noted and left.
Expected<FillReport> spline_fill(Capture& capture, const FillOptions& options);

// Fails (bad_data) naming the first thorax/wing marker missing in every frame.
Status check_no_empty_wing_markers(const Capture& capture);

}  // namespace papilio::fill
