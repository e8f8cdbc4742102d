#include "io/detail/block_writer.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

namespace papilio::io::detail {

Status write_blocks(std::size_t n_frames, std::size_t frames_per_block, const FormatBlock& format,
                    const ChunkSink& sink) {
  frames_per_block = std::max<std::size_t>(frames_per_block, 1);
  const std::size_t n_blocks = (n_frames + frames_per_block - 1) / frames_per_block;
  const std::size_t n_threads =
      std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, std::min<std::size_t>(8, std::max<std::size_t>(n_blocks, 1)));
  std::vector<std::string> buffers(n_threads);
  for (std::size_t round = 0; round < n_blocks; round += n_threads) {
    const std::size_t count = std::min(n_threads, n_blocks - round);
    auto run = [&](std::size_t i) {
      const std::size_t first = (round + i) * frames_per_block;
      buffers[i].clear();
      format(first, std::min(n_frames, first + frames_per_block), buffers[i]);
    };
    std::vector<std::jthread> workers;
    for (std::size_t i = 1; i < count; ++i) workers.emplace_back(run, i);
    run(0);
    workers.clear();  // joins
    for (std::size_t i = 0; i < count; ++i) PAPILIO_CHECK(sink(buffers[i]));
  }
  return {};
}

char* write_shortest(char* out, double value, std::string_view nan_text) {
  if (std::isnan(value)) return std::copy(nan_text.begin(), nan_text.end(), out);
  return std::to_chars(out, out + 32, value).ptr;
}

char* write_shortest(char* out, float value, std::string_view nan_text) {
  if (std::isnan(value)) return std::copy(nan_text.begin(), nan_text.end(), out);
  return std::to_chars(out, out + 32, value).ptr;
}

}  // namespace papilio::io::detail
