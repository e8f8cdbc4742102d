#pragma once
// The dataset text reader for files, parsing on every core: the file is read in blocks cut at line
// ends, each block split into one piece per thread; the pieces are parsed side by side into rows,
// then written side by side into the capture's series-major storage at their frame offsets. The
// result, warnings and error messages (line numbers included) are those of the serial parse_txt.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include <papilio/core/capture.hpp>
#include <papilio/core/expected.hpp>

namespace papilio::io::detail {

struct TxtParallelOptions {
  std::size_t block_bytes = std::size_t(16) << 20;    // bytes read per round (more when a line is longer)
  std::size_t n_threads = 0;                          // 0 = every core (thread_count)
  std::size_t min_piece_bytes = std::size_t(256) << 10;  // smaller blocks are not split further
};

// Fails as parse_txt, or (io) when the file cannot be opened or read.
Expected<Capture> read_txt_parallel(const std::filesystem::path& path, const std::string& source,
                                    std::optional<double> rate_hz, const TxtParallelOptions& options = {});

}  // namespace papilio::io::detail
