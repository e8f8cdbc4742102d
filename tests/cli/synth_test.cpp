// `papilio synth`: files, summary, determinism and errors.
#include <cmath>
#include <filesystem>

#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>

#include "support/cli.hpp"
#include "support/paths.hpp"

namespace papilio {
namespace {

using test::run_papilio;

std::size_t missing_samples(const Capture& c) {
  std::size_t n = 0;
  for (std::size_t m = 0; m < c.n_markers(); ++m) n += c.missing_count(m);
  return n;
}

TEST(CliSynth, WritesCaptureAndTruthBesideIt) {
  test::TempDir dir;
  const auto r = run_papilio({"synth", "-o", (dir / "out.txt").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto observed = io::read_capture(dir / "out.txt");
  const auto truth = io::read_capture(dir / "out.truth.txt");
  ASSERT_TRUE(observed.has_value()) << observed.error().message;
  ASSERT_TRUE(truth.has_value()) << truth.error().message;
  EXPECT_EQ(observed->n_frames(), 250u);
  EXPECT_EQ(truth->n_frames(), 250u);
  EXPECT_GT(missing_samples(*observed), 100u);
  EXPECT_EQ(missing_samples(*truth), 0u);
}

TEST(CliSynth, PrintsOneLineSummary) {
  test::TempDir dir;
  const auto r = run_papilio({"synth", "-o", (dir / "out.txt").string(), "--seed", "7"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("250 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("% of frames missing a marker"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("seed 7"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1);
}

TEST(CliSynth, SameSeedSameBytesOtherSeedOtherBytes) {
  test::TempDir dir;
  auto make = [&](const std::string& name, const std::string& seed) {
    EXPECT_EQ(run_papilio({"synth", "-o", (dir / name).string(), "--seed", seed}).exit_code, 0);
    return test::read_text(dir / name);
  };
  const std::string a = make("a.txt", "3"), b = make("b.txt", "3"), c = make("c.txt", "4");
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(CliSynth, OptionsReachTheGenerator) {
  test::TempDir dir;
  const auto r = run_papilio({"synth", "-o", (dir / "s.txt").string(), "--duration-s", "0.3", "--rate", "250",
                              "--missing-fraction", "0", "--asymmetry", "none"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  io::ReadOptions at_250_hz;
  at_250_hz.rate_hz = 250.0;
  const auto observed = io::read_capture(dir / "s.txt", at_250_hz);
  ASSERT_TRUE(observed.has_value()) << observed.error().message;
  EXPECT_EQ(observed->n_frames(), 75u);
  EXPECT_EQ(missing_samples(*observed), 0u);
  EXPECT_NE(r.out.find("0.0% of frames"), std::string::npos) << r.out;
}

TEST(CliSynth, FiveMarkersToTxtIsAClearUsageError) {
  test::TempDir dir;
  const auto r = run_papilio({"synth", "-o", (dir / "five.txt").string(), "--markers", "5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("9-column txt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(".csv"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "five.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "five.truth.txt"));
}

TEST(CliSynth, FiveMarkersGoToCsvWithTheirRoles) {
  test::TempDir dir;
  const auto r = run_papilio({"synth", "-o", (dir / "five.csv").string(), "--markers", "5"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto observed = io::read_capture(dir / "five.csv");
  const auto truth = io::read_capture(dir / "five.truth.csv");
  ASSERT_TRUE(observed.has_value()) << observed.error().message;
  ASSERT_TRUE(truth.has_value()) << truth.error().message;
  ASSERT_EQ(observed->n_markers(), 5u);
  EXPECT_EQ(observed->marker(1).name, "RWD");
  EXPECT_EQ(observed->marker(1).role, Role::right_wing_dorsal);
  EXPECT_EQ(observed->marker(4).role, Role::left_wing_ventral);
  EXPECT_EQ(missing_samples(*truth), 0u);
  EXPECT_GT(missing_samples(*observed), 100u);
}

TEST(CliSynth, BadOptionsExitTwo) {
  test::TempDir dir;
  const std::string out = (dir / "x.txt").string();
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"synth", "-o", out, "--missing-fraction", "1.5"},
        {"synth", "-o", out, "--asymmetry", "lopsided"},
        {"synth", "-o", out, "--markers", "4"},
        {"synth", "-o", out, "--rate", "0"},
        {"synth", "-o", "-"},
        {"synth"}}) {
    const auto r = run_papilio(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_FALSE(r.err.empty());
  }
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(CliSynth, UnwritableFolderExitsOneAndLeavesNothing) {
  test::TempDir dir;
  const auto r = run_papilio({"synth", "-o", (dir / "no" / "x.txt").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
}

}  // namespace
}  // namespace papilio
