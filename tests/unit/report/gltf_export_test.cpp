#include <papilio/report/animation_export.hpp>

#include <cmath>
#include <cstring>
#include <numbers>

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <papilio/analyze/kinematics.hpp>
#include <papilio/io/capture_io.hpp>

#include "support/flapping_flight.hpp"
#include "support/paths.hpp"

namespace papilio::report {
namespace {

tinygltf::Model load(const std::string& bytes) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                              unsigned(bytes.size()));
  if (!ok) throw std::runtime_error("tinygltf: " + err);
  return model;
}

std::vector<float> floats(const tinygltf::Model& m, int accessor) {
  const auto& a = m.accessors.at(std::size_t(accessor));
  const auto& v = m.bufferViews.at(std::size_t(a.bufferView));
  const std::size_t n = a.count * std::size_t(tinygltf::GetNumComponentsInType(std::uint32_t(a.type)));
  std::vector<float> out(n);
  std::memcpy(out.data(), m.buffers.at(std::size_t(v.buffer)).data.data() + v.byteOffset + a.byteOffset, n * sizeof(float));
  return out;
}

// The rotation keyed for `node` at keyframe k.
Eigen::Quaterniond key_rotation(const tinygltf::Model& m, int node, std::size_t k) {
  for (const auto& ch : m.animations.at(0).channels) {
    if (ch.target_node != node || ch.target_path != "rotation") continue;
    const auto q = floats(m, m.animations[0].samplers.at(std::size_t(ch.sampler)).output);
    return Eigen::Quaterniond(q[4 * k + 3], q[4 * k], q[4 * k + 1], q[4 * k + 2]);
  }
  throw std::runtime_error("no rotation channel");
}

std::string glb(const Capture& c, const AnimationOptions& o = {}) {
  auto bytes = glb_bytes(c, o);
  if (!bytes) throw std::runtime_error(bytes.error().message);
  return *bytes;
}

TEST(ReportGltf, HasAThoraxRootWithFourWingChildren) {
  const tinygltf::Model m = load(glb(test::make_flapping_flight()));
  ASSERT_EQ(m.nodes.size(), 5u);
  EXPECT_EQ(m.nodes[0].name, "thorax");
  EXPECT_EQ(m.nodes[0].children, (std::vector<int>{1, 2, 3, 4}));
  EXPECT_EQ(m.nodes[1].name, "forewing_right");
  EXPECT_EQ(m.scenes.at(0).nodes, std::vector<int>{0});
}

TEST(ReportGltf, AnimationLastsAsLongAsTheCapture) {
  const Capture c = test::make_flapping_flight();
  const tinygltf::Model m = load(glb(c));
  ASSERT_EQ(m.animations.size(), 1u);
  const auto& input = m.accessors.at(std::size_t(m.animations[0].samplers[0].input));
  EXPECT_EQ(input.count, c.n_frames());
  EXPECT_NEAR(input.maxValues.at(0), double(c.n_frames() - 1) / c.rate_hz(), 1e-6);
}

TEST(ReportGltf, WingRotationAtAKnownFrameMatchesTheFlappingAngle) {
  const Capture c = test::make_flapping_flight();
  const tinygltf::Model m = load(glb(c));
  const std::size_t k = 71;
  const Eigen::Quaterniond body = key_rotation(m, 0, k);
  const Eigen::Vector3d right = body * (key_rotation(m, 1, k) * Eigen::Vector3d(-1, 0, 0));
  const Eigen::Vector3d left = body * (key_rotation(m, 2, k) * Eigen::Vector3d(1, 0, 0));
  const double beta_deg = std::acos(right.normalized().dot(left.normalized())) * 180.0 / std::numbers::pi;
  EXPECT_NEAR(beta_deg, test::flapping_angle_deg(c, k), 0.01);
}

TEST(ReportGltf, WingRotationsOfARealFlightGiveAnalyzesFlappingAngle) {
  auto c = io::read_capture(test::shared_path("data/butterfly-flights/flight05.txt"));
  ASSERT_TRUE(c) << c.error().message;
  auto k = analyze::compute_kinematics(*c);
  ASSERT_TRUE(k) << k.error().message;
  const tinygltf::Model m = load(glb(*c));
  for (std::size_t frame : {40u, 117u, 200u}) {
    const Eigen::Vector3d right = key_rotation(m, 1, frame) * Eigen::Vector3d(-1, 0, 0);
    const Eigen::Vector3d left = key_rotation(m, 2, frame) * Eigen::Vector3d(1, 0, 0);
    EXPECT_NEAR(test::beta_from_body_spans_deg(right, left), k->beta_deg[frame], 0.01) << "frame " << frame;
  }
}

TEST(ReportGltf, ThoraxTranslationIsInMetresYUp) {
  const Capture c = test::make_flapping_flight();
  const tinygltf::Model m = load(glb(c));
  const auto t = floats(m, m.animations[0].samplers[0].output);
  const Eigen::Vector3d p = c.position(5, 0);
  EXPECT_NEAR(t[15], p.x() / 1000, 1e-6);
  EXPECT_NEAR(t[16], p.z() / 1000, 1e-6);
  EXPECT_NEAR(t[17], -p.y() / 1000, 1e-6);
}

TEST(ReportGltf, ResampledTo24FpsKeepsTheDuration) {
  const Capture c = test::make_flapping_flight({.n_frames = 251});
  const tinygltf::Model m = load(glb(c, {.fps = 24.0}));
  const auto& input = m.accessors.at(std::size_t(m.animations[0].samplers[0].input));
  EXPECT_EQ(input.count, 13u);  // 0, 1/24, ..., 12/24 = 0.5 s
  EXPECT_NEAR(input.maxValues.at(0), 0.5, 1e-6);
}

TEST(ReportGltf, ExportWritesTheFile) {
  test::TempDir dir;
  auto r = export_animation(test::make_flapping_flight(), dir / "flight.glb");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(std::filesystem::file_size(dir / "flight.glb"), r->bytes);
  EXPECT_EQ(r->n_frames, 250u);
}

}  // namespace
}  // namespace papilio::report
