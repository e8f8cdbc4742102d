// The clean stage's record survives every writer that keeps the fill record: the sidecar (txt,
// tsv, trc, vicon), the CSV columns and the C3D PAPILIO group.
#include <papilio/io/capture_io.hpp>

#include <gtest/gtest.h>

#include "support/io_fixtures.hpp"
#include "support/paths.hpp"

namespace papilio {
namespace {

// A flapping capture with one change of each kind, as the clean stage would leave it.
Capture cleaned_capture() {
  Capture c = test::flapping_capture(40);
  const Eigen::Vector3d spike = c.position(7, 1) + Eigen::Vector3d(20.25, -3.5, 1.125);
  c.clean.set(7, 1, CleanKind::rejected, "spike", spike);
  c.clear(7, 1);
  for (std::size_t f = 10; f < 13; ++f) {
    c.clean.set(f, 1, CleanKind::relabelled, "LW", c.position(f, 2));
    c.clean.set(f, 2, CleanKind::relabelled, "RW", c.position(f, 1));
  }
  c.clean.set(20, 2, CleanKind::fragment, "Unlabeled 1003", Eigen::Vector3d::Constant(k_nan));
  return c;
}

void expect_same_record(const Capture& written, const Capture& read, double tolerance_mm) {
  ASSERT_EQ(read.clean.size(), written.clean.size());
  for (std::size_t m = 0; m < written.n_markers(); ++m)
    for (const auto& [frame, entry] : written.clean.marker_entries(m)) {
      const CleanRecord::Entry* got = read.clean.find(frame, m);
      ASSERT_NE(got, nullptr) << "marker " << m << " frame " << frame;
      EXPECT_EQ(read.clean.text(*got), written.clean.text(entry));
      for (int axis = 0; axis < 3; ++axis) {
        if (std::isnan(entry.raw_mm[axis])) {
          EXPECT_TRUE(std::isnan(got->raw_mm[axis]));
          continue;
        }
        EXPECT_NEAR(got->raw_mm[axis], entry.raw_mm[axis], tolerance_mm) << "marker " << m << " frame " << frame;
      }
    }
}

class CleanRecordRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(CleanRecordRoundTrip, EveryChangeAndItsInputCoordinatesComeBack) {
  test::TempDir dir;
  const std::string name = std::string("cleaned.") + GetParam();
  const Capture written = cleaned_capture();
  io::WriteOptions options;
  if (std::string(GetParam()) == "vicon.csv") options.format = "vicon";
  ASSERT_TRUE(io::write_capture(dir / name, written, options));
  io::ReadOptions read_options;
  if (std::string(GetParam()) == "vicon.csv") read_options.format = "vicon";
  auto read = io::read_capture(dir / name, read_options);
  ASSERT_TRUE(read) << read.error().message;
  const bool is_c3d = std::string(GetParam()) == "c3d";
  expect_same_record(written, *read, is_c3d ? 1e-3 : 1e-9);
  EXPECT_TRUE(read->is_missing(7, 1));
}

INSTANTIATE_TEST_SUITE_P(Writers, CleanRecordRoundTrip,
                         ::testing::Values("txt", "tsv", "trc", "csv", "vicon.csv", "c3d"));

TEST(CleanRecordIo, NoColumnsWhenNothingWasCleaned) {
  test::TempDir dir;
  Capture c = test::flapping_capture(10);
  c.clear(3, 2);
  c.set_position(3, 2, {1, 2, 3}, FillMethod::spline);
  ASSERT_TRUE(io::write_capture(dir / "a.txt", c));
  EXPECT_EQ(test::read_text(dir / "a.txt.fill.tsv").find("_clean"), std::string::npos);
  ASSERT_TRUE(io::write_capture(dir / "a.csv", c));
  EXPECT_EQ(test::read_text(dir / "a.csv").find("_clean"), std::string::npos);
}

// A broken sidecar is not the capture's fault: the capture is read, without the record, and a
// warning names the line (as for the fill record).
TEST(CleanRecordIo, UnknownCleanKindInTheSidecarIsAWarningNamingTheLine) {
  test::TempDir dir;
  ASSERT_TRUE(io::write_capture(dir / "a.txt", cleaned_capture()));
  std::string sidecar = test::read_text(dir / "a.txt.fill.tsv");
  const std::size_t at = sidecar.find("rejected:spike");
  ASSERT_NE(at, std::string::npos);
  sidecar.replace(at, 8, "ejected!");
  test::write_text(dir / "a.txt.fill.tsv", sidecar);
  auto read = io::read_capture(dir / "a.txt");
  ASSERT_TRUE(read) << read.error().message;
  EXPECT_TRUE(read->clean.empty());
  std::string all;
  for (const std::string& w : read->warnings) all += w + "\n";
  EXPECT_NE(all.find("unknown clean record"), std::string::npos) << all;
  EXPECT_NE(all.find(": line "), std::string::npos) << all;
}

}  // namespace
}  // namespace papilio
