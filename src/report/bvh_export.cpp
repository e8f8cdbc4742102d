// BVH writer: HIERARCHY with one root joint (thorax) and one joint per wing, MOTION with the real
// frame time. Rotation channels are Zrotation Xrotation Yrotation: a joint's rotation is
// R = Rz(z) * Rx(x) * Ry(y), applied to child-space vectors (the order Blender and MotionBuilder
// read). Units: centimetres, +Y up.
#include <papilio/report/animation_export.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "report/export_common.hpp"

namespace papilio::report {
namespace {

constexpr double k_cm_per_mm = 0.1;

// (z, x, y) angles in degrees with R = Rz(z) Rx(x) Ry(y).
Eigen::Vector3d euler_zxy_deg(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const double x = std::asin(std::clamp(r(2, 1), -1.0, 1.0));
  const double y = std::atan2(-r(2, 0), r(2, 2));
  const double z = std::atan2(-r(0, 1), r(1, 1));
  constexpr double k_deg = 180.0 / std::numbers::pi;
  return {z * k_deg, x * k_deg, y * k_deg};
}

// Hinge of each wing beside the thorax marker (cm): a little to the side, forewings ahead of
// hindwings, so that no bone (the root's tail is the mean of its children's heads) has zero length.
Eigen::Vector3d hinge_cm(Wing wing, double body_cm) {
  const bool is_fore = wing == Wing::forewing_right || wing == Wing::forewing_left;
  return {rest_span(wing).x() * 0.05 * body_cm, 0.0, (is_fore ? 0.1 : -0.05) * body_cm};
}

std::string hierarchy(const Rig& rig) {
  const double body_cm = detail::body_length_mm(rig) * k_cm_per_mm;
  const double span_cm = detail::forewing_span_mm(rig) * k_cm_per_mm;
  std::string out = "HIERARCHY\nROOT thorax\n{\n  OFFSET 0.000000 0.000000 0.000000\n"
                    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
  for (std::size_t w = 0; w < k_wing_count; ++w) {
    const Wing wing = Wing(w);
    const Eigen::Vector3d h = hinge_cm(wing, body_cm);
    const Eigen::Vector3d tip = rest_span(wing) * span_cm * (w < 2 ? 1.0 : 0.8);
    out += fmt::format("  JOINT {}\n  {{\n    OFFSET {:.6f} {:.6f} {:.6f}\n    CHANNELS 3 Zrotation Xrotation Yrotation\n"
                       "    End Site\n    {{\n      OFFSET {:.6f} {:.6f} {:.6f}\n    }}\n  }}\n",
                       wing_name(wing), h.x(), h.y(), h.z(), tip.x(), tip.y(), tip.z());
  }
  out += "}\n";
  return out;
}

std::string motion(const Rig& rig) {
  std::string out = fmt::format("MOTION\nFrames: {}\nFrame Time: {:.9f}\n", rig.poses.size(), 1.0 / rig.rate_hz);
  for (const RigPose& p : rig.poses) {
    const Eigen::Vector3d t = p.p_world_thorax_mm * k_cm_per_mm;
    const Eigen::Vector3d r = euler_zxy_deg(p.q_world_body);
    out += fmt::format("{:.6f} {:.6f} {:.6f} {:.6f} {:.6f} {:.6f}", t.x(), t.y(), t.z(), r[0], r[1], r[2]);
    for (const Eigen::Quaterniond& q : p.q_body_wing) {
      const Eigen::Vector3d a = euler_zxy_deg(q);
      out += fmt::format(" {:.6f} {:.6f} {:.6f}", a[0], a[1], a[2]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace

Expected<std::string> bvh_text(const Capture& capture, const AnimationOptions& options, AnimationSummary* summary) {
  PAPILIO_TRY(const Rig rig, detail::rig_for_export(capture, options));
  std::string text = hierarchy(rig) + motion(rig);
  if (summary) *summary = detail::summarize(rig, text.size());
  return text;
}

}  // namespace papilio::report
