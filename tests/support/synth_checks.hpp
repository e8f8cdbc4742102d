#pragma once
// Independent measurements on captures for the synth and merge tests (no papilio stage code).
#include <cstddef>

#include <Eigen/Core>

#include <papilio/core/capture.hpp>

namespace papilio::test {

// Fraction of frames in which at least one marker is missing.
double any_missing_fraction(const Capture& capture);

// Fraction of frames in which markers a and b are both missing.
double both_missing_fraction(const Capture& capture, std::size_t a, std::size_t b);

// The mirror image of `p` through the vertical plane that holds thorax(frame) and the chord
// thorax(frame + m) - thorax(frame) (clamped to the last m frames), computed with a Householder
// matrix from the horizontal perpendicular of the chord.
Eigen::Vector3d mirror_through_body_plane(const Capture& capture, std::size_t thorax, std::size_t frame,
                                          std::size_t m, const Eigen::Vector3d& p);

// Amplitude (mm) of the best-fitting sine at frequency_hz in a series, after removing a
// quadratic trend (least squares over [1, t, t^2, cos, sin]); residual RMS in *residual_mm.
double sine_amplitude(const std::vector<double>& series, double rate_hz, double frequency_hz,
                      double* residual_mm = nullptr);

// Largest coordinate difference between two captures over samples present in both (NaN if none).
double max_abs_difference(const Capture& a, const Capture& b, std::size_t marker_a, std::size_t marker_b);

}  // namespace papilio::test
