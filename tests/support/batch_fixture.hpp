#pragma once
// A folder of captures for the batch tests: copies of shared flights plus one corrupt file.
#include <filesystem>
#include <vector>

#include "support/paths.hpp"

namespace papilio::test {

// Copies flightNN.txt for each number into `dir` and writes `dir`/corrupt.txt (binary garbage).
// Returns the copies followed by the corrupt file.
std::vector<std::filesystem::path> make_batch_folder(const TempDir& dir, const std::vector<int>& flights);

// Sets a file's modification time `seconds` into the future (or past, when negative) from now.
void shift_mtime(const std::filesystem::path& path, int seconds);

}  // namespace papilio::test
