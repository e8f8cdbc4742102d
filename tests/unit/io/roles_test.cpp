#include <papilio/io/roles.hpp>

#include <gtest/gtest.h>

#include "support/io_fixtures.hpp"

namespace papilio::io {
namespace {

Capture unnamed(Capture c, const std::vector<std::string>& names) {
  for (std::size_t m = 0; m < c.n_markers(); ++m) c.marker(m) = {names[m], Role::other};
  return c;
}

TEST(Roles, NamesSuggestRoles) {
  EXPECT_EQ(role_from_marker_name("Thorax"), Role::thorax);
  EXPECT_EQ(role_from_marker_name("body"), Role::thorax);
  EXPECT_EQ(role_from_marker_name("T"), Role::thorax);
  EXPECT_EQ(role_from_marker_name("RW"), Role::right_wing);
  EXPECT_EQ(role_from_marker_name("left"), Role::left_wing);
  EXPECT_EQ(role_from_marker_name("Bfly:L_Wing"), Role::left_wing);
  EXPECT_EQ(role_from_marker_name("RWD"), Role::right_wing_dorsal);
  EXPECT_EQ(role_from_marker_name("left_wing_ventral"), Role::left_wing_ventral);
  EXPECT_EQ(role_from_marker_name("LV"), Role::left_wing_ventral);
  EXPECT_EQ(role_from_marker_name("RTH1"), Role::other);
  EXPECT_EQ(role_from_marker_name("T10"), Role::other);
}

TEST(Roles, ThreeUnnamedMarkersGuessedByGeometry) {
  Capture c = unnamed(test::flapping_capture(100), {"a", "b", "c"});
  ASSERT_TRUE(assign_roles(c, {}, true));
  EXPECT_EQ(c.marker(0).role, Role::thorax);
  EXPECT_EQ(c.marker(1).role, Role::right_wing);
  EXPECT_EQ(c.marker(2).role, Role::left_wing);
  ASSERT_FALSE(c.warnings.empty());
  EXPECT_NE(c.warnings[0].find("guessed roles: thorax=a (geometry)"), std::string::npos) << c.warnings[0];
}

TEST(Roles, GeometryIsIndependentOfMarkerOrder) {
  Capture base = test::flapping_capture(100);
  Capture c(base.n_frames(), {{"x", Role::other}, {"y", Role::other}, {"z", Role::other}}, base.rate_hz());
  const std::size_t order[] = {2, 0, 1};  // x = left, y = thorax, z = right
  for (std::size_t m = 0; m < 3; ++m)
    for (std::size_t f = 0; f < c.n_frames(); ++f) c.set_position(f, m, base.position(f, order[m]), FillMethod::measured);
  ASSERT_TRUE(assign_roles(c, {}, true));
  EXPECT_EQ(c.marker(0).role, Role::left_wing);
  EXPECT_EQ(c.marker(1).role, Role::thorax);
  EXPECT_EQ(c.marker(2).role, Role::right_wing);
}

TEST(Roles, FiveUnnamedMarkersPairIntoDorsalVentral) {
  Capture c = unnamed(test::five_marker_capture(100), {"m1", "m2", "m3", "m4", "m5"});
  ASSERT_TRUE(assign_roles(c, {}, true));
  EXPECT_EQ(c.marker(0).role, Role::thorax);
  EXPECT_EQ(c.marker(1).role, Role::right_wing_dorsal);
  EXPECT_EQ(c.marker(2).role, Role::right_wing_ventral);
  EXPECT_EQ(c.marker(3).role, Role::left_wing_dorsal);
  EXPECT_EQ(c.marker(4).role, Role::left_wing_ventral);
}

TEST(Roles, ExplicitMapWinsAndSwapIsWarned) {
  Capture c = unnamed(test::flapping_capture(100), {"a", "b", "c"});
  MarkerMap map;
  map.thorax = "a";
  map.right_wing = "c";  // really the left wing
  map.left_wing = "b";
  ASSERT_TRUE(assign_roles(c, map, true));
  EXPECT_EQ(c.marker(2).role, Role::right_wing);
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("look swapped"), std::string::npos) << c.warnings[0];
}

TEST(Roles, ExplicitNameThatIsAbsentIsAUsageError) {
  Capture c = test::flapping_capture(10);
  MarkerMap map;
  map.thorax = "Head";
  const auto status = assign_roles(c, map, true);
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::usage);
  EXPECT_NE(status.error().message.find("no marker named 'Head' for thorax (markers: T, RW, LW)"), std::string::npos);
}

TEST(Roles, ManyMarkersAreNotGuessedByGeometry) {
  Capture c(10, {{"a"}, {"b"}, {"c"}, {"d"}}, 100);
  ASSERT_TRUE(assign_roles(c, {}, true));
  for (const Marker& m : c.markers()) EXPECT_EQ(m.role, Role::other);
}

}  // namespace
}  // namespace papilio::io
