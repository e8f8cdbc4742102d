// `papilio process` on every kind of input issue 2 names: the 12 shared flights with injected
// gaps, written as QTM TSV and papilio CSV; and the bad inputs, each with its exit code and message.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <papilio/io/capture_io.hpp>

#include "support/cli.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

// Frame at a fraction of the capture (the shortest shared flight has 97 frames).
std::size_t at(const Capture& c, double fraction) { return std::size_t(fraction * double(c.n_frames())); }

// Wipes the left wing over 20-40% of the frames, the right wing over 50-60%, the thorax over
// 70-72% and both wings over 80-83%.
void inject_gaps(Capture& c) {
  auto wipe = [&](std::size_t marker, double first, double last) {
    for (std::size_t f = at(c, first); f < at(c, last); ++f) c.clear(f, marker);
  };
  wipe(2, 0.20, 0.40);
  wipe(1, 0.50, 0.60);
  wipe(0, 0.70, 0.72);
  wipe(1, 0.80, 0.83);
  wipe(2, 0.80, 0.83);
}

class ProcessSharedFlight : public ::testing::TestWithParam<std::pair<int, const char*>> {};

TEST_P(ProcessSharedFlight, InjectedGapsAreFilledThroughTsvAndCsv) {
  const auto [number, extension] = GetParam();
  const std::string name = "flight" + std::string(number < 10 ? "0" : "") + std::to_string(number);
  auto flight = io::read_capture(shared_path("data/butterfly-flights/" + name + ".txt"));
  ASSERT_TRUE(flight) << flight.error().message;
  inject_gaps(*flight);
  TempDir dir;
  const auto in = dir / (name + "." + extension);
  ASSERT_TRUE(io::write_capture(in, *flight));
  // The paper's method (symmetry for one wing, spline for the thorax and both wings) and the
  // default method (papilio's own fill, recorded as `model`).
  for (const auto& [method, wing_fill] : {std::pair{"paper", FillMethod::symmetry}, std::pair{"", FillMethod::model}}) {
    std::vector<std::string> args{"process", in.string(), "-o", (dir / "out.csv").string(), "--thorax", "thorax",
                                  "--right-wing", "right_wing", "--left-wing", "left_wing"};
    if (*method) args.insert(args.end(), {"--method", method});
    const CliResult r = run_papilio(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    auto out = io::read_capture(dir / "out.csv");
    ASSERT_TRUE(out) << out.error().message;
    ASSERT_EQ(out->n_frames(), flight->n_frames());
    for (std::size_t m = 0; m < 3; ++m) EXPECT_EQ(out->missing_count(m), 0u) << name << " marker " << m;
    EXPECT_EQ(out->fill(at(*out, 0.30), 2), wing_fill) << name << " " << method;
    EXPECT_EQ(out->fill(at(*out, 0.71), 0), FillMethod::spline) << name << " " << method;
  }
}

std::vector<std::pair<int, const char*>> all_flights() {
  std::vector<std::pair<int, const char*>> cases;
  for (int n = 1; n <= 12; ++n) cases.push_back({n, n % 2 ? "tsv" : "csv"});
  return cases;
}
INSTANTIATE_TEST_SUITE_P(AllTwelve, ProcessSharedFlight, ::testing::ValuesIn(all_flights()),
                         [](const auto& p) { return "flight" + std::to_string(p.param.first) + "_" + p.param.second; });

struct BadInput {
  const char* name;
  std::string content;          // written to bad.txt
  std::vector<std::string> extra_args;
  int exit_code;
  const char* message_part;     // must appear in the one-line error
};

class ProcessBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(ProcessBadInput, ClearOneLineErrorAndNothingWritten) {
  const BadInput& c = GetParam();
  TempDir dir;
  write_text(dir / "bad.txt", c.content);
  std::vector<std::string> args{"process", (dir / "bad.txt").string(), "-o", (dir / "out.txt").string()};
  args.insert(args.end(), c.extra_args.begin(), c.extra_args.end());
  const CliResult r = run_papilio(args);
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  EXPECT_NE(r.err.find(c.message_part), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.txt"));
}

std::string rows(int n, const std::string& row) {
  std::string s;
  for (int i = 0; i < n; ++i) s += row + "\n";
  return s;
}

const std::string k_row = "1 2 3 4 5 6 7 8 9";
INSTANTIATE_TEST_SUITE_P(
    Issue2, ProcessBadInput,
    ::testing::Values(
        BadInput{"empty", "", {}, 1, "bad.txt"},
        BadInput{"wrong_columns", rows(30, k_row) + "1 2 3 4 5 6 7 8\n", {}, 1, "line 31"},
        BadInput{"non_numeric", rows(5, k_row) + "1 2 x 4 5 6 7 8 9\n" + rows(30, k_row), {}, 1, "line 6"},
        BadInput{"marker_always_missing", rows(40, "1 2 3 4 5 6 nan nan nan"), {}, 1, "missing in every frame"},
        BadInput{"rate_zero", rows(40, k_row), {"--rate", "0"}, 2, "rate"},
        BadInput{"window_longer", rows(10, k_row), {}, 1, "--sg-window"},
        BadInput{"order_not_below_window", rows(40, k_row), {"--sg-window", "9", "--sg-order", "9"}, 2, "--sg-order"}),
    [](const auto& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace papilio::test
