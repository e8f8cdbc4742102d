#pragma once
// Atomic output: content goes to a temporary file beside the target, then is renamed over it, so
// a failure never leaves a half-written output.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

#include <papilio/core/expected.hpp>

namespace papilio {

// Writes `content` to `path` atomically. Fails (io) naming the path if the folder is missing or
// unwritable, or the path is a directory. "-" writes to stdout.
Status write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Same, with the content produced by a writer callback (for large outputs).
Status write_file_atomic(const std::filesystem::path& path,
                         const std::function<Status(std::ostream&)>& writer);

// An output file written in pieces and put in place atomically: the bytes go to a temporary file
// beside `path`, commit() renames it over `path`; destroyed uncommitted (an error on the way), the
// temporary is removed and `path` is untouched. "-" streams to stdout (commit only flushes).
class AtomicFile {
 public:
  // Fails (io) naming the path if the folder is missing or unwritable, or the path is a directory.
  static Expected<AtomicFile> create(const std::filesystem::path& path);
  AtomicFile(AtomicFile&& other) noexcept;
  AtomicFile& operator=(AtomicFile&&) = delete;
  AtomicFile(const AtomicFile&) = delete;
  ~AtomicFile();

  // Appends bytes; fails (io) on a short write (disk full).
  Status write(std::string_view bytes);
  Status commit();

 private:
  AtomicFile(std::filesystem::path path, std::filesystem::path tmp, int fd) : m_path(std::move(path)), m_tmp(std::move(tmp)), m_fd(fd) {}
  std::filesystem::path m_path, m_tmp;
  int m_fd = -1;
  bool m_committed = false;
};

// Reads a whole file; fails (io) naming the path if it is missing, a directory or unreadable.
Expected<std::string> read_file(const std::filesystem::path& path);

// The first `max_bytes` bytes of a file (fewer if it is shorter); fails as read_file.
Expected<std::string> read_file_head(const std::filesystem::path& path, std::size_t max_bytes);

// Fails (usage) when `output` names the same file as `input` (papilio never overwrites an input).
Status check_not_same_file(const std::filesystem::path& input, const std::filesystem::path& output);

}  // namespace papilio
