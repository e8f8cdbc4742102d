#include <papilio/io/frame_conversion.hpp>

#include <array>
#include <utility>

#include <papilio/core/name_table.hpp>

#include "io/detail/text_scan.hpp"

namespace papilio::io {
namespace {

constexpr std::array<std::pair<UpAxis, std::string_view>, 6> k_axis_names{{
    {UpAxis::pos_x, "+x"},
    {UpAxis::neg_x, "-x"},
    {UpAxis::pos_y, "+y"},
    {UpAxis::neg_y, "-y"},
    {UpAxis::pos_z, "+z"},
    {UpAxis::neg_z, "-z"},
}};

struct UnitName {
  std::string_view name;
  std::string_view short_name;
  double mm;
};
constexpr std::array<UnitName, 15> k_units{{
    {"mm", "mm", 1.0},          {"millimeter", "mm", 1.0},   {"millimeters", "mm", 1.0},
    {"millimetre", "mm", 1.0},  {"millimetres", "mm", 1.0},  {"cm", "cm", 10.0},
    {"centimeter", "cm", 10.0}, {"centimeters", "cm", 10.0}, {"centimetre", "cm", 10.0},
    {"centimetres", "cm", 10.0}, {"m", "m", 1000.0},         {"meter", "m", 1000.0},
    {"meters", "m", 1000.0},    {"metre", "m", 1000.0},      {"metres", "m", 1000.0},
}};

const UnitName* find_unit(std::string_view unit) {
  const std::string name = detail::lower(detail::trim(unit));
  for (const UnitName& u : k_units)
    if (u.name == name) return &u;
  return nullptr;
}

}  // namespace

std::optional<UpAxis> up_axis_from_string(std::string_view text) {
  std::string name = detail::lower(detail::trim(text));
  if (name.size() == 1) name.insert(0, "+");
  return key_of(k_axis_names, name);
}

std::string_view to_string(UpAxis axis) { return name_of(k_axis_names, axis, "+z"); }

Eigen::Vector3d to_z_up(UpAxis up, const Eigen::Vector3d& p) {
  switch (up) {
    case UpAxis::pos_x: return {-p.z(), p.y(), p.x()};
    case UpAxis::neg_x: return {p.z(), p.y(), -p.x()};
    case UpAxis::pos_y: return {p.x(), -p.z(), p.y()};
    case UpAxis::neg_y: return {p.x(), p.z(), -p.y()};
    case UpAxis::pos_z: break;
    case UpAxis::neg_z: return {p.x(), -p.y(), -p.z()};
  }
  return p;
}

void rotate_to_z_up(Capture& capture, UpAxis up) {
  if (up == UpAxis::pos_z) return;
  for (std::size_t m = 0; m < capture.n_markers(); ++m) {
    const std::array<std::span<double>, 3> s{capture.series(m, 0), capture.series(m, 1), capture.series(m, 2)};
    for (std::size_t f = 0; f < capture.n_frames(); ++f) {
      const Eigen::Vector3d p = to_z_up(up, Eigen::Vector3d(s[0][f], s[1][f], s[2][f]));
      for (int axis = 0; axis < 3; ++axis) s[std::size_t(axis)][f] = p[axis];
    }
  }
}

std::optional<double> mm_per_unit(std::string_view unit) {
  const UnitName* u = find_unit(unit);
  if (!u) return std::nullopt;
  return u->mm;
}

std::string short_unit_name(std::string_view unit) {
  const UnitName* u = find_unit(unit);
  return u ? std::string(u->short_name) : std::string(unit);
}

void scale_positions(Capture& capture, double factor, bool residual_too) {
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    for (int axis = 0; axis < 3; ++axis)
      for (double& v : capture.series(m, axis)) v *= factor;
  if (!residual_too || !capture.has_quality()) return;
  for (std::size_t m = 0; m < capture.n_markers(); ++m)
    for (std::size_t f = 0; f < capture.n_frames(); ++f)
      if (capture.residual(f, m) >= 0)
        capture.set_quality(f, m, float(capture.residual(f, m) * factor), capture.camera_mask(f, m));
}

}  // namespace papilio::io
