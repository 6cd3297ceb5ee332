#include "core/io/file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>

namespace continuum::core {

Result<std::string> readFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error{"cannot read " + path + ": " + std::strerror(errno)};
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    return Error{"cannot read " + path + ": " + std::strerror(EISDIR)};
  }
  // Read straight into the string, sized from fstat (plus one byte to see the end); a file that grows
  // meanwhile, or a pipe without a size, makes it grow by doubling.
  std::string text(S_ISREG(st.st_mode) && st.st_size > 0 ? static_cast<std::size_t>(st.st_size) + 1 : 1 << 16, '\0');
  std::size_t used = 0;
  for (;;) {
    if (used == text.size()) text.resize(2 * text.size());
    const ssize_t r = ::read(fd, text.data() + used, text.size() - used);
    if (r < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      return Error{"cannot read " + path + ": " + std::strerror(e)};
    }
    if (r == 0) break;
    used += static_cast<std::size_t>(r);
  }
  text.resize(used);
  ::close(fd);  // read-only: nothing can be lost when close fails
  return text;
}

Status writeFileAtomic(const std::string& path, std::string_view text) {
  static std::atomic<unsigned> counter{0};
  const std::string temp = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return Error{"cannot save " + path + ": cannot create " + temp + ": " + std::strerror(errno)};

  // Every failure below closes and removes the temporary and leaves the old file as it was.
  auto failure = [&](const char* step) -> Status {
    const int e = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    return Error{"cannot save " + path + ": " + step + ": " + std::strerror(e)};
  };

  // A replaced file keeps its permission bits.
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) {
    if (::fchmod(fd, st.st_mode & 07777) != 0) return failure("setting permissions failed");
  }
  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t w = ::write(fd, data, left);
    if (w < 0) {
      if (errno == EINTR) continue;
      return failure("write failed");
    }
    if (w == 0) {
      errno = EIO;
      return failure("write failed");
    }
    data += w;
    left -= static_cast<std::size_t>(w);
  }
  if (::fsync(fd) != 0) return failure("fsync failed");
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) return failure("close failed");
  if (::rename(temp.c_str(), path.c_str()) != 0) return failure("rename failed");

  // Make the rename itself durable. Best effort: some file systems refuse fsync on a directory, and the new
  // content is already in place, so a failure here is not reported.
  const auto slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const int dirFd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dirFd >= 0) {
    (void)::fsync(dirFd);
    ::close(dirFd);
  }
  return Ok{};
}

}  // namespace continuum::core
