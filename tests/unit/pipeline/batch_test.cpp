#include <papilio/pipeline/batch.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "support/batch_fixture.hpp"
#include "support/paths.hpp"

namespace papilio::test {
namespace {

using pipeline::BatchStatus;

pipeline::BatchOptions options_for(const TempDir& out, std::size_t jobs = 2) {
  pipeline::BatchOptions o;
  o.out_dir = out.path();
  o.jobs = jobs;
  return o;
}

TEST(Batch, ExpandsAFolderToItsCaptureFilesSorted) {
  TempDir dir;
  make_batch_folder(dir, {3, 1});
  write_text(dir / "notes.md", "not a capture");
  write_text(dir / "flight01.txt.fill.tsv", "sidecar");
  const auto inputs = pipeline::expand_inputs({dir.path().string()});
  ASSERT_TRUE(inputs) << inputs.error().message;
  ASSERT_EQ(inputs->size(), 3u);
  EXPECT_EQ((*inputs)[0].filename(), "corrupt.txt");
  EXPECT_EQ((*inputs)[1].filename(), "flight01.txt");
  EXPECT_EQ((*inputs)[2].filename(), "flight03.txt");
}

TEST(Batch, ExpandsAGlobAndRejectsAPatternMatchingNothing) {
  TempDir dir;
  make_batch_folder(dir, {1, 2});
  const auto inputs = pipeline::expand_inputs({(dir / "flight*.txt").string()});
  ASSERT_TRUE(inputs) << inputs.error().message;
  EXPECT_EQ(inputs->size(), 2u);
  const auto none = pipeline::expand_inputs({(dir / "nothing*.c3d").string()});
  ASSERT_FALSE(none);
  EXPECT_EQ(none.error().code, ErrorCode::usage);
  EXPECT_NE(none.error().message.find("nothing*.c3d"), std::string::npos);
}

TEST(Batch, ProcessesGoodFilesAndReportsTheCorruptOne) {
  TempDir dir, out;
  const auto inputs = make_batch_folder(dir, {1, 6});
  const auto result = pipeline::run_batch(inputs, options_for(out));
  ASSERT_TRUE(result) << result.error().message;
  EXPECT_EQ(result->n_ok, 2u);
  EXPECT_EQ(result->n_failed, 1u);
  EXPECT_EQ(result->files[2].status, BatchStatus::failed);
  EXPECT_NE(result->files[2].message.find("corrupt.txt"), std::string::npos) << result->files[2].message;
  EXPECT_TRUE(std::filesystem::exists(out / "flight01.processed.csv"));
  EXPECT_TRUE(std::filesystem::exists(out / "flight06.flight.json"));
  EXPECT_FALSE(std::filesystem::exists(out / "corrupt.processed.csv"));
}

TEST(Batch, WritesSummaryJsonAndCsvWithEveryFile) {
  TempDir dir, out;
  const auto inputs = make_batch_folder(dir, {1, 6});
  ASSERT_TRUE(pipeline::run_batch(inputs, options_for(out)));
  const auto j = nlohmann::json::parse(read_text(out / "summary.json"));
  EXPECT_EQ(j["n_files"], 3);
  EXPECT_EQ(j["n_failed"], 1);
  ASSERT_EQ(j["flights"].size(), 2u);
  EXPECT_GT(j["flights"][0]["flapping_frequency_hz"].get<double>(), 3.0);
  EXPECT_EQ(j["failed"][0].get<std::string>(), inputs[2].string());
  const std::string csv = read_text(out / "summary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);
  EXPECT_EQ(csv.rfind("file,status,message,length_s,", 0), 0u);
  EXPECT_NE(csv.find(",failed,"), std::string::npos);
}

// The summary records every setting of the run, as process's --json does, and the report flag.
TEST(Batch, SummaryRecordsTheProcessParameters) {
  TempDir dir, out;
  const auto inputs = make_batch_folder(dir, {1});
  pipeline::BatchOptions options = options_for(out);
  options.process.fill.hankel = false, options.process.clean_enabled = false, options.process.fill.max_gap_frames = 40;
  ASSERT_TRUE(pipeline::run_batch(inputs, options));
  const auto parameters = nlohmann::json::parse(read_text(out / "summary.json"))["parameters"];
  EXPECT_EQ(parameters.size(), 10u);  // process's nine, and the report flag
  EXPECT_EQ(parameters["report"], false);
  EXPECT_EQ(parameters["hankel"], false);
  EXPECT_EQ(parameters["clean"], false);
  EXPECT_EQ(parameters["max_gap_frames"], 40);
}

TEST(Batch, ParallelRunGivesTheSameKinematicsAsOneThread) {
  TempDir dir, out1, out4;
  const auto inputs = make_batch_folder(dir, {1, 2, 3, 6});
  const auto one = pipeline::run_batch(inputs, options_for(out1, 1));
  const auto four = pipeline::run_batch(inputs, options_for(out4, 4));
  ASSERT_TRUE(one && four);
  for (std::size_t f = 0; f < inputs.size(); ++f) {
    ASSERT_EQ(one->files[f].columns.size(), four->files[f].columns.size());
    for (std::size_t c = 0; c < one->files[f].columns.size(); ++c)
      EXPECT_EQ(one->files[f].columns[c].value, four->files[f].columns[c].value);
  }
  EXPECT_EQ(read_text(out1 / "flight02.processed.csv"), read_text(out4 / "flight02.processed.csv"));
}

TEST(Batch, ReRunSkipsUpToDateFilesAndKeepsTheirKinematics) {
  TempDir dir, out;
  const auto inputs = make_batch_folder(dir, {1, 6});
  for (const auto& in : inputs) shift_mtime(in, -100);
  const auto first = pipeline::run_batch(inputs, options_for(out));
  const auto second = pipeline::run_batch(inputs, options_for(out));
  ASSERT_TRUE(first && second);
  EXPECT_EQ(second->n_skipped, 2u);
  EXPECT_EQ(second->n_failed, 1u);  // a failed file is always retried
  EXPECT_EQ(second->files[0].columns.size(), first->files[0].columns.size());
  EXPECT_EQ(second->files[0].columns[1].value, first->files[0].columns[1].value);
}

TEST(Batch, ReprocessesANewerInputAndEverythingWithForce) {
  TempDir dir, out;
  const auto inputs = make_batch_folder(dir, {1, 6});
  for (const auto& in : inputs) shift_mtime(in, -100);
  ASSERT_TRUE(pipeline::run_batch(inputs, options_for(out)));
  shift_mtime(inputs[0], 100);
  const auto touched = pipeline::run_batch(inputs, options_for(out));
  ASSERT_TRUE(touched);
  EXPECT_EQ(touched->files[0].status, BatchStatus::ok);
  EXPECT_EQ(touched->files[1].status, BatchStatus::skipped);
  auto forced = options_for(out);
  forced.force = true;
  const auto again = pipeline::run_batch(inputs, forced);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->n_ok, 2u);
}

TEST(Batch, ReportsProgressOncePerFileInOrderOfCompletion) {
  TempDir dir, out;
  const auto inputs = make_batch_folder(dir, {1, 2, 6});
  std::vector<std::size_t> done;
  std::size_t failed = 0;
  const auto result = pipeline::run_batch(inputs, options_for(out, 3), [&](const auto& p, const auto&) {
    done.push_back(p.done);
    failed = p.failed;
    EXPECT_EQ(p.total, 4u);
  });
  ASSERT_TRUE(result);
  EXPECT_EQ(done, (std::vector<std::size_t>{1, 2, 3, 4}));
  EXPECT_EQ(failed, 1u);
}

TEST(Batch, FailsWhenTheOutputFolderCannotBeCreated) {
  TempDir dir;
  const auto inputs = make_batch_folder(dir, {1});
  write_text(dir / "plain", "a file");
  pipeline::BatchOptions o;
  o.out_dir = dir / "plain" / "out";
  const auto result = pipeline::run_batch(inputs, o);
  ASSERT_FALSE(result);
  EXPECT_EQ(result.error().code, ErrorCode::io);
}

}  // namespace
}  // namespace papilio::test
