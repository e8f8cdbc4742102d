#include <papilio/core/atomic_file.hpp>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include <cerrno>
#include <cstring>

#include <fcntl.h>
#include <unistd.h>

namespace papilio {
namespace fs = std::filesystem;

namespace {

fs::path temporary_beside(const fs::path& path) {
  static std::atomic<unsigned> counter{0};
  fs::path tmp = path;
  tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  return tmp;
}

Status check_writable_target(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return io_error(path.string() + ": is a directory, expected a file path");
  const fs::path parent = path.has_parent_path() ? path.parent_path() : fs::path(".");
  if (!fs::is_directory(parent, ec)) return io_error(path.string() + ": folder " + parent.string() + " does not exist");
  return {};
}

}  // namespace

Expected<AtomicFile> AtomicFile::create(const fs::path& path) {
  if (path == "-") return AtomicFile(path, {}, STDOUT_FILENO);
  PAPILIO_CHECK(check_writable_target(path));
  fs::path tmp = temporary_beside(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) return io_error(path.string() + ": cannot write (" + std::strerror(errno) + ")");
  return AtomicFile(path, std::move(tmp), fd);
}

AtomicFile::AtomicFile(AtomicFile&& other) noexcept
    : m_path(std::move(other.m_path)), m_tmp(std::move(other.m_tmp)), m_fd(other.m_fd), m_committed(other.m_committed) {
  other.m_fd = -1;
  other.m_committed = true;
}

AtomicFile::~AtomicFile() {
  if (m_fd < 0 || m_fd == STDOUT_FILENO) return;
  ::close(m_fd);
  if (!m_committed) {
    std::error_code ec;
    fs::remove(m_tmp, ec);
  }
}

Status AtomicFile::write(std::string_view bytes) {
  if (m_fd == STDOUT_FILENO) std::cout.flush();  // keep order with text already sent through std::cout
  while (!bytes.empty()) {
    const ssize_t n = ::write(m_fd, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return io_error(m_path.string() + ": write failed (" + std::strerror(n < 0 ? errno : ENOSPC) + ")");
    bytes.remove_prefix(std::size_t(n));
  }
  return {};
}

Status AtomicFile::commit() {
  if (m_fd == STDOUT_FILENO) return {};
  if (::close(m_fd) != 0) {
    m_fd = -1;
    std::error_code ec;
    fs::remove(m_tmp, ec);
    return io_error(m_path.string() + ": write failed (disk full?)");
  }
  m_fd = -1;
  std::error_code ec;
  fs::rename(m_tmp, m_path, ec);
  if (ec) {
    fs::remove(m_tmp, ec);
    return io_error(m_path.string() + ": cannot rename temporary file into place: " + ec.message());
  }
  m_committed = true;
  return {};
}

Status write_file_atomic(const fs::path& path, const std::function<Status(std::ostream&)>& writer) {
  if (path == "-") {
    Status status = writer(std::cout);
    std::cout.flush();
    return status;
  }
  PAPILIO_CHECK(check_writable_target(path));
  const fs::path tmp = temporary_beside(path);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return io_error(path.string() + ": cannot write (permission denied or read-only folder)");
    Status status = writer(out);
    out.flush();
    if (!status || !out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      if (!status) return status;
      return io_error(path.string() + ": write failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return io_error(path.string() + ": cannot rename temporary file into place: " + ec.message());
  }
  return {};
}

Status write_file_atomic(const fs::path& path, std::string_view content) {
  return write_file_atomic(path, [content](std::ostream& out) -> Status {
    out.write(content.data(), std::streamsize(content.size()));
    return {};
  });
}

namespace {

// Opens `path` for reading; fails (io) naming it when it is a directory, missing or unreadable.
Expected<std::ifstream> open_for_reading(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return io_error(path.string() + ": is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return io_error(path.string() + ": cannot open (" + (fs::exists(path, ec) ? "permission denied" : "no such file") + ")");
  return in;
}

}  // namespace

Expected<std::string> read_file_head(const fs::path& path, std::size_t max_bytes) {
  PAPILIO_TRY(std::ifstream in, open_for_reading(path));
  std::string head(max_bytes, '\0');
  in.read(head.data(), std::streamsize(max_bytes));
  head.resize(std::size_t(in.gcount()));
  return head;
}

Expected<std::string> read_file(const fs::path& path) {
  PAPILIO_TRY(std::ifstream in, open_for_reading(path));
  std::string content;
  in.seekg(0, std::ios::end);
  const auto size = in.tellg();
  if (size > 0) {
    content.resize(std::size_t(size));
    in.seekg(0);
    in.read(content.data(), size);
  }
  if (!in && !in.eof()) return io_error(path.string() + ": read failed");
  return content;
}

Status check_not_same_file(const fs::path& input, const fs::path& output) {
  std::error_code ec;
  if (output == "-") return {};
  if (fs::exists(output, ec) && fs::equivalent(input, output, ec))
    return usage_error(output.string() + ": output path is the input file; papilio never overwrites an input");
  if (fs::weakly_canonical(input, ec) == fs::weakly_canonical(output, ec))
    return usage_error(output.string() + ": output path is the input file; papilio never overwrites an input");
  return {};
}

}  // namespace papilio
