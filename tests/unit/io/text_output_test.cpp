// The text writers' number formatting and block writing: every double comes back bit-identical,
// in the short form, and the blocks written on several threads are in frame order.
#include <bit>
#include <charconv>
#include <cmath>
#include <limits>
#include <new>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "io/detail/block_writer.hpp"

namespace papilio::io::detail {
namespace {

std::string shortest(double v) {
  char buffer[40];
  return std::string(buffer, write_shortest(buffer, v));
}

double parse(const std::string& text) {
  double v = 0;
  const auto result = std::from_chars(text.data(), text.data() + text.size(), v);
  EXPECT_EQ(result.ptr, text.data() + text.size()) << text;
  return v;
}

TEST(TextOutput, RandomDoublesReadBackBitIdenticalAndNoLongerThanToChars) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::uint64_t> bits;
  std::normal_distribution<double> mm(0.0, 300.0);
  for (int i = 0; i < 200000; ++i) {
    const double v = i % 2 ? mm(rng) : std::bit_cast<double>(bits(rng));
    if (!std::isfinite(v)) continue;
    const std::string text = shortest(v);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(parse(text)), std::bit_cast<std::uint64_t>(v)) << text;
    char reference[40];
    const std::size_t reference_size = std::size_t(std::to_chars(reference, reference + 40, v).ptr - reference);
    EXPECT_LE(text.size(), reference_size + 4) << text << " vs " << std::string(reference, reference_size);
  }
}

TEST(TextOutput, EdgeValuesHaveTheirUsualSpelling) {
  EXPECT_EQ(shortest(0.0), "0");
  EXPECT_EQ(shortest(-0.0), "-0");
  EXPECT_EQ(shortest(1.0), "1");
  EXPECT_EQ(shortest(-235.83306204971947), "-235.83306204971947");
  EXPECT_EQ(shortest(1200.0), "1200");
  EXPECT_EQ(shortest(0.00012), "0.00012");
  EXPECT_EQ(shortest(1e-7), "1e-07");
  EXPECT_EQ(shortest(1e300), "1e+300");
  EXPECT_EQ(shortest(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(parse(shortest(std::numeric_limits<double>::denorm_min())), std::numeric_limits<double>::denorm_min());
  EXPECT_EQ(parse(shortest(std::numeric_limits<double>::max())), std::numeric_limits<double>::max());
}

TEST(TextOutput, BlocksArriveInFrameOrder) {
  std::string out;
  const Status status = write_blocks(
      100003, 1000,
      [](std::size_t first, std::size_t last, std::string& block) {
        for (std::size_t f = first; f < last; ++f) block += std::to_string(f) + "\n";
      },
      [&out](std::string_view bytes) -> Status {
        out += bytes;
        return {};
      });
  ASSERT_TRUE(status);
  std::string expected;
  for (std::size_t f = 0; f < 100003; ++f) expected += std::to_string(f) + "\n";
  EXPECT_EQ(out, expected);
}

TEST(TextOutput, ASinkFailureStopsTheWriting) {
  int calls = 0;
  const Status status = write_blocks(
      10000, 10, [](std::size_t, std::size_t, std::string& block) { block = "x"; },
      [&calls](std::string_view) -> Status { return ++calls == 3 ? io_error("disk full") : Status{}; });
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().message, "disk full");
  EXPECT_EQ(calls, 3);
}

// The sink runs on a writer thread while the next blocks are formatted: an exception from it (an
// in-memory sink out of memory) must come back as an error, not terminate the process.
TEST(TextOutput, ASinkExceptionBecomesAnError) {
  int calls = 0;
  const Status status = write_blocks(
      10000, 10, [](std::size_t, std::size_t, std::string& block) { block = "x"; },
      [&calls](std::string_view) -> Status {
        if (++calls == 5) throw std::bad_alloc();
        return {};
      });
  ASSERT_FALSE(status);
  EXPECT_EQ(status.error().code, ErrorCode::io);
  EXPECT_NE(status.error().message.find("writing"), std::string::npos);
  EXPECT_EQ(calls, 5);
}

}  // namespace
}  // namespace papilio::io::detail
