#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <papilio/io/capture_io.hpp>

#include "support/cli.hpp"
#include "support/mirror_flight.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A 300-frame mirrored flight with interior gaps and a left-wing + right-wing gap at the start.
std::string write_gappy_flight(const TempDir& dir, std::size_t n_frames = 300) {
  Capture c = mirrored_flight({.n_frames = n_frames});
  cut(c, 2, 0, 6);
  cut(c, 1, 0, 6);
  cut(c, 2, 50, 30);
  cut(c, 1, 120, 20);
  const std::string path = (dir / "gappy.txt").string();
  if (!io::write_capture(path, c)) throw std::runtime_error("cannot write the fixture");
  return path;
}

TEST(CliProcess, FillsASharedFlightAndPrintsTheSummary) {
  TempDir dir;
  const std::string out = (dir / "out.txt").string();
  const CliResult r = run_papilio({"process", shared_path("data/butterfly-flights/flight06.txt").string(), "-o", out,
                                   "--method", "paper"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "symmetry")) << r.out;
  EXPECT_TRUE(contains(r.out, "still missing")) << r.out;
  const auto processed = io::read_capture(out);
  ASSERT_TRUE(processed) << processed.error().message;
  EXPECT_EQ(processed->n_frames(), 179u);
  EXPECT_EQ(processed->missing_count(1), 0u);  // right wing mirrored from the left in frames 168-178
  EXPECT_EQ(processed->fill(170, 1), FillMethod::symmetry);
}

