// What `papilio process x.c3d -o y.c3d` does, through the library: read a C3D capture, fill and
// smooth it, write C3D, read it back with its fill record.
#include <papilio/io/capture_io.hpp>
#include <papilio/pipeline/process.hpp>

#include <gtest/gtest.h>

#include "support/c3d_samples.hpp"
#include "support/mirror_flight.hpp"
#include "support/paths.hpp"

namespace papilio::pipeline {
namespace {

TEST(ProcessC3d, FilledC3dReadsBackWithItsFillRecord) {
  test::TempDir dir;
  Capture gappy = test::mirrored_flight();
  test::cut(gappy, 2, 30, 40);
  test::cut(gappy, 1, 120, 25);
  ASSERT_TRUE(io::write_capture(dir / "in.c3d", gappy));
  auto input = io::read_capture(dir / "in.c3d");
  ASSERT_TRUE(input) << input.error().message;
  EXPECT_EQ(input->missing_count(2), 40u);
  auto result = process(std::move(*input), ProcessOptions{});
  ASSERT_TRUE(result) << result.error().message;
  ASSERT_TRUE(io::write_capture(dir / "out.c3d", result->capture));
  auto back = io::read_capture(dir / "out.c3d");
  ASSERT_TRUE(back) << back.error().message;
  const Capture& filled = result->capture;
  EXPECT_GT(filled.count_fill(2, FillMethod::measured), 0u);
  EXPECT_EQ(back->count_fill(2, FillMethod::measured), filled.count_fill(2, FillMethod::measured));
  for (std::size_t m = 0; m < 3; ++m)
    for (std::size_t f = 0; f < filled.n_frames(); ++f) ASSERT_EQ(back->fill(f, m), filled.fill(f, m)) << f << " " << m;
  EXPECT_LT(test::max_position_difference(filled, *back), 1e-3);
  EXPECT_EQ(back->marker(1).role, filled.marker(1).role);
}

}  // namespace
}  // namespace papilio::pipeline
