// process() with and without the clean stage.
#include <papilio/pipeline/process.hpp>

#include <gtest/gtest.h>

#include <papilio/fill/registry.hpp>
#include <papilio/synth/faults.hpp>
#include <papilio/synth/synth.hpp>

namespace papilio::pipeline {
namespace {

Capture faulty_capture() {
  synth::SynthOptions options;
  options.seed = 12;
  auto flight = synth::generate(options);
  EXPECT_TRUE(flight);
  synth::FaultOptions faults;
  faults.seed = 12;
  faults.swaps = 1;
  faults.wing_spike_rate = 0.02;
  EXPECT_TRUE(synth::inject_faults(flight->observed, faults));
  return flight->observed;
}

bool same_values(const Capture& a, const Capture& b) {
  if (a.n_frames() != b.n_frames() || a.n_markers() != b.n_markers()) return false;
  for (std::size_t m = 0; m < a.n_markers(); ++m)
    for (std::size_t f = 0; f < a.n_frames(); ++f) {
      const Eigen::Vector3d p = a.position(f, m), q = b.position(f, m);
      const bool both_nan = !p.allFinite() && !q.allFinite();
      if (!both_nan && p != q) return false;
      if (a.fill(f, m) != b.fill(f, m)) return false;
    }
  return true;
}

TEST(ProcessClean, WithoutTheStageTheOutputIsTheFillAndSmoothingAlone) {
  ProcessOptions options;
  options.clean_enabled = false;
  auto result = process(faulty_capture(), options);
  ASSERT_TRUE(result) << result.error().message;
  Capture by_hand = faulty_capture();
  ASSERT_TRUE(fill::run_fill(by_hand, options.fill));
  std::vector<std::string> notes;
  ASSERT_TRUE(smooth::smooth_capture(by_hand, options.smooth, notes));
  EXPECT_TRUE(same_values(result->capture, by_hand));
  EXPECT_TRUE(result->capture.clean.empty());
  EXPECT_FALSE(result->clean);
  EXPECT_EQ(result->capture.metadata.count("clean"), 0u);
}

TEST(ProcessClean, ByDefaultTheStageRunsAndItsRecordReachesTheOutput) {
  auto result = process(faulty_capture(), ProcessOptions{});
  ASSERT_TRUE(result) << result.error().message;
  ASSERT_TRUE(result->clean);
  EXPECT_GT(result->clean->samples_changed(), 0u);
  EXPECT_EQ(result->capture.clean.size(), result->clean->samples_changed());
  const nlohmann::json summary = summary_json(*result, ProcessOptions{});
  EXPECT_EQ(summary["clean"]["samples_changed"], result->clean->samples_changed());
  EXPECT_EQ(summary["parameters"]["clean"], true);
}

TEST(ProcessClean, ParamsCanTurnItOff) {
  auto options = parse_params(R"({"clean": false})", "p.json");
  ASSERT_TRUE(options) << options.error().message;
  EXPECT_FALSE(options->clean_enabled);
  EXPECT_FALSE(parse_params(R"({"clean": 1})", "p.json"));
}

TEST(ProcessParams, HankelIsABoolean) {
  auto options = parse_params(R"({"hankel": false})", "p.json");
  ASSERT_TRUE(options) << options.error().message;
  EXPECT_FALSE(options->fill.hankel);
  const auto bad = parse_params(R"({"hankel": "no"})", "p.json");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, R"(p.json: 'hankel' must be true or false (got "no"))");
}

}  // namespace
}  // namespace papilio::pipeline
