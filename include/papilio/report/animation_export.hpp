#pragma once
// The animated butterfly for Blender, Unity and three.js: glTF 2.0 binary (.glb) and BVH.
//
// Both are driven by the rig (rig.hpp): metres in glTF and centimetres in BVH, +Y up (the capture's
// +Z up is converted, (x, y, z) -> (x, z, -y)), the body's +Z forward. Node / joint hierarchy:
// thorax (root: translation + rotation = body frame) with four children forewing_right,
// forewing_left, hindwing_right, hindwing_left, each rotated about the thorax marker; the forewings
// point exactly at their markers, the hindwings follow their forewing (RigOptions::hindwing_follow).
#include <cstddef>
#include <filesystem>
#include <string>

#include <papilio/core/capture.hpp>
#include <papilio/report/rig.hpp>

namespace papilio::report {

struct AnimationOptions {
  // Output frame rate; 0 keeps the capture's rate. Otherwise the markers are low-passed at
  // 0.4 x fps and resampled (resample.hpp) before the rig is built.
  double fps = 0.0;
  RigOptions rig = {};
  Status validate() const;
};

struct AnimationSummary {
  std::size_t n_frames = 0;       // keyframes written
  double rate_hz = 0.0;           // keyframe rate
  double duration_s = 0.0;        // time of the last keyframe: (n_frames - 1) / rate_hz
  std::size_t bridged_samples = 0;
  std::size_t bytes = 0;
};

// The .glb bytes (glTF 2.0 binary, one scene, one animation "flight" with LINEAR samplers keyed
// in seconds). Fails (bad_data) as compute_rig does.
Expected<std::string> glb_bytes(const Capture& capture, const AnimationOptions& options,
                                AnimationSummary* summary = nullptr);

// The .bvh text: HIERARCHY (ROOT thorax with 6 channels, a 3-channel JOINT per wing, rotation
// order Z X Y), MOTION with "Frame Time" = 1 / rate. Fails as compute_rig does.
Expected<std::string> bvh_text(const Capture& capture, const AnimationOptions& options,
                               AnimationSummary* summary = nullptr);

// Writes .glb or .bvh by the extension of `path` (usage error for another extension), atomically.
Expected<AnimationSummary> export_animation(const Capture& capture, const std::filesystem::path& path,
                                            const AnimationOptions& options = {});

}  // namespace papilio::report
