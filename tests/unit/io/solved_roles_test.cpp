// Solved positions (Motive rigid bodies, bones and their markers) are never given a role by
// guessing, and the fill's role error tells a user of a foreign capture what to do.
#include <papilio/io/roles.hpp>

#include <gtest/gtest.h>

#include <papilio/pipeline/process.hpp>

#include "support/io_fixtures.hpp"

namespace papilio::io {
namespace {

// The flapping flight with a fourth marker: a solved rigid body riding on the thorax.
Capture with_solved_body() {
  const Capture base = test::flapping_capture(100);
  Capture c(base.n_frames(), {{"a", Role::other}, {"b", Role::other}, {"c", Role::other}, {"body", Role::other}},
            base.rate_hz());
  for (std::size_t f = 0; f < c.n_frames(); ++f) {
    for (std::size_t m = 0; m < 3; ++m) c.set_position(f, m, base.position(f, m), FillMethod::measured);
    c.set_position(f, 3, base.position(f, 0), FillMethod::solved);
  }
  return c;
}

TEST(SolvedRoles, ASolvedMarkerIsNeverGuessedByNameOrGeometry) {
  Capture c = with_solved_body();
  ASSERT_TRUE(assign_roles(c, {}, true));
  EXPECT_EQ(c.marker(3).role, Role::other);  // "body" would be the thorax by name
  // The three measured markers are still a three-marker butterfly for the geometry guess.
  EXPECT_EQ(c.marker(0).role, Role::thorax);
  EXPECT_EQ(c.marker(1).role, Role::right_wing);
  EXPECT_EQ(c.marker(2).role, Role::left_wing);
}

TEST(SolvedRoles, TheMarkerMapMayStillNameASolvedMarker) {
  Capture c = with_solved_body();
  MarkerMap map;
  map.thorax = "body";
  ASSERT_TRUE(assign_roles(c, map, true));
  EXPECT_EQ(c.marker(3).role, Role::thorax);
}

TEST(SolvedRoles, FillWithoutRolesListsTheMarkersAndTheWayOut) {
  Capture c = with_solved_body();
  const auto result = pipeline::process(c, pipeline::ProcessOptions{});
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().message,
            "no marker has the role thorax (the papilio fill works on a thorax and two wings); markers: 'a' (none), "
            "'b' (none), 'c' (none), 'body' (none, solved: never guessed); name them with --thorax NAME --right-wing "
            "NAME --left-wing NAME (or --markers-map FILE.json), or use --method spline, which fills any capture");
  pipeline::ProcessOptions spline;
  spline.fill.method = "spline";
  EXPECT_TRUE(pipeline::process(c, spline)) << "the spline fills any capture";
}

}  // namespace
}  // namespace papilio::io
