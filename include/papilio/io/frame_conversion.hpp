#pragma once
// The two conversions done once, at the io boundary, into papilio's frame: lengths into
// millimetres and the file's up axis onto +Z (right-handed). Readers record what the file says
// (metadata "units", "up_axis"); io::parse_capture applies these on what every reader returns.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::io {

// The axis of a file's frame that points up.
enum class UpAxis : std::uint8_t { pos_x, neg_x, pos_y, neg_y, pos_z, neg_z };

// "+x", "-x", "+y", "-y", "+z", "-z" (case-insensitive; "x" = "+x"); none for anything else.
std::optional<UpAxis> up_axis_from_string(std::string_view text);
std::string_view to_string(UpAxis axis);

// A position in a frame whose up is `up` expressed in papilio's right-handed +Z-up frame, by the
// proper rotation (never a reflection, so left and right stay left and right) that turns `up` onto
// +Z: +z identity; +y (x, y, z) -> (x, -z, y), a +90 deg turn about X (Motive, glTF, OpenSim);
// -y (x, z, -y); +x (-z, y, x); -x (z, y, -x); -z (x, -y, -z). NaN stays NaN.
Eigen::Vector3d to_z_up(UpAxis up, const Eigen::Vector3d& p);
// The same on every position of a capture (the fill record and residuals are unchanged).
void rotate_to_z_up(Capture& capture, UpAxis up);

// Millimetres per unit for a length unit name: mm, cm, m (also millimeter(s)/millimetre(s),
// centimeter(s), meter(s)/metre(s); case-insensitive); none for an unknown unit.
std::optional<double> mm_per_unit(std::string_view unit);
// The short name of a known unit ("Meters" -> "m"); the input unchanged when unknown.
std::string short_unit_name(std::string_view unit);

// Multiplies every position (and, when `residual_too`, every residual) by `factor`.
void scale_positions(Capture& capture, double factor, bool residual_too);

}  // namespace papilio::io
