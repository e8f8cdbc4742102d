#pragma once
// The one numerical model of papilio: a capture of frames x markers x xyz in millimetres.
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <papilio/core/clean_record.hpp>
#include <papilio/core/expected.hpp>
#include <papilio/core/marker.hpp>

namespace papilio {

inline constexpr double k_nan = std::numeric_limits<double>::quiet_NaN();

// A timed label from the capture (C3D events).
struct Event {
  std::string label;
  double time_s = 0.0;
};

// Positions in millimetres, NaN for a missing sample (all three coordinates NaN together).
// Storage is series-major: each (marker, axis) coordinate is one contiguous run of n_frames doubles,
// so filters and splines work on spans without copying. Every sample carries a FillMethod and an
// estimated error in mm (NaN where none is known); the clean stage's changes ride in `clean`. C3D
// residuals and camera masks ride along when the source had them (empty vectors otherwise).
class Capture {
 public:
  Capture() = default;
  // All samples missing, fill record `missing`.
  Capture(std::size_t n_frames, std::vector<Marker> markers, double rate_hz);
  // Adopts positions already laid out series-major ([(marker * 3 + axis) * n_frames + frame], mm;
  // size 3 * markers * n_frames) without copying them. A sample with any NaN coordinate becomes
  // wholly missing (all three NaN, fill `missing`), the others `measured`; `n_partial` (if given)
  // counts the samples that had only some coordinates NaN.
  Capture(std::size_t n_frames, std::vector<Marker> markers, double rate_hz, std::vector<double> xyz_mm,
          std::size_t* n_partial = nullptr);

  std::size_t n_frames() const { return m_n_frames; }
  std::size_t n_markers() const { return m_markers.size(); }
  double rate_hz() const { return m_rate_hz; }
  void set_rate_hz(double rate_hz) { m_rate_hz = rate_hz; }
  double duration_s() const { return m_rate_hz > 0 ? double(m_n_frames) / m_rate_hz : 0.0; }

  const std::vector<Marker>& markers() const { return m_markers; }
  Marker& marker(std::size_t m) { return m_markers[m]; }
  const Marker& marker(std::size_t m) const { return m_markers[m]; }
  // Index of the first marker with this role / name, if any.
  std::optional<std::size_t> find_role(Role role) const;
  std::optional<std::size_t> find_name(const std::string& name) const;

  // One coordinate series (axis 0..2 = x, y, z) of a marker.
  std::span<double> series(std::size_t marker, int axis);
  std::span<const double> series(std::size_t marker, int axis) const;

  // Every position as stored, [(marker * 3 + axis) * n_frames + frame] (mm, NaN missing), and the
  // fill record and error estimates, [marker * n_frames + frame]: for views without a copy.
  std::span<const double> xyz_mm() const { return m_xyz; }
  std::span<const FillMethod> fill_record() const { return m_fill; }
  std::span<const float> error_record_mm() const { return m_error_mm; }

  // Inline (with is_missing and set_position): the fill and the clean stage read them per sample
  // in their inner loops.
  Eigen::Vector3d position(std::size_t frame, std::size_t marker) const {
    const double* base = m_xyz.data() + marker * 3 * m_n_frames + frame;
    return {base[0], base[m_n_frames], base[2 * m_n_frames]};
  }
  // Sets a sample and its fill record; error_mm NaN = not estimated.
  void set_position(std::size_t frame, std::size_t marker, const Eigen::Vector3d& p_mm,
                    FillMethod how, double error_mm = k_nan) {
    double* base = m_xyz.data() + marker * 3 * m_n_frames + frame;
    base[0] = p_mm.x();
    base[m_n_frames] = p_mm.y();
    base[2 * m_n_frames] = p_mm.z();
    m_fill[index(frame, marker)] = how;
    m_error_mm[index(frame, marker)] = float(error_mm);
  }
  // Marks a sample missing (NaN) with fill record `missing`.
  void clear(std::size_t frame, std::size_t marker);
  bool is_missing(std::size_t frame, std::size_t marker) const {
    const double* base = m_xyz.data() + marker * 3 * m_n_frames + frame;
    return std::isnan(base[0]) || std::isnan(base[m_n_frames]) || std::isnan(base[2 * m_n_frames]);
  }

  FillMethod fill(std::size_t frame, std::size_t marker) const { return m_fill[index(frame, marker)]; }
  void set_fill(std::size_t frame, std::size_t marker, FillMethod how) { m_fill[index(frame, marker)] = how; }
  double error_mm(std::size_t frame, std::size_t marker) const { return m_error_mm[index(frame, marker)]; }
  void set_error_mm(std::size_t frame, std::size_t marker, double e) { m_error_mm[index(frame, marker)] = float(e); }

  // Per-sample C3D quality (residual in mm, -1 invalid; camera bit mask); empty when not known.
  bool has_quality() const { return !m_residual.empty(); }
  void enable_quality();  // allocates residual (NaN) and camera mask (0) arrays
  float residual(std::size_t frame, std::size_t marker) const { return m_residual[index(frame, marker)]; }
  std::uint16_t camera_mask(std::size_t frame, std::size_t marker) const { return m_camera_mask[index(frame, marker)]; }
  void set_quality(std::size_t frame, std::size_t marker, float residual, std::uint16_t mask);

  std::size_t missing_count(std::size_t marker) const;
  std::size_t count_fill(std::size_t marker, FillMethod how) const;

  // Free-form provenance: source file and format, units, parameters and seeds of each stage.
  std::map<std::string, std::string> metadata;
  std::vector<std::string> warnings;
  std::vector<Event> events;
  // What the clean stage changed, per sample, with the input's coordinates (empty until it runs).
  CleanRecord clean;

  // A copy restricted to frames [first, first + count).
  Capture slice(std::size_t first, std::size_t count) const;

 private:
  std::size_t index(std::size_t frame, std::size_t marker) const { return marker * m_n_frames + frame; }

  std::size_t m_n_frames = 0;
  double m_rate_hz = 0.0;
  std::vector<Marker> m_markers;
  std::vector<double> m_xyz;  // [(marker * 3 + axis) * n_frames + frame]
  std::vector<FillMethod> m_fill;
  std::vector<float> m_error_mm;
  std::vector<float> m_residual;
  std::vector<std::uint16_t> m_camera_mask;
};

// The three trajectories the fill works on. Fails (bad_data) naming the missing role.
struct WingSet {
  std::size_t thorax = 0;
  std::size_t right = 0;
  std::size_t left = 0;
};
Expected<WingSet> require_wing_set(const Capture& capture);

// Rejects a rate that is not a finite positive number; `what` names the source for the message.
Status validate_rate(double rate_hz, const std::string& what);

}  // namespace papilio
