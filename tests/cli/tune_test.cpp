#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <papilio/pipeline/process.hpp>

#include "support/cli.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

std::string flight(const char* name) { return shared_path(std::string("data/butterfly-flights/") + name).string(); }

TEST(CliTune, GridWritesParamsThatProcessReads) {
  TempDir dir;
  const CliResult r = run_papilio({"tune", flight("flight02.txt"), flight("flight04.txt"), "--seeds", "1",
                                   "--params-out", (dir / "p.json").string(), "--json", (dir / "t.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto params = nlohmann::json::parse(read_text(dir / "p.json"));
  EXPECT_EQ(params["method"], "paper");
  EXPECT_EQ(params["step_m"], 8);  // the released left wing was made with m = 8
  const auto t = nlohmann::json::parse(read_text(dir / "t.json"));
  EXPECT_EQ(t["grid_best"]["rank"], 1);
  EXPECT_EQ(t["space"]["n_configs"], 11970);
  EXPECT_EQ(t["cross_validation"]["scheme"], "leave-one-flight-out");
  const auto loaded = pipeline::load_params(dir / "p.json");  // what `process --params` reads
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(loaded->fill.step_m, 8u);
  EXPECT_EQ(loaded->smooth.window_frames, params["sg_window"].get<std::size_t>());
}

// --method tunes another fill the same way; the params file then selects that method.
TEST(CliTune, MethodIsTunedAndWrittenToTheParams) {
  TempDir dir;
  const CliResult r = run_papilio({"tune", flight("flight08.txt"), flight("flight09.txt"), "--seeds", "1", "--method",
                                   "papilio", "--params-out", (dir / "p.json").string(), "--json",
                                   (dir / "t.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("tune: method papilio"), std::string::npos) << r.out;
  EXPECT_EQ(nlohmann::json::parse(read_text(dir / "p.json"))["method"], "papilio");
  const auto t = nlohmann::json::parse(read_text(dir / "t.json"));
  EXPECT_EQ(t["method"], "papilio");
  const auto loaded = pipeline::load_params(dir / "p.json");
  ASSERT_TRUE(loaded) << loaded.error().message;
  EXPECT_EQ(loaded->fill.method, "papilio");
}

// On non-mirrored flights papilio's fill scores better than the paper's at its best configuration.
TEST(CliTune, PapilioBeatsPaperAtTheirOwnOptima) {
  auto best_q = [](const std::string& method) {
    const CliResult r = run_papilio({"tune", flight("flight08.txt"), flight("flight09.txt"), "--seeds", "1",
                                     "--method", method, "--json", "-"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out)["grid_best"]["q"].get<double>();
  };
  EXPECT_GT(best_q("papilio"), 1.5 * best_q("paper"));
}

TEST(CliTune, UnknownMethodIsAUsageError) {
  const CliResult r = run_papilio({"tune", flight("flight02.txt"), "--method", "magic"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("'magic' is not a fill method"), std::string::npos) << r.err;
}

TEST(CliTune, GroupsFileDrivesTheFolds) {
  TempDir dir;
  write_text(dir / "groups.txt", "flight02.txt butterfly1\nflight04.txt butterfly1\nflight05.txt butterfly2\n");
  const CliResult r = run_papilio({"tune", flight("flight02.txt"), flight("flight04.txt"), flight("flight05.txt"),
                                   "--seeds", "1", "--search", "ga", "--groups", (dir / "groups.txt").string(), "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto t = nlohmann::json::parse(r.out);
  EXPECT_EQ(t["search"], "ga");
  ASSERT_EQ(t["cross_validation"]["folds"].size(), 2u);
  EXPECT_EQ(t["cross_validation"]["folds"][0]["group"], "butterfly1");
  EXPECT_EQ(t["cross_validation"]["folds"][0]["flights"].size(), 2u);
  EXPECT_TRUE(t["ga_runs"][0]["rank"].is_number());
}

TEST(CliTune, FlightMissingFromGroupsIsBadData) {
  TempDir dir;
  write_text(dir / "groups.txt", "flight02.txt b1\n");
  const CliResult r = run_papilio({"tune", flight("flight02.txt"), flight("flight04.txt"), "--seeds", "1",
                                   "--groups", (dir / "groups.txt").string()});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("no group for flight flight04.txt"), std::string::npos) << r.err;
}

TEST(CliTune, BadSearchIsAUsageError) {
  EXPECT_EQ(run_papilio({"tune", flight("flight02.txt"), "--search", "anneal"}).exit_code, 2);
}

}  // namespace
}  // namespace papilio::test
