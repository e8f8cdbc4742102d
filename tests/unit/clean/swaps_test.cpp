// Swapped labels: right/left from a clap (also while one wing is missing), dorsal/ventral, thorax/wing.
#include <papilio/clean/clean.hpp>

#include <gtest/gtest.h>

#include "unit/clean/clean_support.hpp"

namespace papilio {
namespace {

synth::FaultOptions swaps_only(std::size_t n) {
  synth::FaultOptions o;
  o.swaps = n;
  return o;
}

// Frames of the injected swaps where both wings are seen, and how many came back right.
std::pair<std::size_t, std::size_t> restored(const test::FaultyFlight& flight, const Capture& cleaned) {
  std::size_t frames = 0, right = 0;
  for (const auto& s : flight.log.swaps)
    for (std::size_t f = s.first_frame; f < s.first_frame + s.n_frames; ++f) {
      if (flight.faulty.is_missing(f, 1) || flight.faulty.is_missing(f, 2)) continue;
      ++frames;
      right += test::same_sample(cleaned, flight.clean, f, 1, 1) && test::same_sample(cleaned, flight.clean, f, 2, 2);
    }
  return {frames, right};
}

TEST(CleanSwaps, RestoresSwapsThatStartAtAClap) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    test::FaultyFlight flight = test::faulty_flight(seed, swaps_only(3));
    ASSERT_EQ(flight.log.swaps.size(), 3u) << "seed " << seed;
    Capture cleaned = flight.faulty;
    ASSERT_TRUE(clean::clean_capture(cleaned));
    const auto [frames, right] = restored(flight, cleaned);
    ASSERT_GT(frames, 0u);
    EXPECT_GE(double(right), 0.97 * double(frames)) << "seed " << seed << ": " << right << " of " << frames;
  }
}

TEST(CleanSwaps, ASwapStartingExactlyAtTheClapFrameIsUndoneFromThatFrame) {
  test::FaultyFlight flight = test::faulty_flight(7, swaps_only(1), 0.0);
  const auto& swap = flight.log.swaps.at(0);
  Capture cleaned = flight.faulty;
  ASSERT_TRUE(clean::clean_capture(cleaned));
  for (std::size_t f = swap.first_frame; f < swap.first_frame + swap.n_frames; ++f) {
    ASSERT_NE(cleaned.clean.find(f, 1), nullptr) << "frame " << f;
    EXPECT_EQ(cleaned.clean.text(*cleaned.clean.find(f, 1)), "relabelled:LW");
  }
  EXPECT_EQ(cleaned.clean.find(swap.first_frame - 1, 1), nullptr);
  EXPECT_EQ(cleaned.clean.find(swap.first_frame + swap.n_frames, 1), nullptr);
}

TEST(CleanSwaps, ASwapWhileOneWingIsMissingIsUndone) {
  test::FaultyFlight flight = test::faulty_flight(11, swaps_only(1), 0.0);
  const auto& swap = flight.log.swaps.at(0);
  // The left column (which holds the right wing during the swap) is lost for most of it.
  for (std::size_t f = swap.first_frame + 2; f < swap.first_frame + swap.n_frames - 2; ++f) flight.faulty.clear(f, 2);
  Capture cleaned = flight.faulty;
  ASSERT_TRUE(clean::clean_capture(cleaned));
  for (std::size_t f = swap.first_frame + 2; f < swap.first_frame + swap.n_frames - 2; ++f) {
    EXPECT_TRUE(cleaned.is_missing(f, 1)) << "frame " << f;  // the right wing was the lost one
    EXPECT_TRUE(test::same_sample(cleaned, flight.clean, f, 2, 2)) << "frame " << f;
  }
}

TEST(CleanSwaps, NothingIsRelabelledOnAFlightWithoutSwaps) {
  for (std::uint64_t seed : {21u, 22u, 23u}) {
    test::FaultyFlight flight = test::faulty_flight(seed, swaps_only(0), 0.79);
    Capture cleaned = flight.faulty;
    auto report = clean::clean_capture(cleaned);
    ASSERT_TRUE(report);
    EXPECT_EQ(report->samples[std::size_t(CleanKind::relabelled)], 0u) << "seed " << seed;
  }
}

TEST(CleanSwaps, ThoraxAndWingExchangedAreRestored) {
  test::FaultyFlight flight = test::faulty_flight(5, swaps_only(0), 0.0);
  Capture faulty = flight.faulty;
  for (std::size_t f = 200; f < 240; ++f) {
    const Eigen::Vector3d t = faulty.position(f, 0), r = faulty.position(f, 1);
    faulty.set_position(f, 0, r, FillMethod::measured);
    faulty.set_position(f, 1, t, FillMethod::measured);
  }
  Capture cleaned = faulty;
  ASSERT_TRUE(clean::clean_capture(cleaned));
  for (std::size_t f = 200; f < 240; ++f) {
    EXPECT_TRUE(test::same_sample(cleaned, flight.clean, f, 0, 0)) << "frame " << f;
    EXPECT_TRUE(test::same_sample(cleaned, flight.clean, f, 1, 1)) << "frame " << f;
  }
}

TEST(CleanSwaps, DorsalAndVentralExchangedWithinAWingAreRestored) {
  synth::SynthOptions options;
  options.seed = 4;
  options.markers = 5;
  options.missing_fraction = 0.3;
  auto flight = synth::generate(options);
  ASSERT_TRUE(flight);
  Capture faulty = flight->observed;
  const std::size_t d = *faulty.find_name("RWD"), v = *faulty.find_name("RWV");
  for (std::size_t f = 100; f < 140; ++f) {
    const Eigen::Vector3d a = faulty.position(f, d), b = faulty.position(f, v);
    faulty.set_position(f, d, b, a.allFinite() ? FillMethod::measured : FillMethod::missing);
    faulty.set_position(f, v, a, b.allFinite() ? FillMethod::measured : FillMethod::missing);
  }
  Capture cleaned = faulty;
  ASSERT_TRUE(clean::clean_capture(cleaned));
  std::size_t both = 0, right = 0;
  for (std::size_t f = 100; f < 140; ++f) {
    if (faulty.is_missing(f, d) || faulty.is_missing(f, v)) continue;
    ++both;
    right += test::same_sample(cleaned, flight->observed, f, d, d) && test::same_sample(cleaned, flight->observed, f, v, v);
  }
  ASSERT_GT(both, 10u);
  EXPECT_EQ(right, both);
}

}  // namespace
}  // namespace papilio

namespace papilio {
namespace {

TEST(CleanSwaps, TheFillRecordTravelsWithEveryExchangedSample) {
  synth::FaultOptions faults;
  faults.swaps = 3;
  test::FaultyFlight flight = test::faulty_flight(8, faults, 0.6);
  Capture cleaned = flight.faulty;
  ASSERT_TRUE(clean::clean_capture(cleaned));
  ASSERT_FALSE(cleaned.clean.empty());
  for (std::size_t m = 0; m < cleaned.n_markers(); ++m)
    for (std::size_t f = 0; f < cleaned.n_frames(); ++f)
      EXPECT_EQ(cleaned.is_missing(f, m), cleaned.fill(f, m) == FillMethod::missing) << "marker " << m << " frame " << f;
}

}  // namespace
}  // namespace papilio
