#include "support/bvh_reader.hpp"

#include <numbers>
#include <sstream>
#include <stdexcept>

namespace papilio::test {
namespace {

std::string next(std::istringstream& in) {
  std::string token;
  if (!(in >> token)) throw std::runtime_error("bvh: unexpected end of text");
  return token;
}

void expect(std::istringstream& in, const std::string& want) {
  const std::string got = next(in);
  if (got != want) throw std::runtime_error("bvh: expected '" + want + "', found '" + got + "'");
}

// Reads the body of a joint after its name: { OFFSET CHANNELS (JOINT|End Site)* }.
void read_joint(std::istringstream& in, Bvh& bvh, const std::string& name, int parent, std::size_t& column) {
  BvhJoint joint;
  joint.name = name;
  joint.parent = parent;
  expect(in, "{");
  expect(in, "OFFSET");
  for (int k = 0; k < 3; ++k) joint.offset[k] = std::stod(next(in));
  expect(in, "CHANNELS");
  const int n = std::stoi(next(in));
  for (int k = 0; k < n; ++k) joint.channels.push_back(next(in));
  joint.first_channel = column;
  column += std::size_t(n);
  const int self = int(bvh.joints.size());
  bvh.joints.push_back(joint);
  for (std::string token = next(in); token != "}"; token = next(in)) {
    if (token == "JOINT") {
      const std::string child = next(in);
      read_joint(in, bvh, child, self, column);
    } else if (token == "End") {
      expect(in, "Site");
      expect(in, "{");
      expect(in, "OFFSET");
      for (int k = 0; k < 3; ++k) next(in);
      expect(in, "}");
    } else {
      throw std::runtime_error("bvh: unexpected '" + token + "' in joint " + name);
    }
  }
}

}  // namespace

Bvh parse_bvh(const std::string& text) {
  std::istringstream in(text);
  Bvh bvh;
  std::size_t columns = 0;
  expect(in, "HIERARCHY");
  expect(in, "ROOT");
  const std::string root = next(in);
  read_joint(in, bvh, root, -1, columns);
  expect(in, "MOTION");
  expect(in, "Frames:");
  bvh.n_frames = std::stoul(next(in));
  expect(in, "Frame");
  expect(in, "Time:");
  bvh.frame_time_s = std::stod(next(in));
  for (std::size_t f = 0; f < bvh.n_frames; ++f) {
    std::vector<double> row(columns);
    for (double& v : row) v = std::stod(next(in));
    bvh.rows.push_back(std::move(row));
  }
  std::string extra;
  if (in >> extra) throw std::runtime_error("bvh: trailing data '" + extra + "'");
  return bvh;
}

Eigen::Matrix3d Bvh::rotation(std::size_t joint, std::size_t frame) const {
  const BvhJoint& j = joints.at(joint);
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (std::size_t c = 0; c < j.channels.size(); ++c) {
    const double a = rows.at(frame).at(j.first_channel + c) * std::numbers::pi / 180.0;
    const std::string& ch = j.channels[c];
    if (ch == "Xrotation") r = r * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
    if (ch == "Yrotation") r = r * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
    if (ch == "Zrotation") r = r * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  }
  return r;
}

std::size_t Bvh::find(const std::string& name) const {
  for (std::size_t j = 0; j < joints.size(); ++j)
    if (joints[j].name == name) return j;
  throw std::runtime_error("bvh: no joint " + name);
}

}  // namespace papilio::test
