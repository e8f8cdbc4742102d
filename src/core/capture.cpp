#include <papilio/core/capture.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>

namespace papilio {

Capture::Capture(std::size_t n_frames, std::vector<Marker> markers, double rate_hz)
    : m_n_frames(n_frames),
      m_rate_hz(rate_hz),
      m_markers(std::move(markers)),
      m_xyz(m_markers.size() * 3 * n_frames, k_nan),
      m_fill(m_markers.size() * n_frames, FillMethod::missing),
      m_error_mm(m_markers.size() * n_frames, float(k_nan)) {}

Capture::Capture(std::size_t n_frames, std::vector<Marker> markers, double rate_hz, std::vector<double> xyz_mm,
                 std::size_t* n_partial)
    : m_n_frames(n_frames),
      m_rate_hz(rate_hz),
      m_markers(std::move(markers)),
      m_xyz(std::move(xyz_mm)),
      m_fill(m_markers.size() * n_frames, FillMethod::measured),
      m_error_mm(m_markers.size() * n_frames, float(k_nan)) {
  assert(m_xyz.size() == m_markers.size() * 3 * n_frames);
  std::size_t partial = 0;
  for (std::size_t m = 0; m < m_markers.size(); ++m) {
    double* x = m_xyz.data() + m * 3 * n_frames;
    double* y = x + n_frames;
    double* z = y + n_frames;
    FillMethod* fill = m_fill.data() + m * n_frames;
    for (std::size_t f = 0; f < n_frames; ++f) {
      const int n_nan = int(std::isnan(x[f])) + int(std::isnan(y[f])) + int(std::isnan(z[f]));
      if (n_nan == 0) continue;
      partial += n_nan < 3 ? 1 : 0;
      x[f] = y[f] = z[f] = k_nan;
      fill[f] = FillMethod::missing;
    }
  }
  if (n_partial) *n_partial = partial;
}

std::optional<std::size_t> Capture::find_role(Role role) const {
  for (std::size_t m = 0; m < m_markers.size(); ++m)
    if (m_markers[m].role == role) return m;
  return std::nullopt;
}

std::optional<std::size_t> Capture::find_name(const std::string& name) const {
  for (std::size_t m = 0; m < m_markers.size(); ++m)
    if (m_markers[m].name == name) return m;
  return std::nullopt;
}

std::span<double> Capture::series(std::size_t marker, int axis) {
  assert(marker < n_markers() && axis >= 0 && axis < 3);
  return {m_xyz.data() + (marker * 3 + std::size_t(axis)) * m_n_frames, m_n_frames};
}

std::span<const double> Capture::series(std::size_t marker, int axis) const {
  assert(marker < n_markers() && axis >= 0 && axis < 3);
  return {m_xyz.data() + (marker * 3 + std::size_t(axis)) * m_n_frames, m_n_frames};
}

void Capture::clear(std::size_t frame, std::size_t marker) {
  set_position(frame, marker, Eigen::Vector3d::Constant(k_nan), FillMethod::missing);
}

void Capture::enable_quality() {
  m_residual.assign(m_markers.size() * m_n_frames, float(k_nan));
  m_camera_mask.assign(m_markers.size() * m_n_frames, 0);
}

void Capture::set_quality(std::size_t frame, std::size_t marker, float residual, std::uint16_t mask) {
  if (!has_quality()) enable_quality();
  m_residual[index(frame, marker)] = residual;
  m_camera_mask[index(frame, marker)] = mask;
}

std::size_t Capture::missing_count(std::size_t marker) const {
  std::size_t n = 0;
  for (std::size_t f = 0; f < m_n_frames; ++f) n += is_missing(f, marker) ? 1 : 0;
  return n;
}

std::size_t Capture::count_fill(std::size_t marker, FillMethod how) const {
  auto first = m_fill.begin() + std::ptrdiff_t(marker * m_n_frames);
  return std::size_t(std::count(first, first + std::ptrdiff_t(m_n_frames), how));
}

Capture Capture::slice(std::size_t first, std::size_t count) const {
  assert(first + count <= m_n_frames);
  Capture out(count, m_markers, m_rate_hz);
  out.metadata = metadata;
  out.warnings = warnings;
  out.clean = clean.slice(first, count);
  if (has_quality()) out.enable_quality();
  for (std::size_t m = 0; m < n_markers(); ++m) {
    for (std::size_t f = 0; f < count; ++f) {
      out.set_position(f, m, position(first + f, m), fill(first + f, m), error_mm(first + f, m));
      if (has_quality()) out.set_quality(f, m, residual(first + f, m), camera_mask(first + f, m));
    }
  }
  const double t0 = m_rate_hz > 0 ? double(first) / m_rate_hz : 0.0;
  const double t1 = m_rate_hz > 0 ? double(first + count) / m_rate_hz : 0.0;
  for (const Event& e : events)
    if (e.time_s >= t0 && e.time_s < t1) out.events.push_back({e.label, e.time_s - t0});
  return out;
}

Expected<WingSet> require_wing_set(const Capture& capture) {
  WingSet set;
  const std::pair<Role, std::size_t*> wanted[] = {
      {Role::thorax, &set.thorax}, {Role::right_wing, &set.right}, {Role::left_wing, &set.left}};
  for (const auto& [role, slot] : wanted) {
    auto index = capture.find_role(role);
    if (!index) return bad_data("no marker has the role " + std::string(to_string(role)));
    *slot = *index;
  }
  return set;
}

Status validate_rate(double rate_hz, const std::string& what) {
  if (!std::isfinite(rate_hz) || rate_hz <= 0)
    return usage_error(what + ": rate must be a finite number of Hz above 0, got " + std::to_string(rate_hz));
  return {};
}

}  // namespace papilio
