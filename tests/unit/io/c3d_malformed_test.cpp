// The C3D reader on broken input: the malformed samples of ../shared/data/c3d, truncated and
// bit-flipped buffers. Each gives a one-line error or a warned partial read, never a crash.
#include <papilio/io/c3d.hpp>

#include <random>

#include <gtest/gtest.h>

#include "support/c3d_samples.hpp"
#include "support/paths.hpp"

namespace papilio {
namespace {

using test::byte_span;
using test::load_c3d;
using test::total_missing;

bool has_warning(const Capture& c, const std::string& text) {
  for (const std::string& w : c.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

std::string sample_bytes(const std::string& relative) {
  return test::read_binary(test::shared_path("data/c3d/" + relative));
}

TEST(C3dMalformed, EmptyFileIsAnError) {
  auto c = io::parse_c3d(byte_span(""), "Empty.c3d");
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().code, ErrorCode::bad_data);
  EXPECT_EQ(c.error().message, "Empty.c3d: 0 bytes, shorter than the 512-byte C3D header");
}

TEST(C3dMalformed, NotC3dIsAnError) {
  const std::string text(600, 'x');
  auto c = io::parse_c3d(byte_span(text), "notes.c3d");
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("notes.c3d: not a C3D file"), std::string::npos) << c.error().message;
}

TEST(C3dMalformed, DanceDataStartZeroAndMissingLastFrame) {
  const Capture c = load_c3d("c3d.org/sample13/Dance.c3d");
  EXPECT_EQ(c.n_markers(), 40u);
  EXPECT_EQ(c.n_frames(), 499u);
  EXPECT_TRUE(has_warning(c, "POINT:DATA_START is 0 but the header points to block 8"));
  EXPECT_TRUE(has_warning(c, "the file ends after 499 of 500 frames"));
}

TEST(C3dMalformed, BadParameterSectionKeepsTheGoodParameters) {
  const Capture c = load_c3d("c3d.org/sample18/bad_parameter_section.c3d");
  EXPECT_EQ(c.n_markers(), 45u);
  EXPECT_EQ(c.n_frames(), 332u);
  EXPECT_DOUBLE_EQ(c.rate_hz(), 120.0);
  EXPECT_EQ(total_missing(c), 6044u);
  EXPECT_TRUE(has_warning(c, "EVENT:LABELS has an invalid offset 199"));
  EXPECT_TRUE(has_warning(c, "EVENT: 6 of 6 events malformed and skipped"));
}

TEST(C3dMalformed, PhasespaceHeaderOnlyIsReadFromTheHeader) {
  const Capture c = load_c3d("c3d.org/sample20/phasespace_sample.c3d");
  EXPECT_EQ(c.n_markers(), 40u);
  EXPECT_EQ(c.n_frames(), 701u);
  EXPECT_DOUBLE_EQ(c.rate_hz(), 30.0);
  EXPECT_EQ(c.marker(0).name, "Point1");
  EXPECT_TRUE(has_warning(c, "the parameter section is empty"));
}

TEST(C3dMalformed, BadParameterOffsetSkipsOneParameter) {
  const Capture c = load_c3d("others/badParameterOffset.c3d");
  EXPECT_EQ(c.n_markers(), 41u);
  EXPECT_EQ(c.n_frames(), 111u);
  EXPECT_DOUBLE_EQ(c.rate_hz(), 250.0);
  EXPECT_EQ(total_missing(c), 222u);
  EXPECT_TRUE(has_warning(c, "parameter ANALOG:UNITS is malformed; skipped"));
}

TEST(C3dMalformed, EveryTruncationIsAnErrorOrAWarnedPartialRead) {
  const std::string full = sample_bytes("c3d.org/sample02/pc_real.c3d");
  for (std::size_t length = 0; length < full.size(); length += 61) {
    auto c = io::parse_c3d(byte_span(full.substr(0, length)), "cut.c3d");
    if (!c) {
      EXPECT_EQ(c.error().message.rfind("cut.c3d: ", 0), 0u) << length;
      continue;
    }
    EXPECT_LE(c->n_frames(), 89u) << length;
    if (c->n_frames() < 89u) {
      EXPECT_TRUE(has_warning(*c, "the file ends after")) << length;
    }
  }
}

TEST(C3dMalformed, TruncatedDataSectionKeepsTheWholeFrames) {
  const std::string full = sample_bytes("c3d.org/sample01/Eb015pi.c3d");
  const std::size_t data_offset = 10 * 512, frame_bytes = (26 * 4 + 64) * 2;
  auto c = io::parse_c3d(byte_span(full.substr(0, data_offset + 100 * frame_bytes + 7)), "cut.c3d");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->n_frames(), 100u);
  EXPECT_TRUE(has_warning(*c, "cut.c3d: the file ends after 100 of 450 frames"));
}

TEST(C3dMalformed, BitFlipsNeverCrash) {
  const std::string original = sample_bytes("c3d.org/sample01/Eb015vr.c3d");
  std::mt19937_64 rng(20221105);  // fixed seed
  std::uniform_int_distribution<std::size_t> where(0, 6 * 512 - 1);  // header and parameters
  std::size_t n_errors = 0;
  for (int trial = 0; trial < 600; ++trial) {
    std::string bytes = original;
    for (int k = 0; k < 4; ++k) bytes[where(rng)] ^= char(1 << (rng() % 8));
    auto c = io::parse_c3d(byte_span(bytes), "flipped.c3d");
    if (!c) {
      ++n_errors;
      EXPECT_EQ(c.error().message.find('\n'), std::string::npos);
    } else {
      EXPECT_LE(c->n_frames() * c->n_markers(), bytes.size());
    }
  }
  EXPECT_LT(n_errors, 600u);
}

}  // namespace
}  // namespace papilio
