// Fragments: joined on the right marker, a fragment that fits two gaps, and a ghost left out.
#include <papilio/clean/clean.hpp>

#include <gtest/gtest.h>

#include "unit/clean/clean_support.hpp"

namespace papilio {
namespace {

TEST(CleanFragments, JoinedOnTheirMarkerAndRemoved) {
  synth::FaultOptions faults;
  faults.fragments = 3;
  std::size_t samples = 0, right = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    test::FaultyFlight flight = test::faulty_flight(seed, faults, 0.6);
    Capture cleaned = flight.faulty;
    auto report = clean::clean_capture(cleaned);
    ASSERT_TRUE(report);
    for (const auto& frag : flight.log.fragments) {
      const std::size_t source = *flight.clean.find_name(frag.source);
      for (std::size_t f = frag.first_frame; f < frag.first_frame + frag.n_frames; ++f) {
        ++samples;
        right += test::same_sample(cleaned, flight.clean, f, source, source);
      }
    }
    EXPECT_EQ(cleaned.n_markers() + report->dropped_markers.size(), flight.faulty.n_markers());
  }
  ASSERT_GT(samples, 50u);
  EXPECT_GE(double(right), 0.9 * double(samples)) << right << " of " << samples;
}

// A run of the right wing moved to a fragment column while both wings are missing there.
Capture moved_to_fragment(const Capture& c, std::size_t first, std::size_t n, const std::string& name) {
  std::vector<Marker> markers = c.markers();
  markers.push_back({name, Role::other});
  Capture out(c.n_frames(), markers, c.rate_hz());
  for (std::size_t m = 0; m < c.n_markers(); ++m)
    for (std::size_t f = 0; f < c.n_frames(); ++f) out.set_position(f, m, c.position(f, m), c.fill(f, m));
  for (std::size_t f = first; f < first + n; ++f) {
    out.set_position(f, 3, c.position(f, 1), FillMethod::measured);
    out.clear(f, 1);
    out.clear(f, 2);
  }
  return out;
}

TEST(CleanFragments, AFragmentThatFitsTwoGapsGoesWhereTheBodySaysItBelongs) {
  test::FaultyFlight flight = test::faulty_flight(6, {}, 0.0);
  Capture c = moved_to_fragment(flight.faulty, 120, 20, "Unlabeled 7");
  auto report = clean::clean_capture(c);
  ASSERT_TRUE(report);
  for (std::size_t f = 120; f < 140; ++f) EXPECT_TRUE(test::same_sample(c, flight.faulty, f, 1, 1)) << "frame " << f;
  EXPECT_EQ(c.n_markers(), 3u);
  EXPECT_EQ(c.clean.text(*c.clean.find(125, 1)), "fragment:Unlabeled 7");
}

TEST(CleanFragments, AGhostFarFromTheInsectIsLeftOutWithAWarning) {
  test::FaultyFlight flight = test::faulty_flight(6, {}, 0.0);
  Capture c = moved_to_fragment(flight.faulty, 120, 20, "*3");
  for (std::size_t f = 120; f < 140; ++f)
    c.set_position(f, 3, c.position(f, 3) + Eigen::Vector3d(300, 0, 0), FillMethod::measured);
  auto report = clean::clean_capture(c);
  ASSERT_TRUE(report);
  EXPECT_EQ(c.n_markers(), 4u);
  ASSERT_FALSE(report->warnings.empty());
  EXPECT_NE(report->warnings.back().find("'*3'"), std::string::npos) << report->warnings.back();
}

TEST(CleanFragments, VendorNamesForUnlabelledTrajectories) {
  for (const char* name : {"Unlabeled 1003", "unlabelled_2", "*12", "Unidentified 4", "New 0004", "Fragment-3"})
    EXPECT_TRUE(clean::is_fragment_name(name)) << name;
  for (const char* name : {"RW", "LWing2", "thorax", "T1", "Unlabeled", "*"}) EXPECT_FALSE(clean::is_fragment_name(name)) << name;
}

}  // namespace
}  // namespace papilio
