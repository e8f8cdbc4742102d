// Spikes: recall and precision on synthetic flights, next to gaps and at the capture's ends, and
// never on a smooth trajectory.
#include <papilio/clean/clean.hpp>

#include <set>

#include <gtest/gtest.h>

#include "unit/clean/clean_support.hpp"

namespace papilio {
namespace {

struct Detection {
  std::size_t injected = 0, found = 0, rejected = 0;
};

Detection detect(const test::FaultyFlight& flight, const Capture& cleaned) {
  std::set<std::pair<std::size_t, std::size_t>> injected;
  for (const auto& s : flight.log.spikes)
    for (std::size_t f = s.first_frame; f < s.first_frame + s.n_frames; ++f)
      injected.insert({*flight.faulty.find_name(s.marker), f});
  Detection d;
  d.injected = injected.size();
  for (std::size_t m = 0; m < cleaned.n_markers(); ++m)
    for (const auto& [frame, entry] : cleaned.clean.marker_entries(m)) {
      if (entry.kind != CleanKind::rejected) continue;
      ++d.rejected;
      d.found += injected.count({m, frame});
    }
  return d;
}

TEST(CleanSpikes, RecallAndPrecisionOnSyntheticFlights) {
  synth::FaultOptions faults;
  faults.wing_spike_rate = 0.01;
  faults.thorax_spike_rate = 0.003;
  Detection total;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    test::FaultyFlight flight = test::faulty_flight(seed, faults, 0.5);
    Capture cleaned = flight.faulty;
    ASSERT_TRUE(clean::clean_capture(cleaned));
    const Detection d = detect(flight, cleaned);
    total.injected += d.injected, total.found += d.found, total.rejected += d.rejected;
  }
  ASSERT_GT(total.injected, 50u);
  EXPECT_GE(double(total.found), 0.95 * double(total.injected)) << total.found << " of " << total.injected;
  EXPECT_GE(double(total.found), 0.90 * double(total.rejected)) << total.found << " of " << total.rejected << " rejected";
}

// One sample of the right wing pushed by 12 mm at `frame`.
Capture with_spike(Capture c, std::size_t frame) {
  c.set_position(frame, 1, c.position(frame, 1) + Eigen::Vector3d(0, 0, 12), FillMethod::measured);
  return c;
}

TEST(CleanSpikes, FoundNextToAGapAndAtBothEnds) {
  test::FaultyFlight flight = test::faulty_flight(3, {}, 0.0);
  Capture c = flight.faulty;
  for (std::size_t f = 100; f < 110; ++f) c.clear(f, 1);
  for (std::size_t frame : {std::size_t(0), std::size_t(110), std::size_t(99), c.n_frames() - 1}) {
    Capture cleaned = with_spike(c, frame);
    ASSERT_TRUE(clean::clean_capture(cleaned));
    const CleanRecord::Entry* e = cleaned.clean.find(frame, 1);
    ASSERT_NE(e, nullptr) << "frame " << frame;
    EXPECT_EQ(cleaned.clean.text(*e), "rejected:spike");
    EXPECT_TRUE(cleaned.is_missing(frame, 1));
    EXPECT_LE(cleaned.clean.size(), 2u) << "frame " << frame;
  }
}

TEST(CleanSpikes, ASmoothFlightLosesNothing) {
  test::FaultyFlight flight = test::faulty_flight(9, {}, 0.0);
  Capture cleaned = flight.truth;  // noise-free
  auto report = clean::clean_capture(cleaned);
  ASSERT_TRUE(report);
  EXPECT_EQ(report->samples_changed(), 0u);
}

TEST(CleanSpikes, RejectedSamplesKeepTheirCoordinatesInTheRecord) {
  test::FaultyFlight flight = test::faulty_flight(3, {}, 0.0);
  Capture cleaned = with_spike(flight.faulty, 50);
  const Eigen::Vector3d spiked = cleaned.position(50, 1);
  ASSERT_TRUE(clean::clean_capture(cleaned));
  ASSERT_NE(cleaned.clean.find(50, 1), nullptr);
  EXPECT_EQ(cleaned.clean.find(50, 1)->raw_mm, spiked);
}

}  // namespace
}  // namespace papilio
