// The .fill.tsv sidecar: rows only where a sample's record is not implied by its value, frame
// numbers kept, the columns as before; sidecars of earlier versions (a row per frame) still read.
#include <papilio/io/fill_sidecar.hpp>

#include <string>

#include <gtest/gtest.h>

#include "support/io_fixtures.hpp"

namespace papilio::io {
namespace {

// Data rows (not '#', not the header) of a sidecar text.
std::vector<std::string> data_rows(const std::string& text) {
  std::vector<std::string> rows;
  std::size_t start = 0;
  bool header = true;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end - start);
    start = end == std::string::npos ? text.size() : end + 1;
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    rows.push_back(line);
  }
  return rows;
}

Capture filled_capture() {
  Capture c = test::flapping_capture(30);
  c.set_position(4, 1, c.position(4, 1), FillMethod::model, 0.75);
  c.set_position(5, 1, c.position(5, 1), FillMethod::model, 1.25);
  c.clear(20, 2);  // still missing: implied by its NaN, no row
  return c;
}

TEST(FillSidecar, WritesRowsOnlyForFramesWithARecordOfTheirOwn) {
  const Capture c = filled_capture();
  EXPECT_FALSE(sidecar_row_needed(c, 0));
  EXPECT_TRUE(sidecar_row_needed(c, 4));
  EXPECT_FALSE(sidecar_row_needed(c, 20));
  const std::string text = format_fill_sidecar(c);
  EXPECT_NE(text.find("\n# frames: 30\n"), std::string::npos);
  EXPECT_NE(text.find("\nframe\tT_fill\tT_error_mm\tRW_fill\tRW_error_mm\tLW_fill\tLW_error_mm\n"), std::string::npos);
  const std::vector<std::string> rows = data_rows(text);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], "4\tmeasured\tnan\tmodel\t0.750\tmeasured\tnan");
  EXPECT_EQ(rows[1].substr(0, 2), "5\t");
}

TEST(FillSidecar, ReadsBackTheRecordOfEveryFrame) {
  const Capture c = filled_capture();
  Capture back = c;
  for (std::size_t f = 0; f < back.n_frames(); ++f)
    for (std::size_t m = 0; m < back.n_markers(); ++m)
      back.set_fill(f, m, back.is_missing(f, m) ? FillMethod::missing : FillMethod::measured), back.set_error_mm(f, m, k_nan);
  ASSERT_TRUE(apply_fill_sidecar(format_fill_sidecar(c), "x.fill.tsv", back));
  EXPECT_TRUE(back.warnings.empty());
  EXPECT_TRUE(test::same_missing_and_fill(c, back));
  EXPECT_FLOAT_EQ(float(back.error_mm(5, 1)), 1.25f);
  EXPECT_TRUE(std::isnan(back.error_mm(6, 1)));
}

TEST(FillSidecar, AnEarlierVersionsRowPerFrameStillReads) {
  Capture c = test::flapping_capture(2);
  const std::string old = "frame\tT_fill\tT_error_mm\tRW_fill\tRW_error_mm\tLW_fill\tLW_error_mm\n"
                          "0\tmeasured\tnan\tspline\t2.5\tmeasured\tnan\n1\tmeasured\tnan\tmeasured\tnan\tmeasured\tnan\n";
  ASSERT_TRUE(apply_fill_sidecar(old, "old.fill.tsv", c));
  EXPECT_EQ(c.fill(0, 1), FillMethod::spline);
  EXPECT_FLOAT_EQ(float(c.error_mm(0, 1)), 2.5f);
}

TEST(FillSidecar, AnotherFrameCountOrFramesOutOfOrderAreIgnoredWithAWarning) {
  for (const char* body : {"# frames: 31\nframe\tT_fill\tT_error_mm\n4\tspline\t1\n",
                           "# frames: 30\nframe\tT_fill\tT_error_mm\n5\tspline\t1\n4\tspline\t1\n",
                           "# frames: 30\nframe\tT_fill\tT_error_mm\n30\tspline\t1\n"}) {
    Capture c = test::flapping_capture(30);
    ASSERT_TRUE(apply_fill_sidecar(body, "x.fill.tsv", c));
    EXPECT_EQ(c.fill(4, 0), FillMethod::measured) << body;
    ASSERT_FALSE(c.warnings.empty()) << body;
    EXPECT_NE(c.warnings.back().find("does not match"), std::string::npos);
  }
}

TEST(FillSidecar, AFrameThatIsNotANumberIsBadData) {
  Capture c = test::flapping_capture(30);
  const auto status = apply_fill_sidecar("# frames: 30\nframe\tT_fill\tT_error_mm\nfour\tspline\t1\n", "x.fill.tsv", c);
  ASSERT_FALSE(status);
  EXPECT_NE(status.error().message.find("x.fill.tsv: line 3: column 1"), std::string::npos) << status.error().message;
}

}  // namespace
}  // namespace papilio::io
