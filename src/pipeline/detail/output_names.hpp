#pragma once
// Output file stems shared by the pipeline commands that write one file set per input.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace papilio::pipeline::detail {

// The inputs' stems, made unique with -2, -3, ... when two inputs share one (a/f.txt, b/f.txt ->
// f, f-2), in input order.
inline std::vector<std::string> unique_stems(const std::vector<std::filesystem::path>& inputs) {
  std::set<std::string> used;
  std::vector<std::string> stems;
  for (const auto& input : inputs) {
    std::string stem = input.stem().string();
    for (int n = 2; used.count(stem); ++n) stem = input.stem().string() + "-" + std::to_string(n);
    used.insert(stem);
    stems.push_back(stem);
  }
  return stems;
}

}  // namespace papilio::pipeline::detail
