// The C3D reader against the c3d.org sample files (../shared/data/c3d, see its README).
#include <papilio/io/c3d.hpp>

#include <gtest/gtest.h>

#include "io/detail/c3d_bytes.hpp"
#include "support/c3d_samples.hpp"

namespace papilio {
namespace {

using test::load_c3d;
using test::max_position_difference;
using test::total_missing;

TEST(C3dVaxFloat, DecodesKnownValues) {
  // VAX F 1.0 is 0x4080 0x0000 (little-endian words); 2^-129 scaling, exponent bias 128.
  EXPECT_EQ(io::detail::vax_to_float(0x80, 0x40, 0x00, 0x00), 1.0f);
  EXPECT_EQ(io::detail::vax_to_float(0x20, 0xc1, 0x00, 0x00), -2.5f);
  EXPECT_EQ(io::detail::vax_to_float(0x00, 0x00, 0x00, 0x00), 0.0f);
  EXPECT_TRUE(std::isnan(io::detail::vax_to_float(0x00, 0x80, 0x00, 0x00)));  // reserved operand
  EXPECT_TRUE(std::isfinite(io::detail::vax_to_float(0xff, 0x7f, 0xff, 0xff)));  // largest VAX F
}

TEST(C3dReader, Sample01AllSixEncodingsGiveTheSamePoints) {
  io::C3dInfo ref_info;
  const Capture reference = load_c3d("c3d.org/sample01/Eb015pi.c3d", &ref_info);
  EXPECT_EQ(reference.n_markers(), 26u);
  EXPECT_EQ(reference.n_frames(), 450u);
  EXPECT_DOUBLE_EQ(reference.rate_hz(), 50.0);
  EXPECT_EQ(total_missing(reference), 226u);
  EXPECT_EQ(ref_info.n_invalid, 226u);
  const std::pair<const char*, const char*> encodings[] = {
      {"Eb015pr.c3d", "intel"}, {"Eb015vi.c3d", "dec"}, {"Eb015vr.c3d", "dec"},
      {"Eb015si.c3d", "mips"},  {"Eb015sr.c3d", "mips"}};
  for (const auto& [file, processor] : encodings) {
    io::C3dInfo info;
    const Capture c = load_c3d(std::string("c3d.org/sample01/") + file, &info);
    EXPECT_EQ(info.processor, processor) << file;
    EXPECT_EQ(total_missing(c), 226u) << file;
    EXPECT_LT(max_position_difference(reference, c), 1e-3) << file;
    EXPECT_TRUE(c.warnings.empty()) << file << ": " << (c.warnings.empty() ? "" : c.warnings[0]);
  }
}

TEST(C3dReader, Sample01StorageAndQuality) {
  io::C3dInfo info_int, info_real;
  const Capture c = load_c3d("c3d.org/sample01/Eb015vi.c3d", &info_int);
  load_c3d("c3d.org/sample01/Eb015sr.c3d", &info_real);
  EXPECT_EQ(info_int.storage, "integer");
  EXPECT_EQ(info_real.storage, "float");
  EXPECT_EQ(c.metadata.at("format"), "c3d");
  EXPECT_EQ(c.metadata.at("processor"), "dec");
  EXPECT_EQ(c.marker(0).name, "RFT1");
  EXPECT_EQ(c.marker(0).role, Role::other);
  // First frame, point 1: x = 2983 * (1/12) mm, word 4 = 0x3e10 (cameras 0x3e, residual 16 * scale).
  EXPECT_NEAR(c.position(0, 0).x(), 2983.0 / 12.0, 1e-3);
  EXPECT_EQ(c.camera_mask(0, 0), 0x3e);
  EXPECT_NEAR(c.residual(0, 0), 16.0 / 12.0, 1e-4);
  EXPECT_EQ(c.fill(0, 0), FillMethod::measured);
  EXPECT_EQ(c.fill(0, 3), FillMethod::missing);  // LFT1 invalid in frame 1
  EXPECT_FLOAT_EQ(c.residual(0, 3), -1.0f);
}

TEST(C3dReader, Sample01HeaderEvents) {
  const Capture c = load_c3d("c3d.org/sample01/Eb015vr.c3d");
  ASSERT_EQ(c.events.size(), 3u);
  EXPECT_EQ(c.events[0].label, "RIC");
  EXPECT_NEAR(c.events[0].time_s, 2.72, 1e-5);
  EXPECT_EQ(c.events[2].label, "RTO");
  EXPECT_NEAR(c.events[2].time_s, 7.32, 1e-5);
}

TEST(C3dReader, Sample02SixFilesAgree) {
  io::C3dInfo info;
  const Capture reference = load_c3d("c3d.org/sample02/pc_int.c3d", &info);
  EXPECT_EQ(reference.n_markers(), 36u);  // POINT:USED; LABELS holds 75 names
  EXPECT_EQ(reference.n_frames(), 89u);
  EXPECT_EQ(total_missing(reference), 228u);
  for (const char* file : {"pc_real.c3d", "DEC_INT.C3D", "Dec_real.c3d", "sgi_int.c3d", "sgi_real.c3d"}) {
    const Capture c = load_c3d(std::string("c3d.org/sample02/") + file);
    EXPECT_EQ(total_missing(c), 228u) << file;
    // The six were converted with different rounding: some coordinates differ by one scale step.
    EXPECT_LE(max_position_difference(reference, c), info.point_scale * 1.0001) << file;
    EXPECT_DOUBLE_EQ(c.rate_hz(), 50.0) << file;
  }
}

TEST(C3dReader, Sample02SgiLabelsOffsetIsWarned) {
  // The SGI files store the last POINT:LABELS offset byte-swapped (16129 for 319).
  const Capture c = load_c3d("c3d.org/sample02/sgi_int.c3d");
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_NE(c.warnings[0].find("POINT:LABELS has an invalid offset 16129"), std::string::npos) << c.warnings[0];
  EXPECT_EQ(c.marker(35).name, load_c3d("c3d.org/sample02/pc_int.c3d").marker(35).name);
}

TEST(C3dReader, Sample08UnusualOffsetsMatchEb015pi) {
  const Capture reference = load_c3d("c3d.org/sample01/Eb015pi.c3d");
  const std::pair<const char*, std::size_t> files[] = {
      {"TESTAPI.c3d", 2}, {"TESTBPI.c3d", 11}, {"TESTCPI.c3d", 2}, {"TESTDPI.c3d", 7}};
  for (const auto& [file, parameter_block] : files) {
    io::C3dInfo info;
    const Capture c = load_c3d(std::string("c3d.org/sample08/") + file, &info);
    EXPECT_EQ(info.parameter_block, parameter_block) << file;
    EXPECT_EQ(max_position_difference(reference, c), 0.0) << file;
    EXPECT_EQ(c.events.size(), 3u) << file;
    EXPECT_TRUE(c.warnings.empty()) << file;
  }
}

}  // namespace
}  // namespace papilio
