// The text writers' numbers: 0.001 mm by default (the resolution QTM writes), the shortest exact
// form with --exact (io/number_format.hpp).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>
#include <papilio/io/txt_format.hpp>

#include "io/detail/block_writer.hpp"
#include "support/io_fixtures.hpp"
#include "support/paths.hpp"

namespace papilio::io {
namespace {

std::string written(double v, NumberFormat f = {}) {
  char text[32];
  return std::string(text, detail::write_number(text, v, f));
}

TEST(NumberFormat, FixedDecimalsRoundHalfAwayFromZero) {
  EXPECT_EQ(written(-12.34567), "-12.346");
  EXPECT_EQ(written(227.50360388384007), "227.504");
  EXPECT_EQ(written(0.0), "0.000");
  EXPECT_EQ(written(-0.0001), "0.000");  // never "-0.000"
  EXPECT_EQ(written(5.0, {0, false}), "5");
  EXPECT_EQ(written(0.04, {1, false}), "0.0");
  EXPECT_EQ(written(1234567.1, {2, false}), "1234567.10");
  EXPECT_EQ(written(std::nan(""), {}), "nan");
}

TEST(NumberFormat, ExactIsTheShortestRoundTrip) {
  EXPECT_EQ(written(227.50360388384007, k_exact_numbers), "227.50360388384007");
  EXPECT_EQ(written(0.1, k_exact_numbers), "0.1");
}

TEST(NumberFormat, DecimalsOutsideZeroToNineAreRefused) {
  EXPECT_FALSE(NumberFormat({10, false}).validate());
  EXPECT_FALSE(NumberFormat({-1, false}).validate());
  EXPECT_TRUE(NumberFormat({9, false}).validate());
}

// Every text writer at the default keeps each coordinate within half a thousandth of a mm, and a
// shared flight's txt comes back in less than half the bytes of the exact form.
TEST(NumberFormat, EveryTextWriterKeepsAThousandthOfAMillimetre) {
  const auto flight = read_capture(test::shared_path("data/butterfly-flights/flight06.txt"));
  ASSERT_TRUE(flight);
  for (const char* name : {"out.txt", "out.tsv", "out.csv", "out.trc", "out.vicon.csv"}) {
    test::TempDir dir;
    WriteOptions options;
    if (std::string(name) == "out.vicon.csv") options.format = "vicon";
    ASSERT_TRUE(write_capture(dir / name, *flight, options)) << name;
    const auto back = read_capture(dir / name);
    ASSERT_TRUE(back) << name;
    EXPECT_LE(test::max_abs_difference(*flight, *back), 0.0005 + 1e-9) << name;
    EXPECT_EQ(back->missing_count(1), 11u) << name;
  }
  const auto rounded = format_txt(*flight), exact = format_txt(*flight, k_exact_numbers);
  ASSERT_TRUE(rounded && exact);
  EXPECT_LT(2 * rounded->size(), exact->size()) << rounded->size() << " vs " << exact->size();
}

}  // namespace
}  // namespace papilio::io
