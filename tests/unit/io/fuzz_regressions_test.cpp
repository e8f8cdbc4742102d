// Replays the saved fuzzing inputs: every file of tests/fuzz/regressions/<harness>/ goes through
// the same function as the libFuzzer harness of that name (tests/fuzz/fuzz_support.hpp). Each must
// be accepted or rejected with a one-line error naming the source; under the asan preset a crash,
// leak or undefined behaviour fails the test. docs/robustness.md lists what each input once broke.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fuzz/fuzz_support.hpp"
#include "support/paths.hpp"

namespace papilio::fuzz {
namespace {

namespace fs = std::filesystem;

const fs::path k_regressions = fs::path(PAPILIO_SOURCE_DIR) / "tests" / "fuzz" / "regressions";

struct SavedInput {
  std::string harness;  // folder name: a reader name or "process"
  fs::path file;
};

std::vector<SavedInput> saved_inputs() {
  std::vector<SavedInput> out;
  for (const auto& dir : fs::directory_iterator(k_regressions))
    if (dir.is_directory())
      for (const auto& file : fs::directory_iterator(dir.path()))
        if (file.is_regular_file()) out.push_back({dir.path().filename().string(), file.path()});
  return out;
}

Outcome replay(const SavedInput& input) {
  const std::string bytes = test::read_text(input.file);
  return fuzz_harness(input.harness, bytes);
}

TEST(FuzzRegressions, EverySavedInputIsAcceptedOrCleanlyRejected) {
  const std::vector<SavedInput> inputs = saved_inputs();
  ASSERT_FALSE(inputs.empty()) << k_regressions;
  for (const SavedInput& input : inputs)
    EXPECT_NE(replay(input), Outcome::bad_message) << input.file;
}

// The harness runs `process` without the Hankel predictor (fuzz_support.hpp), so the timeout this
// input once gave (64 s in the Hankel completion under ASan) is checked here with the defaults:
// the predictor is left out, with its note, because one wing is 1% measured.
TEST(FuzzRegressions, TheMostlyUnmeasuredTrcLeavesOutTheHankelPredictor) {
  const std::string bytes = test::read_text(k_regressions / "process" / "trc-mostly-unmeasured-timeout.trc");
  auto capture = io::parse_capture(*io::find_format("trc"), bytes, fuzz_context());
  ASSERT_TRUE(capture) << capture.error().message;
  ASSERT_TRUE(io::assign_roles(*capture, io::MarkerMap{}, true));
  const auto result = pipeline::process(std::move(*capture), pipeline::ProcessOptions{});
  ASSERT_TRUE(result) << result.error().message;
  bool noted = false;
  for (const std::string& note : result->notes)
    noted = noted || note.find("of the wings' samples are measured") != std::string::npos;
  EXPECT_TRUE(noted);
  EXPECT_FALSE(result->capture.metadata.count("fill.hankel"));
}

TEST(FuzzRegressions, EveryFolderNamesAHarness) {
  for (const auto& dir : fs::directory_iterator(k_regressions)) {
    const std::string name = dir.path().filename().string();
    EXPECT_TRUE(name == "process" || io::find_format(name) != nullptr) << dir.path();
  }
}

}  // namespace
}  // namespace papilio::fuzz
