// Reading and writing whole files: the one place where Continuum touches the file system for its inputs
// and outputs (documents, pictures). Reads are bounded; writes are atomic, go through symlinks to their
// target and never replace what is not a regular file. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>

#include "core/result.hpp"

namespace continuum::core {

/// The largest input read unless the caller allows more (`--max-input`): 64 MiB, above the ~45 MB of JSON of a
/// 10^6-point fit input. Parsing JSON takes many times the text's size in memory, so an unbounded read of
/// /dev/zero or of a huge file would run the machine out of memory long before saying anything.
inline constexpr std::size_t kDefaultMaxInputBytes = std::size_t{64} << 20;

/// Read a whole file of at most `maxBytes` bytes. A larger regular file is refused from its size, before
/// anything is allocated; a pipe or device is read until it passes the limit. Errors name the path and the
/// system's reason ("cannot read a.json: No such file or directory", "cannot read /dev/zero: larger than the
/// 67108864 bytes an input may have (see --max-input)").
Result<std::string> readFile(const std::string& path, std::size_t maxBytes = kDefaultMaxInputBytes);

/// The same for a stream (standard input); `name` is what messages call it.
Result<std::string> readStream(std::istream& in, const std::string& name, std::size_t maxBytes = kDefaultMaxInputBytes);

/// Write `text` to `path` atomically, so that a reader sees the old file or the new one, never a part:
/// - `path` a symlink (or a chain of them): the file it finally names is written, and the link stays;
/// - a temporary file "<target>.tmp-<pid>-<n>" is made beside the target, written, fsync'ed and closed (every
///   return checked), then renamed over it; a replaced file keeps its permission bits;
/// - a target that exists and is not a regular file (a directory, a device such as /dev/null, a FIFO, a
///   socket) is refused and left alone.
/// On any failure the old file is untouched, the temporary is removed, and the error names `path` and the
/// reason ("cannot save a.json: write failed: File too large"). A process with a file-size limit must ignore
/// SIGXFSZ (main() does) so that going past it is a failed write rather than death by signal.
Status writeFileAtomic(const std::string& path, std::string_view text);

}  // namespace continuum::core
