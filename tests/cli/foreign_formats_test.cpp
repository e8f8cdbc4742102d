// The lab's other files from the command line: a synthetic butterfly written as Motive (metres,
// +Y up, CRLF) measures as its dataset text; inspect shows the axis and guesses unknown tables;
// foreign captures without roles say how to name them; batch takes the new formats.
#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <papilio/io/capture_io.hpp>

#include "support/cli.hpp"
#include "support/motive_writer.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Every number of `a` equals the one at the same place in `b` within `relative`, or within 1e-6
// (of its unit) for numbers that are zero up to round-off: metres -> mm is exact only to ~1e-13
// mm, and the spread of a noise-free flight's constant amplitude is sqrt(~1e-14) ~ 1e-7 either way.
// Strings are file names and may differ. Returns the first place that differs, or "".
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b, double relative,
                             const std::string& where = "") {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    const bool same = std::abs(x - y) <= relative * std::max(std::abs(x), std::abs(y)) + 1e-6;
    return same ? "" : where + ": " + a.dump() + " vs " + b.dump();
  }
  if (a.type() != b.type() || a.size() != b.size()) return where + ": different shape";
  if (a.is_object())
    for (const auto& [key, value] : a.items()) {
      if (!b.contains(key)) return where + "." + key + ": missing";
      if (auto d = first_difference(value, b[key], relative, where + "." + key); !d.empty()) return d;
    }
  if (a.is_array())
    for (std::size_t i = 0; i < a.size(); ++i)
      if (auto d = first_difference(a[i], b[i], relative, where + "[" + std::to_string(i) + "]"); !d.empty()) return d;
  return "";
}

// A synthetic flight (seed 11) and its truth, and the truth as a Motive take.
struct MotiveFlight {
  TempDir dir;
  std::string text, motive, observed_text, observed_motive;
  MotiveFlight() {
    const CliResult r = run_papilio({"synth", "-o", (dir / "flight.txt").string(), "--seed", "11"});
    if (r.exit_code != 0) throw std::runtime_error(r.err);
    text = (dir / "flight.truth.txt").string();
    observed_text = (dir / "flight.txt").string();
    motive = (dir / "flight.truth.csv").string();
    observed_motive = (dir / "flight.csv").string();
    write_text(motive, motive_csv_text(*io::read_capture(text)));
    write_text(observed_motive, motive_csv_text(*io::read_capture(observed_text)));
  }
};

TEST(CliForeignFormats, AMotiveButterflyMeasuresAsItsDatasetText) {
  const MotiveFlight flight;
  EXPECT_TRUE(has(read_text(flight.motive), "Length Units,Meters,Coordinate Space,Global\r\n"));
  const CliResult text = run_papilio({"analyze", flight.text, "--json", "-"});
  const CliResult motive = run_papilio({"analyze", flight.motive, "--json", "-"});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  ASSERT_EQ(motive.exit_code, 0) << motive.err;
  const auto a = nlohmann::json::parse(text.out), b = nlohmann::json::parse(motive.out);
  ASSERT_FALSE(a["flights"][0]["flapping_frequency_hz"].is_null());
  EXPECT_EQ(first_difference(a, b, 1e-4), "");
}

TEST(CliForeignFormats, AProcessedMotiveButterflyMatchesTheProcessedText) {
  const MotiveFlight flight;
  const CliResult text = run_papilio({"process", flight.observed_text, "-o", (flight.dir / "a.csv").string()});
  const CliResult motive = run_papilio({"process", flight.observed_motive, "-o", (flight.dir / "b.csv").string()});
  ASSERT_EQ(text.exit_code, 0) << text.err;
  ASSERT_EQ(motive.exit_code, 0) << motive.err;
  const auto a = io::read_capture(flight.dir / "a.csv"), b = io::read_capture(flight.dir / "b.csv");
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->n_frames(), b->n_frames());
  double worst = 0;
  for (std::size_t m = 0; m < a->n_markers(); ++m)
    for (std::size_t f = 0; f < a->n_frames(); ++f) {
      EXPECT_EQ(a->fill(f, m), b->fill(f, m)) << f;
      worst = std::max(worst, (a->position(f, m) - b->position(f, m)).norm() / a->position(f, m).norm());
    }
  EXPECT_LT(worst, 1e-4);
}

TEST(CliForeignFormats, InspectShowsTheUpAxisTurned) {
  const MotiveFlight flight;
  const CliResult r = run_papilio({"inspect", flight.motive});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "motive format, 500 Hz")) << r.out;
  EXPECT_TRUE(has(r.out, "units m (read as mm), up axis +y (turned to +z)")) << r.out;
  const CliResult j = run_papilio({"inspect", flight.motive, "--json", "-", "--up-axis", "+z"});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  EXPECT_EQ(nlohmann::json::parse(j.out)["up_axis"], "+z");
  EXPECT_EQ(run_papilio({"inspect", flight.motive, "--up-axis", "up"}).exit_code, 2);
  EXPECT_EQ(run_papilio({"inspect", flight.motive, "--units", "inch"}).exit_code, 2);
}

