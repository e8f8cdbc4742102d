#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

std::string flight(const char* name) { return shared_path(std::string("data/butterfly-flights/") + name).string(); }

TEST(CliBenchFill, JsonHasTheIssuesShapeAndSplitsMirroredFlights) {
  const CliResult r = run_papilio({"bench-fill", flight("flight01.txt"), flight("flight09.txt"), "--seeds", "2",
                                   "--methods", "paper,spline", "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["protocol"], "random30");
  EXPECT_EQ(j["seeds"], nlohmann::json::array({1, 2}));
  const auto& paper = j["methods"]["paper"];
  for (const char* key : {"gap_error_mm", "gap_error_sd_mm", "eps_mm", "q", "removed_frames"})
    EXPECT_TRUE(paper[key].is_number()) << key;
  EXPECT_EQ(paper["flights"]["flight01.txt"]["mirrored"], true);
  EXPECT_EQ(paper["flights"]["flight09.txt"]["mirrored"], false);
  EXPECT_EQ(paper["mirrored"]["n_flights"], 1);
  EXPECT_EQ(paper["non_mirrored"]["n_flights"], 1);
  // The symmetric fill is near exact on the mirrored flight, not on the measured one.
  EXPECT_LT(paper["flights"]["flight01.txt"]["gap_error_mm"].get<double>(), 1.0);
  EXPECT_GT(paper["flights"]["flight09.txt"]["gap_error_mm"].get<double>(), 10.0);
  EXPECT_NE(r.err.find("non-mirrored"), std::string::npos);  // the table went to stderr
}

TEST(CliBenchFill, CutsAFlightWithGapsAndWarns) {
  TempDir dir;
  const CliResult r = run_papilio({"bench-fill", flight("flight06.txt"), "--seeds", "1", "--methods", "spline",
                                   "--csv", (dir / "b.csv").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("flight06.txt: 11 frames with missing markers; using frames 0-167 (168 of 179)"),
            std::string::npos) << r.err;
  const std::string csv = read_text(dir / "b.csv");
  EXPECT_EQ(csv.rfind("method,flight,seed,mirrored,n_frames,removed_frames,gap_error_mm,eps_mm,q\n", 0), 0u);
  EXPECT_NE(csv.find("spline,flight06.txt,1,no,168,"), std::string::npos) << csv;
}

TEST(CliBenchFill, XgboostRunsAsAFillMethod) {
  const CliResult r = run_papilio({"bench-fill", flight("flight08.txt"), "--seeds", "1", "--methods", "xgboost", "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double gap = j["methods"]["xgboost"]["gap_error_mm"].get<double>();
  EXPECT_GT(gap, 1.0);
  EXPECT_LT(gap, 30.0);
}

// The field's figures: distribution, gap-length bins in frames and wingbeats, edge jumps, the
// estimate's calibration and per flight, in the table and the JSON.
TEST(CliBenchFill, ReportsTheFieldsFigures) {
  const CliResult r = run_papilio({"bench-fill", flight("flight08.txt"), flight("flight09.txt"), "--seeds", "2",
                                   "--methods", "papilio,spline", "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* section : {"median", "p95", "by gap length in frames", "by gap length in wingbeats", "edge jumps",
                              "estimated error", "per flight, left wing"})
    EXPECT_NE(r.err.find(section), std::string::npos) << section;
  const auto j = nlohmann::json::parse(r.out);
  const auto& figures = j["methods"]["papilio"]["figures"];
  const auto& all = figures["distribution"]["all"];
  EXPECT_LE(all["median_mm"].get<double>(), all["p95_mm"].get<double>());
  EXPECT_LE(all["p95_mm"].get<double>(), all["max_mm"].get<double>());
  ASSERT_EQ(figures["by_gap_frames"].size(), 5u);
  EXPECT_EQ(figures["by_gap_frames"][0]["bin"], "<=10");
  std::size_t binned = 0;
  for (const auto& bin : figures["by_gap_frames"]) binned += bin["n"].get<std::size_t>();
  EXPECT_EQ(binned, all["n"].get<std::size_t>());
  EXPECT_EQ(figures["by_gap_wingbeats"][4]["bin"], ">2");
  EXPECT_GT(figures["edges"]["n"].get<int>(), 0);
  EXPECT_GT(figures["calibration"]["all"]["coverage"].get<double>(), 0.3);  // papilio estimates its error
  EXPECT_TRUE(j["methods"]["spline"]["figures"]["calibration"]["all"]["coverage"].is_null());  // the spline does not
  EXPECT_TRUE(figures["flights"]["flight09.txt"]["distribution"]["max_mm"].is_number());
  EXPECT_TRUE(j["flights"][0]["period_frames"].is_number());
}

// Filled runs join the measured samples without a jump: the second difference across each edge
// is no larger than the truth's there (pinned: papilio 0.91 mm mean and 3.8 mm max against the
// truth's 1.30 and 24.5 on these flights; the paper's method, smoothed after the fill, 2.36 mean).
TEST(CliBenchFill, FilledRunsJoinTheirEdgesWithoutAJump) {
  const CliResult r = run_papilio({"bench-fill", flight("flight02.txt"), flight("flight03.txt"), flight("flight08.txt"),
                                   flight("flight09.txt"), "--seeds", "3", "--methods", "papilio,paper", "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& ours = j["methods"]["papilio"]["figures"]["edges"];
  const auto& paper = j["methods"]["paper"]["figures"]["edges"];
  ASSERT_GT(ours["n"].get<int>(), 20);
  EXPECT_LT(ours["mean_mm"].get<double>(), ours["truth_mean_mm"].get<double>());
  EXPECT_LT(ours["max_mm"].get<double>(), 0.5 * ours["truth_max_mm"].get<double>());
  EXPECT_GT(paper["mean_mm"].get<double>(), paper["truth_mean_mm"].get<double>());  // the check can fail
}

TEST(CliBenchFill, BothWingsLongIsAProtocol) {
  const CliResult r = run_papilio({"bench-fill", flight("flight11.txt"), "--protocol", "both-wings-long", "--seeds",
                                   "1", "--methods", "spline", "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["protocol"], "both-wings-long");
}

TEST(CliBenchFill, UnknownProtocolAndMethodAreUsageErrors) {
  EXPECT_EQ(run_papilio({"bench-fill", flight("flight01.txt"), "--protocol", "random45"}).exit_code, 2);
  const CliResult r = run_papilio({"bench-fill", flight("flight01.txt"), "--methods", "magic"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'magic' is not a fill method"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace papilio::test
