#include <papilio/report/animation_export.hpp>

#include <cmath>

#include <papilio/core/atomic_file.hpp>
#include <papilio/report/resample.hpp>

#include "report/export_common.hpp"

namespace papilio::report {

Status AnimationOptions::validate() const {
  if (!std::isfinite(fps) || fps < 0) return usage_error("--fps must be 0 (the capture's rate) or a positive number");
  return rig.validate();
}

namespace detail {

Expected<Rig> rig_for_export(const Capture& capture, const AnimationOptions& options) {
  PAPILIO_CHECK(options.validate());
  PAPILIO_CHECK(validate_rate(capture.rate_hz(), "capture"));
  if (options.fps <= 0) return compute_rig(capture, options.rig);
  PAPILIO_TRY(const Capture resampled, resample(capture, options.fps));
  return compute_rig(resampled, options.rig);
}

AnimationSummary summarize(const Rig& rig, std::size_t bytes) {
  AnimationSummary s;
  s.n_frames = rig.poses.size();
  s.rate_hz = rig.rate_hz;
  s.duration_s = s.n_frames > 0 ? double(s.n_frames - 1) / rig.rate_hz : 0.0;
  s.bridged_samples = rig.bridged_samples;
  s.bytes = bytes;
  return s;
}

}  // namespace detail

Expected<AnimationSummary> export_animation(const Capture& capture, const std::filesystem::path& path,
                                            const AnimationOptions& options) {
  const std::string ext = path.extension().string();
  AnimationSummary summary;
  Expected<std::string> content = std::string();
  if (ext == ".glb") content = glb_bytes(capture, options, &summary);
  else if (ext == ".bvh") content = bvh_text(capture, options, &summary);
  else return usage_error(path.string() + ": unknown animation format '" + ext + "' (use .glb or .bvh)");
  if (!content) return content.error();
  PAPILIO_CHECK(write_file_atomic(path, *content));
  return summary;
}

}  // namespace papilio::report
