#include "report/butterfly_mesh.hpp"

#include <cmath>
#include <numbers>

namespace papilio::report::detail {
namespace {

using Eigen::Vector3f;

// Outline of a wing in (span, chord) units of the span length; the root is at span 0.
// Forewing: long, pointed towards the front; hindwing: rounder, behind, with a tail.
const std::vector<std::pair<float, float>>& outline(bool is_forewing) {
  static const std::vector<std::pair<float, float>> k_fore = {
      {0.04f, 0.10f}, {0.35f, 0.22f}, {0.75f, 0.30f}, {1.00f, 0.28f}, {0.95f, 0.05f},
      {0.70f, -0.12f}, {0.35f, -0.18f}, {0.04f, -0.10f}};
  static const std::vector<std::pair<float, float>> k_hind = {
      {0.04f, -0.05f}, {0.35f, -0.08f}, {0.60f, -0.20f}, {0.62f, -0.42f}, {0.45f, -0.55f},
      {0.40f, -0.80f}, {0.30f, -0.60f}, {0.15f, -0.45f}, {0.04f, -0.25f}};
  return is_forewing ? k_fore : k_hind;
}

}  // namespace

Mesh body_mesh(double body_length_mm) {
  Mesh mesh;
  constexpr int k_rings = 9, k_sides = 8;
  const float half = float(body_length_mm / 2);
  const float radius = float(body_length_mm * 0.07);
  mesh.positions_mm.push_back({0, 0, half});
  mesh.normals.push_back({0, 0, 1});
  for (int r = 1; r < k_rings; ++r) {
    const float u = float(r) / k_rings;  // 0 at the head, 1 at the tail
    const float z = half - 2 * half * u;
    const float s = std::sin(std::numbers::pi_v<float> * std::sqrt(u)) * radius;
    for (int k = 0; k < k_sides; ++k) {
      const float a = 2 * std::numbers::pi_v<float> * float(k) / k_sides;
      mesh.positions_mm.push_back({s * std::cos(a), s * std::sin(a), z});
      mesh.normals.push_back(Vector3f(std::cos(a), std::sin(a), 0.3f * (1 - 2 * u)).normalized());
    }
  }
  mesh.positions_mm.push_back({0, 0, -half});
  mesh.normals.push_back({0, 0, -1});
  const auto ring = [](int r, int k) { return std::uint16_t(1 + (r - 1) * k_sides + (k % k_sides)); };
  const std::uint16_t tail = std::uint16_t(mesh.positions_mm.size() - 1);
  for (int k = 0; k < k_sides; ++k) {
    mesh.indices.insert(mesh.indices.end(), {0, ring(1, k), ring(1, k + 1)});
    for (int r = 1; r + 1 < k_rings; ++r)
      mesh.indices.insert(mesh.indices.end(), {ring(r, k), ring(r + 1, k), ring(r + 1, k + 1),
                                               ring(r, k), ring(r + 1, k + 1), ring(r, k + 1)});
    mesh.indices.insert(mesh.indices.end(), {ring(k_rings - 1, k), tail, ring(k_rings - 1, k + 1)});
  }
  return mesh;
}

Mesh wing_mesh(Wing wing, double span_mm) {
  Mesh mesh;
  const bool is_forewing = wing == Wing::forewing_right || wing == Wing::forewing_left;
  const float side = float(rest_span(wing).x());  // -1 right, +1 left
  const float length = float(is_forewing ? span_mm : span_mm * 0.8);
  mesh.positions_mm.push_back({side * 0.02f * length, 0, is_forewing ? 0.0f : -0.1f * length});
  mesh.normals.push_back({0, 1, 0});
  for (const auto& [s, c] : outline(is_forewing)) {
    mesh.positions_mm.push_back({side * s * length, 0, c * length});
    mesh.normals.push_back({0, 1, 0});
  }
  const std::size_t n = mesh.positions_mm.size() - 1;
  for (std::size_t k = 1; k < n; ++k) {
    // Counter-clockwise seen from +Y for both sides (the material is double sided anyway).
    if (side < 0) mesh.indices.insert(mesh.indices.end(), {0, std::uint16_t(k), std::uint16_t(k + 1)});
    else mesh.indices.insert(mesh.indices.end(), {0, std::uint16_t(k + 1), std::uint16_t(k)});
  }
  return mesh;
}

}  // namespace papilio::report::detail