TEST(CliProcess, JsonOnStdoutCountsEachFillMethod) {
  TempDir dir;
  const std::string in = write_gappy_flight(dir);
  const CliResult r =
      run_papilio({"process", in, "-o", (dir / "out.txt").string(), "--method", "paper", "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);  // nothing else on stdout
  EXPECT_EQ(json["parameters"]["method"], "paper");
  EXPECT_EQ(json["parameters"]["step_m"], 8);
  EXPECT_EQ(json["markers"][2]["missing_before"], 36);
  EXPECT_EQ(json["markers"][2]["filled"]["symmetry"], 30);
  EXPECT_EQ(json["markers"][2]["still_missing"], 6);  // both wings missing at the start
  EXPECT_TRUE(contains(r.err, "still missing"));       // the table went to stderr
}

// The stage timings bench/compare.sh reads: one JSON line on stderr, a number of seconds per stage.
TEST(CliProcess, TimingsPrintEveryStageAsJson) {
  TempDir dir;
  const std::string out = (dir / "out.txt").string();
  const CliResult r = run_papilio({"process", write_gappy_flight(dir), "-o", out, "--timings"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.err);
  std::string line, json_line;
  while (std::getline(lines, line))
    if (line.starts_with("{")) json_line = line;
  ASSERT_FALSE(json_line.empty()) << r.err;
  const nlohmann::json timings = nlohmann::json::parse(json_line);
  for (const char* stage : {"read_s", "clean_s", "fill_s", "smooth_s", "write_s"}) {
    ASSERT_TRUE(timings.contains(stage) && timings[stage].is_number()) << stage << ": " << timings.dump();
    EXPECT_GE(timings[stage].get<double>(), 0.0) << stage;
  }
}

TEST(CliProcess, ExtrapolateFillsTheEndGaps) {
  TempDir dir;
  const std::string in = write_gappy_flight(dir);
  const CliResult r = run_papilio({"process", in, "-o", (dir / "out.txt").string(), "--extrapolate", "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["markers"][2]["filled"]["extrapolated"], 6);
  EXPECT_EQ(json["markers"][2]["still_missing"], 0);
}

// A 0.8 s synthetic capture (four wingbeats) is long enough for the Hankel predictor: --no-hankel
// changes the filled samples only (unsmoothed, the measured ones are equal) and says so in the summary.
// The fill near frames whose thorax is filled, where the mirror reads its roll curve at known
// wing frames: pinned to the fill of 0f396f2, which built the curve through every roll sample of
// each span (the fill now builds it only around the frames that read it; the two agree within
// 1e-7 mm here, under g++ and clang alike, and leaving those frames out of the window moves the
// sums below by 0.80 mm and 528 mm^2). The input is a fixed file: synth's noise is not the same
// under both compilers. Re-pin only when the fill's predictions are meant to change. Re-pinned
// when the body axis became a 23-frame fit on this noisy thorax (body_axis.hpp): the sums moved
// by 188 mm and 269953 mm^2 (-986199.49225, 2050215746.930 with the paper's axis); again when the
// one-wing gaps read the denoised view of this noisy capture (denoise.hpp): by 118 mm and 123706 mm^2
// (-986011.34372, 2049945794.386 without it).
TEST(CliProcess, FillNearAFilledThoraxMatchesItsPinnedValues) {
  TempDir dir;
  const std::string in = (std::filesystem::path(PAPILIO_SOURCE_DIR) / "tests/data/fill/thorax_gaps.txt").string();
  const std::string out = (dir / "out.txt").string();
  const CliResult r = run_papilio({"process", in, "-o", out, "--exact", "--no-hankel", "--no-clean", "--no-smooth"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto read = io::read_capture(out);
  ASSERT_TRUE(read) << read.error().message;
  std::size_t n = 0, thorax_filled = 0;
  double sum_mm = 0, sum_sq_mm2 = 0;
  for (std::size_t f = 0; f < read->n_frames(); ++f) {
    thorax_filled += read->fill(f, 0) != FillMethod::measured;
    for (std::size_t m : {1, 2}) {
      if (read->fill(f, m) != FillMethod::model) continue;
      ++n, sum_mm += read->position(f, m).sum(), sum_sq_mm2 += read->position(f, m).squaredNorm();
    }
  }
  EXPECT_GT(thorax_filled, 0u);
  EXPECT_EQ(n, 322u);
  EXPECT_NEAR(sum_mm, -985893.18137, 0.01);
  EXPECT_NEAR(sum_sq_mm2, 2050069500.632, 1.0);
}

TEST(CliProcess, NoHankelLeavesOutThePeriodicPredictor) {
  TempDir dir;
  const std::string in = (dir / "flight.tsv").string();
  ASSERT_EQ(run_papilio({"synth", "-o", in, "--duration-s", "0.8"}).exit_code, 0);
  const CliResult with = run_papilio({"process", in, "-o", (dir / "with.csv").string(), "--exact", "--no-smooth", "--json", "-"});
  const CliResult without =
      run_papilio({"process", in, "-o", (dir / "without.csv").string(), "--exact", "--no-smooth", "--no-hankel", "--json", "-"});
  ASSERT_EQ(with.exit_code, 0) << with.err;
  ASSERT_EQ(without.exit_code, 0) << without.err;
  EXPECT_EQ(nlohmann::json::parse(with.out)["parameters"]["hankel"], true);
  EXPECT_EQ(nlohmann::json::parse(without.out)["parameters"]["hankel"], false);
  const auto read_a = io::read_capture(dir / "with.csv"), read_b = io::read_capture(dir / "without.csv");
  ASSERT_TRUE(read_a && read_b);
  const Capture &a = *read_a, &b = *read_b;
  ASSERT_EQ(a.n_frames(), b.n_frames());
  std::size_t filled_differ = 0;
  for (std::size_t f = 0; f < a.n_frames(); ++f)
    for (std::size_t m = 0; m < a.n_markers(); ++m) {
      if (a.fill(f, m) == FillMethod::measured) {
        EXPECT_EQ(a.position(f, m), b.position(f, m)) << f;
      } else if ((a.position(f, m) - b.position(f, m)).norm() > 1e-6) {
        ++filled_differ;
      }
    }
  EXPECT_GT(filled_differ, 0u);
  write_text(dir / "p.json", R"({"hankel": false})");
  const CliResult from_params =
      run_papilio({"process", in, "-o", (dir / "params.csv").string(), "--params", (dir / "p.json").string(), "--json", "-"});
  ASSERT_EQ(from_params.exit_code, 0) << from_params.err;
  EXPECT_EQ(nlohmann::json::parse(from_params.out)["parameters"]["hankel"], false);
}

// The Hankel predictor belongs to the papilio fill: turning it off with another method would do
// nothing, so it is refused, from the flag and from a params file.
TEST(CliProcess, NoHankelWithAnotherMethodIsAUsageError) {
  TempDir dir;
  const std::string in = write_gappy_flight(dir);
  const CliResult flag = run_papilio({"process", in, "-o", (dir / "a.txt").string(), "--method", "spline", "--no-hankel"});
  EXPECT_EQ(flag.exit_code, 2);
  EXPECT_NE(flag.err.find("--no-hankel (params \"hankel\": false) applies to --method papilio only, not 'spline'"),
            std::string::npos) << flag.err;
  write_text(dir / "p.json", R"({"method": "paper", "hankel": false})");
  const CliResult params = run_papilio({"process", in, "-o", (dir / "b.txt").string(), "--params", (dir / "p.json").string()});
  EXPECT_EQ(params.exit_code, 2);
  EXPECT_NE(params.err.find("not 'paper'"), std::string::npos) << params.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "a.txt") || std::filesystem::exists(dir / "b.txt"));
  // Flags override the file before the combination is checked; without a fill there is nothing to refuse.
  EXPECT_EQ(run_papilio({"process", in, "-o", (dir / "c.txt").string(), "--params", (dir / "p.json").string(),
                         "--method", "papilio"}).exit_code, 0);
  EXPECT_EQ(run_papilio({"process", in, "-o", (dir / "d.txt").string(), "--method", "spline", "--no-hankel", "--no-fill"})
                .exit_code, 0);
}

TEST(CliProcess, ParamsFileIsReadAndFlagsOverrideIt) {
  TempDir dir;
  const std::string in = write_gappy_flight(dir);
  write_text(dir / "p.json", R"({"method": "spline", "step_m": 5, "sg_window": 21, "sg_order": 4})");
  const CliResult r = run_papilio({"process", in, "-o", (dir / "out.txt").string(), "--params",
                                   (dir / "p.json").string(), "--sg-order", "3", "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  EXPECT_EQ(json["parameters"]["method"], "spline");
  EXPECT_EQ(json["parameters"]["sg_window"], 21);
  EXPECT_EQ(json["parameters"]["sg_order"], 3);
  EXPECT_EQ(json["markers"][2]["filled"]["symmetry"], 0);
}

TEST(CliProcess, UnknownParamsKeyExitsOneNamingIt) {
  TempDir dir;
  const std::string in = write_gappy_flight(dir);
  write_text(dir / "p.json", R"({"window": 21})");
  const CliResult r = run_papilio({"process", in, "-o", (dir / "out.txt").string(), "--params", (dir / "p.json").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "unknown key 'window'")) << r.err;
}

TEST(CliProcess, OutputEqualToInputIsAUsageError) {
  TempDir dir;
  const std::string in = write_gappy_flight(dir);
  const std::string before = read_text(in);
  const CliResult r = run_papilio({"process", in, "-o", in});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(read_text(in), before);
}

TEST(CliProcess, InvalidSmoothingOptionsExitTwoNamingTheOption) {
  TempDir dir;
  const std::string in = write_gappy_flight(dir), out = (dir / "out.txt").string();
  const CliResult even = run_papilio({"process", in, "-o", out, "--sg-window", "18"});
  EXPECT_EQ(even.exit_code, 2);
  EXPECT_TRUE(contains(even.err, "--sg-window")) << even.err;
  const CliResult order = run_papilio({"process", in, "-o", out, "--sg-window", "9", "--sg-order", "9"});
  EXPECT_EQ(order.exit_code, 2);
  EXPECT_TRUE(contains(order.err, "--sg-order")) << order.err;
  EXPECT_EQ(run_papilio({"process", in, "-o", out, "--method", "magic"}).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliProcess, WindowLongerThanTheCaptureExitsOneSuggestingSgWindow) {
  TempDir dir;
  const std::string in = write_gappy_flight(dir, 15), out = (dir / "out.txt").string();
  const CliResult r = run_papilio({"process", in, "-o", out});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(contains(r.err, "--sg-window")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliProcess, EmptyInputExitsOne) {
  TempDir dir;
  write_text(dir / "empty.txt", "");
  const CliResult r = run_papilio({"process", (dir / "empty.txt").string(), "-o", (dir / "out.txt").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "empty.txt")) << r.err;
}

}  // namespace
}  // namespace papilio::test
