#pragma once
// Paths for tests: the shared reference data (read-only), a fresh temporary folder per test, and
// the built papilio binary.
#include <filesystem>
#include <string>

namespace papilio::test {

// A path below ../shared. Throws (failing the test loudly) when shared/ or the file is missing:
// a test that needs the reference data never skips silently.
std::filesystem::path shared_path(const std::string& relative);

// A new, empty folder under the system temp dir, removed when the object is destroyed.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return m_path; }
  std::filesystem::path operator/(const std::string& name) const { return m_path / name; }

 private:
  std::filesystem::path m_path;
};

// Writes text to a file (test fixtures).
void write_text(const std::filesystem::path& path, const std::string& text);
std::string read_text(const std::filesystem::path& path);

}  // namespace papilio::test
