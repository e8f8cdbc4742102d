#include "io/detail/file_lines.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace papilio::io::detail {

Expected<FileLines> FileLines::open(const std::filesystem::path& path, std::size_t buffer_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return io_error(path.string() + ": is a directory, expected a file");
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
    return io_error(path.string() + ": cannot open (" + (errno == ENOENT ? "no such file" : std::strerror(errno)) + ")");
  struct stat st {};
  const std::size_t size = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) ? std::size_t(st.st_size) : 0;
#ifdef POSIX_FADV_SEQUENTIAL
  ::posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
#endif
  return FileLines(path.string(), fd, size, buffer_bytes);
}

FileLines::FileLines(std::string path, int fd, std::size_t file_bytes, std::size_t buffer_bytes)
    : m_path(std::move(path)), m_fd(fd), m_file_bytes(file_bytes), m_buffer(buffer_bytes, '\0') {}

FileLines::FileLines(FileLines&& other) noexcept
    : m_path(std::move(other.m_path)),
      m_fd(other.m_fd),
      m_file_bytes(other.m_file_bytes),
      m_buffer(std::move(other.m_buffer)),
      m_begin(other.m_begin),
      m_end(other.m_end),
      m_eof(other.m_eof),
      m_line_number(other.m_line_number),
      m_status(std::move(other.m_status)) {
  other.m_fd = -1;
}

FileLines::~FileLines() {
  if (m_fd >= 0) ::close(m_fd);
}

// Moves the unread tail to the front and reads more after it; grows the buffer when a single line
// fills it. False at end of file (nothing read) or on error.
bool FileLines::refill() {
  if (m_eof) return false;
  if (m_begin > 0) {
    std::memmove(m_buffer.data(), m_buffer.data() + m_begin, m_end - m_begin);
    m_end -= m_begin;
    m_begin = 0;
  }
  if (m_end == m_buffer.size()) m_buffer.resize(m_buffer.size() * 2);
  while (true) {
    const ssize_t n = ::read(m_fd, m_buffer.data() + m_end, m_buffer.size() - m_end);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      m_status = io_error(m_path + ": read failed (" + std::strerror(errno) + ")");
      m_eof = true;
      return false;
    }
    if (n == 0) m_eof = true;
    m_end += std::size_t(n);
    return n > 0;
  }
}

bool FileLines::next(std::string_view& line) {
  const void* nl = nullptr;
  while ((nl = std::memchr(m_buffer.data() + m_begin, '\n', m_end - m_begin)) == nullptr) {
    if (!refill()) break;
  }
  if (!m_status) return false;
  if (m_begin == m_end && !nl) return false;
  const char* begin = m_buffer.data() + m_begin;
  std::size_t length = nl ? std::size_t(static_cast<const char*>(nl) - begin) : m_end - m_begin;
  m_begin += nl ? length + 1 : length;
  if (length > 0 && begin[length - 1] == '\r') --length;
  line = std::string_view(begin, length);
  if (m_line_number++ == 0 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
  return true;
}

}  // namespace papilio::io::detail
