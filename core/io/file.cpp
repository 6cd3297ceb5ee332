#include "core/io/file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <istream>

#include "core/excerpt.hpp"

namespace continuum::core {
namespace {

/// A path as messages show it: one line, at most kMaxPathChars characters.
std::string shownPath(const std::string& path) {
  return excerpt(path, kMaxPathChars);
}

/// What is wrong with an input that passes the limit.
std::string tooLarge(const std::string& name, std::size_t maxBytes) {
  return "cannot read " + name + ": larger than the " + std::to_string(maxBytes) +
         " bytes an input may have (see --max-input)";
}

/// A file type in words, for refusing to write over it.
const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

/// The folder part of `path` ("." when it has none).
std::string folderOf(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
}

/// The file `path` finally names after following every symlink (a missing file is named by the last link or
/// by `path` itself); the error says why it may not be written.
Result<std::string> writeTarget(const std::string& path) {
  constexpr int kMaxLinks = 40;  // As the kernel's own limit on following links (ELOOP).
  std::string target = path;
  for (int links = 0;; ++links) {
    struct stat st {};
    if (::lstat(target.c_str(), &st) != 0) {
      if (errno == ENOENT) return target;  // A new file (the folder is checked by creating the temporary).
      return Error{std::strerror(errno)};
    }
    if (S_ISREG(st.st_mode)) return target;
    if (!S_ISLNK(st.st_mode)) return Error{std::string(kindOf(st.st_mode)) + " is there, not a regular file"};
    if (links == kMaxLinks) return Error{std::strerror(ELOOP)};
    std::string link(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : 256), '\0');
    for (;;) {
      const ssize_t n = ::readlink(target.c_str(), link.data(), link.size());
      if (n < 0) return Error{std::strerror(errno)};
      if (static_cast<std::size_t>(n) < link.size()) {
        link.resize(static_cast<std::size_t>(n));
        break;
      }
      link.resize(2 * link.size());  // The link changed meanwhile, or st_size was 0 (some file systems).
    }
    target = !link.empty() && link[0] == '/' ? link : folderOf(target) + "/" + link;
  }
}

}  // namespace

Result<std::string> readFile(const std::string& path, std::size_t maxBytes) {
  if (path.empty()) return Error{"cannot read a file with an empty name"};
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return Error{"cannot read " + shownPath(path) + ": " + std::strerror(errno)};
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    return Error{"cannot read " + shownPath(path) + ": " + std::strerror(EISDIR)};
  }
  const bool regular = S_ISREG(st.st_mode);
  if (regular && static_cast<std::uintmax_t>(st.st_size) > maxBytes) {
    ::close(fd);
    return Error{tooLarge(shownPath(path), maxBytes)};
  }
  // Read straight into the string, sized from fstat (plus one byte to see the end); a file that grows
  // meanwhile, or a pipe without a size, makes it grow by doubling, never past the limit (plus one byte).
  std::string text(regular && st.st_size > 0 ? static_cast<std::size_t>(st.st_size) + 1 : std::size_t{1} << 16, '\0');
  std::size_t used = 0;
  for (;;) {
    if (used == text.size()) {
      if (used > maxBytes) {
        ::close(fd);
        return Error{tooLarge(shownPath(path), maxBytes)};
      }
      text.resize(std::min(2 * text.size(), maxBytes + 1));
    }
    const ssize_t r = ::read(fd, text.data() + used, text.size() - used);
    if (r < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      return Error{"cannot read " + shownPath(path) + ": " + std::strerror(e)};
    }
    if (r == 0) break;
    used += static_cast<std::size_t>(r);
  }
  ::close(fd);  // read-only: nothing can be lost when close fails
  if (used > maxBytes) return Error{tooLarge(shownPath(path), maxBytes)};
  text.resize(used);
  return text;
}

Result<std::string> readStream(std::istream& in, const std::string& name, std::size_t maxBytes) {
  std::string text;
  char block[1 << 16];
  while (in.read(block, sizeof block) || in.gcount() > 0) {
    text.append(block, static_cast<std::size_t>(in.gcount()));
    if (text.size() > maxBytes) return Error{tooLarge(name, maxBytes)};
  }
  if (in.bad()) return Error{"cannot read " + name};
  return text;
}

Status writeFileAtomic(const std::string& path, std::string_view text) {
  auto target = writeTarget(path);
  if (!target) return Error{"cannot save " + shownPath(path) + ": " + target.error().message};
  static std::atomic<unsigned> counter{0};
  // The temporary sits beside the target. Its name is the target's cut to kTempStemBytes, so that a target
  // whose name is near the system's 255-byte limit still has room for the suffix.
  constexpr std::size_t kTempStemBytes = 200;
  const std::size_t slash = target->rfind('/');
  const std::size_t nameStart = slash == std::string::npos ? 0 : slash + 1;
  std::string temp = target->substr(0, nameStart + std::min(kTempStemBytes, target->size() - nameStart));
  temp += ".tmp-";
  temp += std::to_string(::getpid());
  temp += "-";
  temp += std::to_string(counter++);
  int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0)
    return Error{"cannot save " + shownPath(path) +
                 ": cannot create a temporary file beside it: " + std::strerror(errno)};

  // Every failure below closes and removes the temporary and leaves the old file as it was.
  auto failure = [&](const char* step) -> Status {
    const int e = errno;
    if (fd >= 0) ::close(fd);
    ::unlink(temp.c_str());
    return Error{"cannot save " + shownPath(path) + ": " + step + ": " + std::strerror(e)};
  };

  // A replaced file keeps its permission bits.
  struct stat st {};
  if (::stat(target->c_str(), &st) == 0 && S_ISREG(st.st_mode)) {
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
  if (::rename(temp.c_str(), target->c_str()) != 0) return failure("rename failed");

  // Make the rename itself durable. Best effort: some file systems refuse fsync on a directory, and the new
  // content is already in place, so a failure here is not reported.
  const int dirFd = ::open(folderOf(*target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dirFd >= 0) {
    (void)::fsync(dirFd);
    ::close(dirFd);
  }
  return Ok{};
}

}  // namespace continuum::core
