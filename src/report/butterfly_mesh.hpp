#pragma once
// The low-poly butterfly of the exports, in body axes (+Z forward, +Y up, +X left), millimetres.
// Private to src/report.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include <papilio/report/rig.hpp>

namespace papilio::report::detail {

struct Mesh {
  std::vector<Eigen::Vector3f> positions_mm;
  std::vector<Eigen::Vector3f> normals;  // unit length
  std::vector<std::uint16_t> indices;    // triangles, counter-clockwise seen from outside
};

// A spindle along Z, body_length_mm long, about a tenth of that thick, centred on the origin.
Mesh body_mesh(double body_length_mm);
// A flat wing in the XZ plane starting just beside the origin along its rest span; the forewing
// is span_mm long so that its marker lies on it.
Mesh wing_mesh(Wing wing, double span_mm);

}  // namespace papilio::report::detail
