#pragma once
// Running a helper program (gnuplot) safely: no shell, stdin from /dev/null, stdout and stderr
// into files of a private temporary folder. Private to src/report.
#include <filesystem>
#include <string>
#include <vector>

#include <papilio/core/expected.hpp>

namespace papilio::report::detail {

// A fresh folder under the system temp dir (mkdtemp), removed with everything in it on destruction.
class TempFolder {
 public:
  static Expected<TempFolder> create(const std::string& prefix);
  TempFolder(TempFolder&& other) noexcept : m_path(std::move(other.m_path)) { other.m_path.clear(); }
  TempFolder& operator=(TempFolder&&) = delete;
  TempFolder(const TempFolder&) = delete;
  ~TempFolder();
  const std::filesystem::path& path() const { return m_path; }

 private:
  explicit TempFolder(std::filesystem::path path) : m_path(std::move(path)) {}
  std::filesystem::path m_path;
};

// Runs `program args...` in `folder` and waits for it. Fails (io) when it cannot start, is killed,
// or exits non-zero; the message names the program and quotes the first line of its stderr.
Status run_program(const std::string& program, const std::vector<std::string>& args,
                   const std::filesystem::path& folder);

}  // namespace papilio::report::detail
