// Checks the one-way stage dependencies written in ARCHITECTURE.md: every `#include <papilio/X/...>`
// in include/papilio/<stage>/ and src/<stage>/ must name a stage that <stage> may depend on.
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>

namespace {
namespace fs = std::filesystem;

const std::map<std::string, std::set<std::string>> k_allowed = {
    {"core", {"core"}},
    {"io", {"core", "io"}},
    {"smooth", {"core", "smooth"}},
    {"fill", {"core", "fill", "smooth"}},
    {"clean", {"core", "clean"}},
    {"synth", {"core", "synth"}},
    {"analyze", {"core", "analyze"}},
    {"tune", {"core", "clean", "fill", "smooth", "tune"}},
    {"report", {"core", "analyze", "report"}},
    {"pipeline", {"core", "io", "clean", "smooth", "fill", "synth", "analyze", "tune", "report", "pipeline"}},
};

std::vector<std::string> violations_in(const fs::path& file, const std::set<std::string>& allowed) {
  static const std::regex include_re(R"(^\s*#\s*include\s*[<"]papilio/([a-z_]+)/)");
  std::vector<std::string> found;
  std::ifstream in(file);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    std::smatch match;
    if (std::regex_search(line, match, include_re) && !allowed.count(match[1]))
      found.push_back(file.string() + ":" + std::to_string(number) + ": " + line);
  }
  return found;
}

TEST(Architecture, IncludeRules) {
  const fs::path root = PAPILIO_SOURCE_DIR;
  std::size_t files_checked = 0;
  for (const auto& [stage, allowed] : k_allowed) {
    for (const fs::path& dir : {root / "include" / "papilio" / stage, root / "src" / stage}) {
      if (!fs::is_directory(dir)) continue;
      for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        ++files_checked;
        for (const auto& v : violations_in(entry.path(), allowed)) ADD_FAILURE() << "forbidden include: " << v;
      }
    }
  }
  EXPECT_GT(files_checked, 0u);
}

TEST(Architecture, EveryStageFolderIsInTheTable) {
  const fs::path root = PAPILIO_SOURCE_DIR;
  for (const auto& entry : fs::directory_iterator(root / "src")) {
    if (!entry.is_directory()) continue;
    EXPECT_TRUE(k_allowed.count(entry.path().filename().string()))
        << entry.path() << " is a stage folder missing from ARCHITECTURE.md's table";
  }
}

TEST(Architecture, LibraryNeverIncludesTheCli) {
  const fs::path root = PAPILIO_SOURCE_DIR;
  static const std::regex app_re(R"(#\s*include\s*"(commands/|command\.hpp|input_options))");
  for (const fs::path& dir : {root / "include", root / "src"}) {
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
      if (!entry.is_regular_file()) continue;
      std::ifstream in(entry.path());
      std::string text((std::istreambuf_iterator<char>(in)), {});
      EXPECT_FALSE(std::regex_search(text, app_re)) << entry.path() << " includes the CLI";
    }
  }
}

}  // namespace
