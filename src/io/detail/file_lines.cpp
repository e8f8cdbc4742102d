#include "io/detail/file_lines.hpp"

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace papilio::io::detail {

Expected<InputFile> InputFile::open(const std::filesystem::path& path) {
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
  return InputFile(path.string(), fd, size);
}

InputFile::InputFile(InputFile&& other) noexcept
    : m_path(std::move(other.m_path)), m_fd(other.m_fd), m_bytes(other.m_bytes) {
  other.m_fd = -1;
}

InputFile::~InputFile() {
  if (m_fd >= 0) ::close(m_fd);
}

Expected<std::size_t> InputFile::read(char* out, std::size_t n) const {
  while (true) {
    const ssize_t got = ::read(m_fd, out, n);
    if (got >= 0) return std::size_t(got);
    if (errno != EINTR) return io_error(m_path + ": read failed (" + std::strerror(errno) + ")");
  }
}

Expected<FileLines> FileLines::open(const std::filesystem::path& path, std::size_t buffer_bytes) {
  PAPILIO_TRY(InputFile file, InputFile::open(path));
  return FileLines(std::move(file), buffer_bytes);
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
  auto n = m_file.read(m_buffer.data() + m_end, m_buffer.size() - m_end);
  if (!n) {
    m_status = n.error();
    m_eof = true;
    return false;
  }
  if (*n == 0) m_eof = true;
  m_end += *n;
  return *n > 0;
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
