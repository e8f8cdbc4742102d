#pragma once
// Reads a text file line by line through a fixed buffer, so a reader never holds the whole file:
// the same interface as LineCursor (next, line_number) over a file instead of a buffer. Memory
// is the buffer (grown only for a line longer than it), whatever the file's size.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include <papilio/core/expected.hpp>

namespace papilio::io::detail {

class FileLines {
 public:
  // Opens `path`; fails (io) naming it when missing, a directory or unreadable.
  static Expected<FileLines> open(const std::filesystem::path& path, std::size_t buffer_bytes = 4 << 20);
  FileLines(FileLines&& other) noexcept;
  FileLines& operator=(FileLines&&) = delete;
  ~FileLines();

  // False at the end of the file or on a read error (see status); otherwise sets `line` (without
  // "\n" / "\r\n", a UTF-8 BOM dropped from the first), valid until the next call.
  bool next(std::string_view& line);
  std::size_t line_number() const { return m_line_number; }
  // io error naming the file if a read failed; ok at a clean end of file.
  const Status& status() const { return m_status; }
  std::size_t file_bytes() const { return m_file_bytes; }

 private:
  FileLines(std::string path, int fd, std::size_t file_bytes, std::size_t buffer_bytes);
  bool refill();

  std::string m_path;
  int m_fd = -1;
  std::size_t m_file_bytes = 0;
  std::string m_buffer;
  std::size_t m_begin = 0, m_end = 0;  // unread bytes are m_buffer[m_begin, m_end)
  bool m_eof = false;
  std::size_t m_line_number = 0;
  Status m_status;
};

}  // namespace papilio::io::detail
