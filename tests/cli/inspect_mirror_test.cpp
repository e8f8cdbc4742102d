#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

TEST(CliInspectMirror, MirroredFlightShowsItsStep) {
  const auto path = shared_path("data/butterfly-flights/flight02.txt").string();
  const CliResult r = run_papilio({"inspect", path});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("frames 0-235: mirror (m = 8)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("=> mirrored flight (100% of frames)"), std::string::npos) << r.out;
}

TEST(CliInspectMirror, JsonReportsNonMirroredFlight) {
  const auto path = shared_path("data/butterfly-flights/flight09.txt").string();
  const CliResult r = run_papilio({"inspect", path, "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mirror"]["mirrored"], false);
  EXPECT_EQ(j["mirror"]["mirrored_frames"], 0);
  EXPECT_EQ(j["mirror"]["checked_frames"], 124);
}

TEST(CliInspectMirror, ShortStretchOfFlight03IsNotMirrored) {
  const auto path = shared_path("data/butterfly-flights/flight03.txt").string();
  const CliResult r = run_papilio({"inspect", path, "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["mirror"]["mirrored"], true);
  EXPECT_EQ(j["mirror"]["checked_frames"].get<int>() - j["mirror"]["mirrored_frames"].get<int>(), 10);
}

}  // namespace
}  // namespace papilio::test
