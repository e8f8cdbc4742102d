#include "support/motive_writer.hpp"

#include <cmath>

#include <fmt/format.h>

namespace papilio::test {
namespace {

double units_per_mm(const std::string& units) {
  return units == "Meters" ? 1e-3 : units == "Centimeters" ? 0.1 : 1.0;
}

std::string header(const Capture& c, const MotiveWriteOptions& o, const char* eol) {
  std::string out;
  if (o.key_line)
    out += fmt::format("Format Version,1.23,Take Name,synthetic,Take Notes,,Capture Frame Rate,{0},Export Frame "
                       "Rate,{0},Capture Start Time,2024-05-01 10.11.12.134 AM,Capture Start Frame,{1},Total Frames "
                       "in Take,{2},Total Exported Frames,{2},Rotation Type,Quaternion,Length Units,{3},Coordinate "
                       "Space,Global{4},{4}",
                       c.rate_hz(), o.first_frame, c.n_frames(), o.length_units, eol);
  std::string type = ",Type", name = ",Name", id = ",ID", measure = ",", axes = "Frame,Time (Seconds)";
  for (std::size_t m = 0; m < c.n_markers(); ++m)
    for (const char* axis : {"X", "Y", "Z"}) {
      type += ",Marker";
      name += "," + c.marker(m).name;
      id += fmt::format(",{}", m + 1);
      measure += ",Position";
      axes += std::string(",") + axis;
    }
  return out + type + eol + name + eol + id + eol + measure + eol + axes + eol;
}

}  // namespace

std::string motive_csv_text(const Capture& c, const MotiveWriteOptions& o) {
  const char* eol = o.crlf ? "\r\n" : "\n";
  std::string out = header(c, o, eol);
  const double scale = units_per_mm(o.length_units);
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    out += fmt::format("{},{:.6f}", o.first_frame + f, double(f) / c.rate_hz());
    for (std::size_t m = 0; m < c.n_markers(); ++m) {
      const Eigen::Vector3d p = c.position(f, m);
      const Eigen::Vector3d y_up(p.x(), p.z(), -p.y());  // papilio +Z up -> Motive +Y up
      for (int k = 0; k < 3; ++k) out += std::isnan(y_up[k]) ? std::string(",") : fmt::format(",{}", y_up[k] * scale);
    }
    out += eol;
  }
  return out;
}

}  // namespace papilio::test
