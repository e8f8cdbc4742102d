// C3D through the format table: read_capture / write_capture by extension and by content.
#include <papilio/io/capture_io.hpp>
#include <papilio/io/c3d.hpp>

#include <filesystem>

#include <gtest/gtest.h>

#include "support/c3d_samples.hpp"
#include "support/paths.hpp"

namespace papilio {
namespace {

Capture wing_capture() {
  Capture c(20, {{"thorax", Role::thorax}, {"rwing", Role::right_wing}, {"lwing", Role::left_wing}}, 500.0);
  for (std::size_t f = 0; f < 20; ++f)
    for (std::size_t m = 0; m < 3; ++m) c.set_position(f, m, {double(f), 10.0 * double(m), 5.0}, FillMethod::measured);
  for (std::size_t f = 5; f < 8; ++f) c.set_position(f, 1, c.position(f, 1), FillMethod::symmetry, 0.8);
  return c;
}

TEST(C3dDispatch, ReadsSampleByExtension) {
  io::ReadOptions options;
  options.guess_roles = false;
  auto c = io::read_capture(test::shared_path("data/c3d/c3d.org/sample01/Eb015pi.c3d"), options);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->metadata.at("format"), "c3d");
  EXPECT_EQ(c->n_markers(), 26u);
  EXPECT_EQ(c->n_frames(), 450u);
}

TEST(C3dDispatch, WritesAndReadsBackWithInlineFillRecord) {
  test::TempDir dir;
  ASSERT_TRUE(io::write_capture(dir / "out.c3d", wing_capture()));
  EXPECT_FALSE(std::filesystem::exists(io::fill_sidecar_path(dir / "out.c3d")));  // the record is inline
  auto back = io::read_capture(dir / "out.c3d");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->fill(6, 1), FillMethod::symmetry);
  EXPECT_EQ(back->count_fill(1, FillMethod::symmetry), 3u);
  EXPECT_EQ(back->marker(0).role, Role::thorax);  // guessed by name in read_capture
}

TEST(C3dDispatch, RecognisesC3dContentWithoutTheExtension) {
  test::TempDir dir;
  ASSERT_TRUE(io::write_capture(dir / "out.c3d", wing_capture()));
  std::filesystem::copy_file(dir / "out.c3d", dir / "capture.bin");
  auto back = io::read_capture(dir / "capture.bin");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->metadata.at("format"), "c3d");
}

TEST(C3dDispatch, RateOptionOverridesPointRate) {
  io::ReadOptions options;
  options.rate_hz = 200.0;
  options.guess_roles = false;
  auto c = io::read_capture(test::shared_path("data/c3d/c3d.org/sample21/sample21.c3d"), options);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_DOUBLE_EQ(c->rate_hz(), 200.0);  // sample21 stores 60 Hz for a 200 Hz capture
}

}  // namespace
}  // namespace papilio
