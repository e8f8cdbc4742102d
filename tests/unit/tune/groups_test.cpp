#include <papilio/tune/groups.hpp>

#include <gtest/gtest.h>

namespace papilio::tune {
namespace {

TEST(TuneGroups, ReadsTwoColumnsWithComments) {
  const auto rows = parse_groups("# flight butterfly\nflight01.txt b1\n\nflight05.txt  b2  # second\r\n", "g.txt");
  ASSERT_TRUE(rows) << rows.error().message;
  ASSERT_EQ(rows->size(), 2u);
  EXPECT_EQ((*rows)[1].flight, "flight05.txt");
  EXPECT_EQ((*rows)[1].group, "b2");
}

TEST(TuneGroups, WrongColumnCountNamesTheLine) {
  const auto rows = parse_groups("flight01.txt b1\nflight02.txt\n", "g.txt");
  ASSERT_FALSE(rows);
  EXPECT_EQ(rows.error().message, "g.txt: line 2: expected 2 columns (flight, group), found 1");
}

TEST(TuneGroups, MatchesByPathOrFileName) {
  const std::vector<GroupRow> rows{{"flight01.txt", "b1"}, {"data/flight02.txt", "b1"}, {"flight09.txt", "b3"}};
  const auto groups = assign_groups({"../data/flight01.txt", "data/flight02.txt", "x/flight09.txt"}, rows, "g.txt");
  ASSERT_TRUE(groups) << groups.error().message;
  EXPECT_EQ(*groups, (std::vector<std::string>{"b1", "b1", "b3"}));
}

TEST(TuneGroups, MissingFlightIsAnError) {
  const auto groups = assign_groups({"flight07.txt"}, {{"flight01.txt", "b1"}}, "g.txt");
  ASSERT_FALSE(groups);
  EXPECT_EQ(groups.error().message, "g.txt: no group for flight flight07.txt");
}

}  // namespace
}  // namespace papilio::tune
