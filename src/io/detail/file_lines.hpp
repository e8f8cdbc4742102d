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

// A file opened for reading: descriptor (closed by the destructor) and size in bytes (0 when not
// a regular file).
class InputFile {
 public:
  // Fails (io) naming `path` when it is missing, a directory or unreadable.
  static Expected<InputFile> open(const std::filesystem::path& path);
  InputFile(InputFile&& other) noexcept;
  InputFile& operator=(InputFile&&) = delete;
  ~InputFile();
  int fd() const { return m_fd; }
  std::size_t bytes() const { return m_bytes; }
  const std::string& path() const { return m_path; }
  // Reads up to `n` bytes into `out`; 0 at the end of the file. Fails (io) naming the file.
  Expected<std::size_t> read(char* out, std::size_t n) const;

 private:
  InputFile(std::string path, int fd, std::size_t bytes) : m_path(std::move(path)), m_fd(fd), m_bytes(bytes) {}
  std::string m_path;
  int m_fd = -1;
  std::size_t m_bytes = 0;
};

class FileLines {
 public:
  // Opens `path`; fails (io) naming it when missing, a directory or unreadable.
  static Expected<FileLines> open(const std::filesystem::path& path, std::size_t buffer_bytes = 4 << 20);

  // False at the end of the file or on a read error (see status); otherwise sets `line` (without
  // "\n" / "\r\n", a UTF-8 BOM dropped from the first), valid until the next call.
  bool next(std::string_view& line);
  std::size_t line_number() const { return m_line_number; }
  // io error naming the file if a read failed; ok at a clean end of file.
  const Status& status() const { return m_status; }
  std::size_t file_bytes() const { return m_file.bytes(); }

 private:
  FileLines(InputFile file, std::size_t buffer_bytes) : m_file(std::move(file)), m_buffer(buffer_bytes, '\0') {}
  bool refill();

  InputFile m_file;
  std::string m_buffer;
  std::size_t m_begin = 0, m_end = 0;  // unread bytes are m_buffer[m_begin, m_end)
  bool m_eof = false;
  std::size_t m_line_number = 0;
  Status m_status;
};

}  // namespace papilio::io::detail