TEST(CliForeignFormats, InspectOnAnUnknownTablePrintsALayoutThatReadsIt) {
  TempDir dir;
  write_text(dir / "lab.csv", "t;T_x;T_y;T_z;RW_x;RW_y;RW_z;LW_x;LW_y;LW_z\n0;1;2;3;4;5;6;7;8;9\n"
                              "0.002;1;2;3;4;5;6;7;8;9\n0.004;1;2;3;4;5;6;7;8;9\n");
  const CliResult guess = run_papilio({"inspect", (dir / "lab.csv").string()});
  EXPECT_EQ(guess.exit_code, 1);
  EXPECT_TRUE(has(guess.err, "the layout on stdout is a guess")) << guess.err;
  const auto layout = nlohmann::json::parse(guess.out);
  EXPECT_EQ(layout["markers"].size(), 3u);
  write_text(dir / "lab.json", guess.out);
  const CliResult read = run_papilio({"inspect", (dir / "lab.csv").string(), "--layout", (dir / "lab.json").string(),
                                      "--rate", "500"});
  ASSERT_EQ(read.exit_code, 0) << read.err;
  EXPECT_TRUE(has(read.out, "layout format, 500 Hz, 3 frames")) << read.out;
}

TEST(CliForeignFormats, InspectGuessesATxtTableWithAHeaderButNotADamagedDatasetFile) {
  TempDir dir;
  write_text(dir / "lab.txt", "frame\tT.X\tT.Y\tT.Z\n1\t1\t2\t3\n2\t1\t2\t3\n");
  const CliResult guess = run_papilio({"inspect", (dir / "lab.txt").string()});
  EXPECT_EQ(guess.exit_code, 1);
  const auto layout = nlohmann::json::parse(guess.out);
  EXPECT_EQ(layout["delimiter"], "\t");
  EXPECT_EQ(layout["frame_column"], "frame");
  EXPECT_EQ(layout["markers"][0]["name"], "T");
  write_text(dir / "bad.txt", "1 2 3 4 5 6 7 8 9\n1 2 3\n");
  EXPECT_TRUE(run_papilio({"inspect", (dir / "bad.txt").string()}).out.empty());
}

TEST(CliForeignFormats, DltdvNeedsARate) {
  TempDir dir;
  write_text(dir / "trialxyzpts.csv", "pt1_X,pt1_Y,pt1_Z\n1,2,3\n");
  const CliResult r = run_papilio({"inspect", (dir / "trialxyzpts.csv").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "DLTdv files do not state their frame rate; give --rate HZ")) << r.err;
  EXPECT_EQ(run_papilio({"inspect", (dir / "trialxyzpts.csv").string(), "--rate", "200"}).exit_code, 0);
}

TEST(CliForeignFormats, AForeignCaptureWithoutRolesSaysHowToNameThem) {
  TempDir dir;
  std::string take = "Format Version,1.23,Export Frame Rate,100,Length Units,Millimeters\n,Type";
  std::string names = ",Name", measures = ",", axes = "Frame,Time (Seconds)";
  for (int m = 1; m <= 4; ++m)
    for (const char* axis : {"X", "Y", "Z"}) {
      take += ",Marker";
      names += ",Unlabeled " + std::to_string(m);
      measures += ",Position";
      axes += std::string(",") + axis;
    }
  take += "\n" + names + "\n" + measures + "\n" + axes + "\n";
  for (int f = 0; f < 40; ++f) {
    take += std::to_string(f) + "," + std::to_string(f / 100.0);
    for (int m = 1; m <= 4; ++m) take += "," + std::to_string(f + m) + "," + std::to_string(m) + "," + std::to_string(f % 7);
    take += "\n";
  }
  write_text(dir / "take.csv", take);
  const CliResult r = run_papilio({"process", (dir / "take.csv").string(), "-o", (dir / "out.csv").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(has(r.err, "markers: 'Unlabeled 1' (none), 'Unlabeled 2' (none)")) << r.err;
  EXPECT_TRUE(has(r.err, "--thorax NAME") && has(r.err, "--markers-map") && has(r.err, "--method spline")) << r.err;
  const CliResult spline = run_papilio({"process", (dir / "take.csv").string(), "-o", (dir / "out.csv").string(),
                                        "--method", "spline", "--no-smooth"});
  EXPECT_EQ(spline.exit_code, 0) << spline.err;
}

TEST(CliForeignFormats, BatchTakesMotiveAndDltdvAndSkipsTheResidualFile) {
  const MotiveFlight flight;
  const auto truth = io::read_capture(flight.text);
  ASSERT_TRUE(truth);
  std::string pts = "thorax_X,thorax_Y,thorax_Z,right_wing_X,right_wing_Y,right_wing_Z,left_wing_X,left_wing_Y,"
                    "left_wing_Z\n", res = "thorax_dltres,right_wing_dltres,left_wing_dltres\n";
  for (std::size_t f = 0; f < truth->n_frames(); ++f) {
    for (std::size_t m = 0; m < 3; ++m)
      for (int k = 0; k < 3; ++k) pts += (m + k ? "," : "") + std::to_string(truth->position(f, m)[k]);
    pts += "\n";
    res += "0.5,0.5,0.5\n";
  }
  std::filesystem::create_directory(flight.dir / "in");
  std::filesystem::copy_file(flight.motive, flight.dir / "in" / "motive.csv");
  write_text(flight.dir / "in" / "trialxyzpts.csv", pts);
  write_text(flight.dir / "in" / "trialxyzres.csv", res);
  const CliResult r = run_papilio({"batch", (flight.dir / "in").string(), "-o", (flight.dir / "out").string(),
                                   "--rate", "500", "-j", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto summary = nlohmann::json::parse(read_text(flight.dir / "out" / "summary.json"));
  ASSERT_EQ(summary["n_files"], 2);
  EXPECT_EQ(summary["files"][0]["format"], "motive");
  EXPECT_EQ(summary["files"][1]["format"], "dltdv");
}

}  // namespace
}  // namespace papilio::test
