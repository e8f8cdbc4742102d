// Corrupted inputs: truncated and bit-flipped versions of the shared text files go through every
// text parser; each must return a value or a one-line error naming the source, never crash.
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <papilio/io/format_registry.hpp>

#include "support/paths.hpp"

namespace papilio::io {
namespace {

constexpr std::uint64_t k_seed = 20221116;

const std::vector<std::string> k_files = {
    "data/butterfly-flights/flight06.txt",
    "data/trc/opensim-core/exampleFormat.trc",
    "data/trc/opensim-core/std_walking2_markers.trc",
    "data/trc/btk/10002-20130626160334-Unnamed.trc",
    "data/csv/vicon-nexus/pyomeca_markers.csv",
};

void expect_graceful(const std::string& bytes, const std::string& what) {
  for (const FormatEntry& format : format_table()) {
    ParseContext context;
    context.source = "fuzz";
    context.rate_hz = 100.0;  // the formats without a rate get past their header
    const auto result = parse_capture(format, bytes, context);
    if (result) continue;
    EXPECT_EQ(result.error().message.rfind("fuzz", 0), 0u) << what << " " << format.name << ": " << result.error().message;
    EXPECT_EQ(result.error().message.find('\n'), std::string::npos) << what << " " << format.name;
  }
}

TEST(IoRobustness, TruncatedFilesNeverCrash) {
  std::mt19937_64 rng(k_seed);
  for (const std::string& file : k_files) {
    const std::string text = test::read_text(test::shared_path(file));
    std::uniform_int_distribution<std::size_t> cut(0, text.size());
    for (int i = 0; i < 12; ++i) expect_graceful(text.substr(0, cut(rng)), file + " (seed " + std::to_string(k_seed) + ")");
  }
}

TEST(IoRobustness, FlippedBytesNeverCrash) {
  std::mt19937_64 rng(k_seed);
  for (const std::string& file : k_files) {
    const std::string original = test::read_text(test::shared_path(file)).substr(0, 20000);
    std::uniform_int_distribution<std::size_t> where(0, original.size() - 1);
    std::uniform_int_distribution<int> byte(0, 255);
    for (int i = 0; i < 12; ++i) {
      std::string text = original;
      for (int k = 0; k < 8; ++k) text[where(rng)] = char(byte(rng));
      expect_graceful(text, file + " (seed " + std::to_string(k_seed) + ")");
    }
  }
}

TEST(IoRobustness, TinyAndOddBuffersNeverCrash) {
  const std::vector<std::string> buffers = {"", "\n", "\r\n", "#", "\t\t\t", ",,,", "PathFileType", "Trajectories\n",
                                  "NO_OF_FRAMES\t1\nMARKER_NAMES\n1\n", "frame,time,\n", std::string(1, '\0')};
  for (const std::string& text : buffers) expect_graceful(text, "odd buffer");
}

}  // namespace
}  // namespace papilio::io
