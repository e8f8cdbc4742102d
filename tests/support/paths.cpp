#include "support/paths.hpp"

#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace papilio::test {
namespace fs = std::filesystem;

fs::path shared_path(const std::string& relative) {
  const fs::path root = PAPILIO_SHARED_DIR;
  if (!fs::is_directory(root))
    throw std::runtime_error("shared reference data not found at " + root.string() +
                             " (clone papilio beside shared/, or configure with -DPAPILIO_SHARED_DIR=...)");
  const fs::path path = root / relative;
  if (!fs::exists(path)) throw std::runtime_error("missing shared file " + path.string());
  return path;
}

TempDir::TempDir() {
  std::random_device device;
  for (int attempt = 0; attempt < 100; ++attempt) {
    fs::path candidate = fs::temp_directory_path() / ("papilio-test-" + std::to_string(device()));
    if (fs::create_directory(candidate)) {
      m_path = candidate;
      return;
    }
  }
  throw std::runtime_error("cannot create a temporary folder");
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(m_path, ec);
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace papilio::test
