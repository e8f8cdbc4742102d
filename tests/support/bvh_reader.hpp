#pragma once
// A small, independent BVH reader for the export tests: joints with offsets and channels, the
// frame count, the frame time and the motion rows. Throws std::runtime_error on malformed text.
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace papilio::test {

struct BvhJoint {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<std::string> channels;  // e.g. Xposition, Zrotation
  std::size_t first_channel = 0;      // column of its first channel in a motion row
};

struct Bvh {
  std::vector<BvhJoint> joints;
  std::size_t n_frames = 0;
  double frame_time_s = 0.0;
  std::vector<std::vector<double>> rows;
  // The joint's local rotation at a frame: the product of its rotation channels in file order.
  Eigen::Matrix3d rotation(std::size_t joint, std::size_t frame) const;
  std::size_t find(const std::string& name) const;
};

Bvh parse_bvh(const std::string& text);

}  // namespace papilio::test
