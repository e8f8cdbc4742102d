#include "support/batch_fixture.hpp"

#include <chrono>
#include <string>

#include "support/flights.hpp"

namespace papilio::test {

std::vector<std::filesystem::path> make_batch_folder(const TempDir& dir, const std::vector<int>& flights) {
  std::vector<std::filesystem::path> out;
  for (int n : flights) {
    const auto target = dir.path() / flight_path(n).filename();
    std::filesystem::copy_file(flight_path(n), target);
    out.push_back(target);
  }
  std::string garbage(4096, '\0');
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = char((i * 131 + 7) % 256);
  write_text(dir / "corrupt.txt", garbage);
  out.push_back(dir / "corrupt.txt");
  return out;
}

void shift_mtime(const std::filesystem::path& path, int seconds) {
  std::filesystem::last_write_time(path, std::filesystem::file_time_type::clock::now() + std::chrono::seconds(seconds));
}

}  // namespace papilio::test
