// The block-parallel txt file reader against the serial parser of the same text: identical
// captures, warnings and error messages (line numbers) whatever the block size and thread count.
#include "io/detail/txt_parallel.hpp"

#include <cmath>
#include <cstring>
#include <random>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <papilio/io/txt_format.hpp>

#include "support/paths.hpp"

namespace papilio::io {
namespace {

using detail::TxtParallelOptions;

// Random txt text (seeded): numbers, nan, partial-nan rows, blank and comment lines, header
// comments, CRLF, padding; optionally a BOM and no final newline.
std::string random_txt(std::uint64_t seed, std::size_t rows) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> value(-500, 500);
  std::string text = seed % 3 == 0 ? "\xEF\xBB\xBF" : "";
  text += "# rate_hz: 250\n# right_wing: R\n";
  for (std::size_t r = 0; r < rows; ++r) {
    const auto kind = rng() % 40;
    if (kind == 0) text += "\n";
    else if (kind == 1) text += "# a comment after data\n";
    for (int c = 0; c < 9; ++c) {
      const bool is_nan = kind == 2 || (kind == 3 && c == 4);
      text += (c ? (rng() % 2 ? "\t" : "  ") : (kind == 4 ? " " : ""));
      text += is_nan ? std::string(rng() % 2 ? "nan" : "NaN") : fmt::format("{:.4f}", value(rng));
    }
    text += kind == 5 ? "\r\n" : "\n";
  }
  if (seed % 2) text.pop_back();
  return text;
}

Expected<Capture> parallel(const test::TempDir& dir, const std::string& text, TxtParallelOptions options) {
  test::write_text(dir / "t.txt", text);
  return detail::read_txt_parallel(dir / "t.txt", "t.txt", std::nullopt, options);
}

void expect_same(const Capture& a, const Capture& b) {
  ASSERT_EQ(a.n_frames(), b.n_frames());
  ASSERT_EQ(a.n_markers(), b.n_markers());
  EXPECT_EQ(a.rate_hz(), b.rate_hz());
  EXPECT_EQ(a.warnings, b.warnings);
  for (std::size_t m = 0; m < a.n_markers(); ++m) {
    EXPECT_EQ(a.marker(m).name, b.marker(m).name);
    EXPECT_EQ(a.missing_count(m), b.missing_count(m));
    for (int axis = 0; axis < 3; ++axis)
      ASSERT_EQ(0, std::memcmp(a.series(m, axis).data(), b.series(m, axis).data(), a.n_frames() * sizeof(double)))
          << "marker " << m << " axis " << axis;
  }
}

const std::vector<TxtParallelOptions> k_layouts = {
    {64, 2, 1}, {100, 3, 7}, {997, 4, 50}, {4096, 2, 512}, {1 << 20, 2, 1}, {1 << 20, 1, 1}};

TEST(TxtParallel, GivesTheSerialCaptureForAnyBlockAndThreads) {
  const test::TempDir dir;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const std::string text = random_txt(seed, 50 + seed * 37);
    const auto serial = parse_txt(text, "t.txt");
    ASSERT_TRUE(serial) << serial.error().message;
    for (const auto& layout : k_layouts) {
      const auto got = parallel(dir, text, layout);
      ASSERT_TRUE(got) << "seed " << seed << ": " << got.error().message;
      expect_same(*got, *serial);
      EXPECT_EQ(got->rate_hz(), 250.0);
      EXPECT_EQ(got->marker(1).name, "R");
    }
  }
}

TEST(TxtParallel, ReportsTheSerialErrorWithItsLineNumber) {
  const test::TempDir dir;
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    std::string text = random_txt(seed, 400);
    // Break one line at a random place: a non-number, or a missing column.
    std::mt19937_64 rng(seed);
    std::size_t at = text.find('\n', rng() % text.size());
    if (at == std::string::npos) at = text.rfind('\n');
    const std::size_t start = text.rfind('\n', at - 1) + 1;
    text.insert(start, seed % 2 ? "x" : "");
    if (seed % 2 == 0) text.insert(start, "1 2 3\n");
    const auto serial = parse_txt(text, "t.txt");
    ASSERT_FALSE(serial) << "seed " << seed;
    for (const auto& layout : k_layouts) {
      const auto got = parallel(dir, text, layout);
      ASSERT_FALSE(got) << "seed " << seed;
      EXPECT_EQ(got.error().message, serial.error().message);
    }
  }
}

TEST(TxtParallel, TheFirstOfSeveralBadLinesIsReported) {
  const test::TempDir dir;
  std::string text;
  for (int r = 0; r < 3000; ++r) text += r == 1700 || r == 2900 ? "1 2 oops 4 5 6 7 8 9\n" : "1 2 3 4 5 6 7 8 9\n";
  for (const auto& layout : k_layouts) {
    const auto got = parallel(dir, text, layout);
    ASSERT_FALSE(got);
    EXPECT_EQ(got.error().message, "t.txt: line 1701: column 3: not a number: 'oops'");
  }
}

TEST(TxtParallel, ALineLongerThanTheBlockAndEmptyFiles) {
  const test::TempDir dir;
  const std::string wide = std::string(300, ' ') + "1 2 3 4 5 6 7 8 9\n";
  const auto got = parallel(dir, wide + wide, {64, 2, 1});
  ASSERT_TRUE(got) << got.error().message;
  EXPECT_EQ(got->n_frames(), 2u);
  for (const std::string empty : {"", "\n\n", "# only a comment\n"}) {
    const auto none = parallel(dir, empty, {64, 2, 1});
    ASSERT_FALSE(none);
    EXPECT_EQ(none.error().message, parse_txt(empty, "t.txt").error().message);
  }
}

TEST(TxtParallel, MissingFileAndDirectoryAreIoErrors) {
  const test::TempDir dir;
  const auto missing = detail::read_txt_parallel(dir / "absent.txt", "absent.txt", std::nullopt);
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().code, ErrorCode::io);
  EXPECT_NE(missing.error().message.find("no such file"), std::string::npos);
  const auto folder = detail::read_txt_parallel(dir.path(), "d", std::nullopt);
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.error().code, ErrorCode::io);
}

TEST(TxtParallel, SharedFlightsReadAsTheSerialParser) {
  for (int flight : {1, 6, 11}) {
    const auto path = test::shared_path(fmt::format("data/butterfly-flights/flight{:02}.txt", flight));
    const auto got = detail::read_txt_parallel(path, "f.txt", std::nullopt, {4096, 2, 256});
    ASSERT_TRUE(got) << got.error().message;
    expect_same(*got, *parse_txt(test::read_text(path), "f.txt"));
  }
}

}  // namespace
}  // namespace papilio::io
