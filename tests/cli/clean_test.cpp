// `papilio clean`, `--no-clean`, `synth --faults`, `bench-fill --protocol faults`, and the clean
// section of `inspect`, against the built binary.
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <papilio/io/capture_io.hpp>

#include "support/cli.hpp"
#include "support/paths.hpp"

namespace papilio {
namespace {

using test::run_papilio;

nlohmann::json read_json(const std::filesystem::path& path) { return nlohmann::json::parse(test::read_text(path)); }

TEST(CliClean, SynthFaultsWritesTheLogBesideCaptureAndTruth) {
  test::TempDir dir;
  const auto r = run_papilio({"synth", "-o", (dir / "f.csv").string(), "--duration-s", "1", "--faults",
                              "swaps=2,spikes=0.01,fragments=1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json log = read_json(dir / "f.faults.json");
  EXPECT_EQ(log["swaps"].size(), 2u);
  EXPECT_EQ(log["fragments"].size(), 1u);
  EXPECT_GT(log["spikes"].size(), 0u);
  EXPECT_EQ(log["seed"], 1);
  EXPECT_TRUE(std::filesystem::exists(dir / "f.truth.csv"));
  auto capture = io::read_capture(dir / "f.csv");
  ASSERT_TRUE(capture) << capture.error().message;
  EXPECT_TRUE(capture->find_name("Unlabeled 1000"));
}

TEST(CliClean, BadFaultSpecIsAUsageError) {
  test::TempDir dir;
  const auto r = run_papilio({"synth", "-o", (dir / "f.csv").string(), "--faults", "swaps=two"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("swaps=two"), std::string::npos) << r.err;
  EXPECT_EQ(run_papilio({"synth", "-o", (dir / "f.txt").string(), "--faults", "fragments=1"}).exit_code, 2);
}

TEST(CliClean, CleansWritesTheRecordAndTheReport) {
  test::TempDir dir;
  ASSERT_EQ(run_papilio({"synth", "-o", (dir / "f.csv").string(), "--duration-s", "1", "--faults",
                         "swaps=1,spikes=0.01,fragments=1"}).exit_code, 0);
  const auto r = run_papilio({"clean", (dir / "f.csv").string(), "-o", (dir / "c.csv").string(), "--report",
                              (dir / "r.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("samples changed"), std::string::npos) << r.out;
  const nlohmann::json report = read_json(dir / "r.json");
  EXPECT_GT(report["samples_changed"].get<int>(), 0);
  EXPECT_GT(report["samples"]["relabelled"].get<int>(), 0);
  auto cleaned = io::read_capture(dir / "c.csv");
  ASSERT_TRUE(cleaned) << cleaned.error().message;
  // Every change is in the written record, but for the fragments' own samples: the fragment was
  // joined whole, so its column is gone (its samples are the 'fragment' entries of the wing).
  ASSERT_EQ(report["dropped_markers"].size(), 1u);
  EXPECT_EQ(cleaned->clean.size() + report["samples"]["moved"].get<std::size_t>(),
            report["samples_changed"].get<std::size_t>());
}

TEST(CliClean, NoCleanLeavesTheSpikesToTheFill) {
  test::TempDir dir;
  ASSERT_EQ(run_papilio({"synth", "-o", (dir / "f.txt").string(), "--duration-s", "0.6", "--faults", "spikes=0.02"}).exit_code, 0);
  ASSERT_EQ(run_papilio({"process", (dir / "f.txt").string(), "-o", (dir / "a.txt").string(), "--no-clean"}).exit_code, 0);
  ASSERT_EQ(run_papilio({"process", (dir / "f.txt").string(), "-o", (dir / "c.txt").string()}).exit_code, 0);
  EXPECT_NE(test::read_text(dir / "a.txt"), test::read_text(dir / "c.txt"));
  EXPECT_EQ(test::read_text(dir / "a.txt.fill.tsv").find("_clean"), std::string::npos);
  EXPECT_NE(test::read_text(dir / "c.txt.fill.tsv").find("rejected:spike"), std::string::npos);
}

TEST(CliClean, InspectShowsWhatTheStageWouldDo) {
  test::TempDir dir;
  ASSERT_EQ(run_papilio({"synth", "-o", (dir / "f.csv").string(), "--duration-s", "1", "--faults", "swaps=1"}).exit_code, 0);
  const auto r = run_papilio({"inspect", (dir / "f.csv").string(), "--json", (dir / "i.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("clean (what `papilio process` would change"), std::string::npos) << r.out;
  EXPECT_GT(read_json(dir / "i.json")["clean"]["samples"]["relabelled"].get<int>(), 0);
  EXPECT_EQ(io::read_capture(dir / "f.csv")->clean.size(), 0u);  // the file is not touched
}

TEST(CliClean, BenchFillFaultsReportsEveryKind) {
  test::TempDir dir;
  const auto r = run_papilio({"bench-fill", "--protocol", "faults", "--seeds", "2",
                              test::shared_path("data/butterfly-flights/flight05.txt").string(), "--json",
                              (dir / "b.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json b = read_json(dir / "b.json");
  for (const char* key : {"swaps", "spikes", "fragments", "error", "untouched"}) EXPECT_TRUE(b["pooled"].contains(key)) << key;
  EXPECT_GT(b["pooled"]["swaps"]["frames"].get<int>(), 0);
  EXPECT_NE(r.out.find("targets (pooled)"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace papilio
