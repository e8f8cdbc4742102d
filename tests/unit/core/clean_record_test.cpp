#include <papilio/core/capture.hpp>
#include <papilio/core/clean_record.hpp>

#include <gtest/gtest.h>

namespace papilio {
namespace {

TEST(CleanRecord, KeepsTheInputsCoordinatesAcrossTwoChanges) {
  CleanRecord record;
  record.set(4, 1, CleanKind::relabelled, "LW", {1, 2, 3});
  record.set(4, 1, CleanKind::rejected, "spike", {9, 9, 9});
  const CleanRecord::Entry* entry = record.find(4, 1);
  ASSERT_NE(entry, nullptr);
  EXPECT_EQ(entry->kind, CleanKind::rejected);
  EXPECT_EQ(record.detail(*entry), "spike");
  EXPECT_EQ(entry->raw_mm, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(record.size(), 1u);
  EXPECT_EQ(record.find(4, 0), nullptr);
  EXPECT_EQ(record.find(3, 1), nullptr);
}

TEST(CleanRecord, TextRoundTrips) {
  CleanRecord record;
  record.set(0, 0, CleanKind::fragment, "Unlabeled 1003", {0, 0, 0});
  const std::string text = record.text(*record.find(0, 0));
  EXPECT_EQ(text, "fragment:Unlabeled 1003");
  const auto parsed = parse_clean_text(text);
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->kind, CleanKind::fragment);
  EXPECT_EQ(parsed->detail, "Unlabeled 1003");
  EXPECT_FALSE(parse_clean_text("swapped:LW"));
  EXPECT_EQ(parse_clean_text("rejected")->detail, "");
}

TEST(CleanRecord, SliceRenumbersFramesAndRemapDropsMarkers) {
  CleanRecord record;
  for (std::size_t f : {1u, 5u, 9u}) record.set(f, 2, CleanKind::rejected, "spike", {double(f), 0, 0});
  record.set(5, 0, CleanKind::moved, "RW", {0, 0, 0});
  const CleanRecord sliced = record.slice(4, 5);
  EXPECT_EQ(sliced.size(), 2u);
  ASSERT_NE(sliced.find(1, 2), nullptr);
  EXPECT_EQ(sliced.find(1, 2)->raw_mm.x(), 5.0);
  const CleanRecord remapped = record.remap_markers({std::nullopt, 0, 1});
  EXPECT_EQ(remapped.size(), 3u);
  EXPECT_NE(remapped.find(9, 1), nullptr);
  EXPECT_EQ(remapped.find(5, 0), nullptr);
}

TEST(CleanRecord, CaptureSliceCarriesIt) {
  Capture capture(6, {{"T", Role::thorax}}, 500.0);
  capture.clean.set(3, 0, CleanKind::rejected, "distance", {1, 1, 1});
  EXPECT_NE(capture.slice(2, 3).clean.find(1, 0), nullptr);
  EXPECT_TRUE(capture.slice(4, 2).clean.empty());
}

}  // namespace
}  // namespace papilio
