#include <papilio/io/vicon_csv.hpp>

#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>

#include "support/io_fixtures.hpp"
#include "support/paths.hpp"

namespace papilio::io {
namespace {

TEST(ViconCsv, SharedFileExactHeaderValues) {
  const auto c = read_capture(test::shared_path("data/csv/vicon-nexus/pyomeca_markers.csv"));
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->metadata.at("format"), "vicon");
  EXPECT_EQ(c->n_markers(), 51u);
  EXPECT_EQ(c->n_frames(), 580u);
  EXPECT_EQ(c->rate_hz(), 100.0);
  EXPECT_EQ(c->marker(0).name, "boite:gauche_ext");
  std::size_t missing = 0;
  for (std::size_t m = 0; m < c->n_markers(); ++m) missing += c->missing_count(m);
  EXPECT_EQ(missing, 305u);
  EXPECT_DOUBLE_EQ(c->series(0, 0)[0], 44.1628);
  EXPECT_DOUBLE_EQ(c->series(0, 2)[1], 675.699);
}

TEST(ViconCsv, StopsAtTheEndOfTheTrajectoriesSection) {
  const std::string text = "Trajectories\n100\n,,S:a,,\nFrame,Sub Frame,X,Y,Z\n,,m,m,m\n1,0,1,2,3\n2,0,,,\n\n"
                           "Model Outputs\n200\n";
  const auto c = parse_vicon_csv(text, "v.csv");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->n_frames(), 2u);
  EXPECT_EQ(c->position(0, 0), Eigen::Vector3d(1000, 2000, 3000));
  EXPECT_TRUE(c->is_missing(1, 0));
}

TEST(ViconCsv, MalformedHeaderNamesTheLine) {
  const auto c = parse_vicon_csv("Trajectories\n100\n,,a,,\nFrame,Sub Frame,X,Y,Z\n", "v.csv");
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().message, "v.csv: line 5: file ends early, expected the units line");
  const auto rate = parse_vicon_csv("Trajectories\nfast\n", "v.csv");
  ASSERT_FALSE(rate);
  EXPECT_EQ(rate.error().message, "v.csv: line 2: expected the rate in Hz, found 'fast'");
}

TEST(ViconCsv, RoundTripKeepsValuesAndMissing) {
  Capture c = test::flapping_capture(20, 100.0);
  c.marker(0).name = "Bfly:T";
  c.clear(5, 1);
  const auto text = format_vicon_csv(c, k_exact_numbers);
  ASSERT_TRUE(text);
  const auto back = parse_vicon_csv(*text, "v.csv");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(test::max_abs_difference(c, *back), 0.0);
  EXPECT_TRUE(test::same_missing_and_fill(c, *back));
  EXPECT_EQ(back->marker(0).name, "Bfly:T");
  EXPECT_EQ(back->rate_hz(), 100.0);
}

}  // namespace
}  // namespace papilio::io
