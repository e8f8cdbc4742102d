#include <algorithm>
#include <papilio/tune/protocol.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace papilio::tune {
namespace {

// Lengths of the runs of removed frames.
std::vector<std::size_t> gap_lengths(const std::vector<bool>& removed) {
  std::vector<std::size_t> lengths;
  std::size_t run = 0;
  for (bool r : removed) {
    if (r) ++run;
    if (!r && run > 0) lengths.push_back(run), run = 0;
  }
  if (run > 0) lengths.push_back(run);
  return lengths;
}

GapMask gaps(Protocol protocol, std::uint64_t seed, std::size_t n_frames = 240) {
  auto mask = make_gaps(n_frames, {}, GapOptions{protocol, seed});
  EXPECT_TRUE(mask) << (mask ? "" : mask.error().message);
  return mask ? *mask : GapMask{};
}

TEST(TuneProtocol, Random30RemovesAboutThirtyPercent) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const GapMask mask = gaps(Protocol::random30, seed);
    EXPECT_GE(mask.removed_left(), 72u) << "seed " << seed;  // 30% of 240
    EXPECT_LE(mask.removed_left(), 81u) << "seed " << seed;
    EXPECT_EQ(mask.removed_right(), 0u);
  }
}

TEST(TuneProtocol, Random60RemovesAboutSixtyPercent) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const GapMask mask = gaps(Protocol::random60, seed);
    EXPECT_GE(mask.removed_left(), 144u) << "seed " << seed;
    EXPECT_LE(mask.removed_left(), 153u) << "seed " << seed;
  }
}

TEST(TuneProtocol, GapLengthsStayInRange) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    for (std::size_t len : gap_lengths(gaps(Protocol::random60, seed).left)) {
      EXPECT_GE(len, 10u) << "seed " << seed;
      EXPECT_LE(len, 60u) << "seed " << seed;
    }
    for (std::size_t len : gap_lengths(gaps(Protocol::both_wings, seed).left)) {
      EXPECT_GE(len, 10u) << "seed " << seed;
      EXPECT_LE(len, 30u) << "seed " << seed;
    }
  }
}

TEST(TuneProtocol, NeverInFirstOrLastFiveFrames) {
  for (auto protocol : {Protocol::random30, Protocol::random60, Protocol::both_wings}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const GapMask mask = gaps(protocol, seed, 97);
      for (std::size_t f = 0; f < 5; ++f) {
        EXPECT_FALSE(mask.left[f]) << "seed " << seed << " frame " << f;
        EXPECT_FALSE(mask.left[96 - f]) << "seed " << seed << " frame " << 96 - f;
      }
    }
  }
}

TEST(TuneProtocol, SameSeedReproducesDifferentSeedsDiffer) {
  EXPECT_EQ(gaps(Protocol::random30, 7).left, gaps(Protocol::random30, 7).left);
  EXPECT_NE(gaps(Protocol::random30, 7).left, gaps(Protocol::random30, 8).left);
}

TEST(TuneProtocol, BothWingsLongRemovesBothTogetherInStretchesUpToSixtyFrames) {
  std::size_t longest = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const GapMask mask = gaps(Protocol::both_wings_long, seed);
    EXPECT_EQ(mask.left, mask.right);
    EXPECT_GE(mask.removed_left(), 72u) << "seed " << seed;
    for (std::size_t len : gap_lengths(mask.left)) {
      EXPECT_GE(len, 10u) << "seed " << seed;
      EXPECT_LE(len, 60u) << "seed " << seed;
      longest = std::max(longest, len);
    }
  }
  EXPECT_GT(longest, 30u);  // longer than both-wings' stretches
  EXPECT_EQ(protocol_from_string("both-wings-long"), Protocol::both_wings_long);
}

TEST(TuneProtocol, BothWingsRemovesBothTogether) {
  const GapMask mask = gaps(Protocol::both_wings, 3);
  EXPECT_EQ(mask.left, mask.right);
  EXPECT_GE(mask.removed_left(), 72u);
}

TEST(TuneProtocol, PhaseRemovesTheHighestWingFrames) {
  std::vector<double> elevation(100);
  for (std::size_t f = 0; f < 100; ++f) elevation[f] = std::sin(0.3 * double(f));
  const auto mask = make_gaps(100, elevation, GapOptions{Protocol::phase, 1});
  ASSERT_TRUE(mask);
  EXPECT_EQ(mask->removed_left(), 30u);
  double lowest_removed = 10.0, highest_kept = -10.0;
  for (std::size_t f = 5; f < 95; ++f) {
    if (mask->left[f]) lowest_removed = std::min(lowest_removed, elevation[f]);
    else highest_kept = std::max(highest_kept, elevation[f]);
  }
  EXPECT_GE(lowest_removed, highest_kept);
  EXPECT_FALSE(mask->left[2]);  // sin(0.6) is high but inside the margin
}

TEST(TuneProtocol, TooShortFlightIsAnError) {
  const auto mask = make_gaps(15, {}, GapOptions{Protocol::random30, 1});
  ASSERT_FALSE(mask);
  EXPECT_NE(mask.error().message.find("too short"), std::string::npos);
}

TEST(TuneProtocol, NamesRoundTrip) {
  for (auto p : {Protocol::random30, Protocol::random60, Protocol::phase, Protocol::both_wings})
    EXPECT_EQ(protocol_from_string(to_string(p)), p);
  EXPECT_FALSE(protocol_from_string("random45"));
}

}  // namespace
}  // namespace papilio::tune
