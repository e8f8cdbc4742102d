#pragma once
// The butterfly rig the animations share (glTF, BVH, the browser report): per frame, the thorax
// position, the body frame and each wing's rotation relative to the body, computed from the thorax
// and the two forewing markers.
//
// Frames and axes. The capture is +Z up, millimetres. The rig is expressed in the glTF convention,
// +Y up: a capture point (x, y, z) becomes (x, z, -y) (a rotation of -90 deg about +X, so
// handedness is kept). The body's own axes follow the glTF asset convention too: +Z forward (the
// direction of travel), +Y up (dorsal), +X to the butterfly's left. At rest the right wings lie
// along -X and the left wings along +X, flat in the body's XZ plane.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <papilio/core/capture.hpp>

namespace papilio::report {

struct RigOptions {
  // Frames between the two thorax samples that give the body direction r_t(i+m) - r_t(i), the
  // step size m of the paper's Section 4.1 (its optimum 8 at 500 Hz), as in analyze::Kinematics.
  std::size_t step_frames = 8;
  // Hindwing rotation as a fraction of its forewing's (slerp from rest): the hindwings follow.
  double hindwing_follow = 0.85;
  Status validate() const;
};

enum class Wing : std::size_t { forewing_right = 0, forewing_left, hindwing_right, hindwing_left };
inline constexpr std::size_t k_wing_count = 4;
const char* wing_name(Wing wing);

// One frame of the rig, +Y up. p_world_thorax_mm: the thorax marker. q_world_body: body axes into
// the world. q_body_wing[w]: wing w's axes into the body frame (identity = rest pose).
struct RigPose {
  Eigen::Vector3d p_world_thorax_mm = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_world_body = Eigen::Quaterniond::Identity();
  std::array<Eigen::Quaterniond, k_wing_count> q_body_wing{
      Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity(),
      Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity()};
};

struct Rig {
  double rate_hz = 0.0;
  std::vector<RigPose> poses;  // one per capture frame
  double forewing_length_mm = 0.0;  // median thorax-to-forewing-marker distance
  std::size_t bridged_samples = 0;  // missing samples bridged by linear interpolation
};

// Capture (+Z up) to rig world (+Y up), same unit: (x, y, z) -> (x, z, -y).
inline Eigen::Vector3d to_y_up(const Eigen::Vector3d& p_z_up) { return {p_z_up.x(), p_z_up.z(), -p_z_up.y()}; }
inline Eigen::Matrix3d z_up_to_y_up() {
  Eigen::Matrix3d c;
  c << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  return c;
}

// Rest span direction of a wing in body axes: -X for right wings, +X for left wings.
Eigen::Vector3d rest_span(Wing wing);

// Builds the rig from the capture's thorax and forewing markers (require_wing_set). Missing samples
// are bridged by linear interpolation (held at the ends) and counted in bridged_samples. The body
// frame: forward = r_t(i+m) - r_t(i) (the last m frames clamped, analyze's body axis); left =
// r_l - r_r made orthogonal to forward (world left of travel when the wings coincide); up =
// forward x left. So the forewing elevations in the body's cross plane give analyze's flapping
// angle beta = 180 - e_R - e_L (the sum does not depend on roll). Each forewing is
// rotated so that its span points from the thorax to its marker exactly, its chord kept as close
// to the body's forward axis as possible (no twist). Fails (bad_data) when a wing-set role is
// absent, a marker has no measured sample, or the capture has fewer than 2 frames.
Expected<Rig> compute_rig(const Capture& capture, const RigOptions& options = {});

// Bridges the missing samples of one marker in place by linear interpolation between the nearest
// present samples (held at the ends); their fill record is left as it was. Returns the number of
// bridged samples, or bad_data naming the marker when it has no sample at all.
Expected<std::size_t> bridge_gaps(Capture& capture, std::size_t marker);

}  // namespace papilio::report
