// The recent-files list: the documents opened or saved last, most recent first, at most kMaxFiles, each file
// once however its path was spelled (std::filesystem::weakly_canonical decides: "a/./b.json", "a/c/../b.json"
// and a symlink to it are one file). A file that no longer exists stays listed; exists() says which do.
//
// The list lives in a store file, one absolute path per line, "$XDG_CONFIG_HOME/continuum/recent-files.txt"
// (else "$HOME/.config/continuum/recent-files.txt"; with neither the list is kept in memory only). Every
// change reads the store again and writes it atomically (core::writeFileAtomic), so two editors running at
// once keep each other's files. A store that is missing, unreadable or corrupt reads as an empty list and is
// replaced by the next change; a path holding a line break is never listed. Pure C++: no GL, GLFW or ImGui.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/result.hpp"

namespace continuum::app {

class RecentFiles {
 public:
  static constexpr std::size_t kMaxFiles = 10;
  /// The largest store read (bytes). Ten paths of PATH_MAX (4096) bytes fit; a larger file is not ours.
  static constexpr std::size_t kMaxStoreBytes = 64 * 1024;

  /// "$XDG_CONFIG_HOME/continuum/recent-files.txt", else "$HOME/.config/continuum/recent-files.txt"; a variable
  /// that is unset, empty or relative counts as unset (the XDG rule); "" when neither gives a place.
  static std::string defaultStorePath();
  /// The list of defaultStorePath().
  static RecentFiles fromEnvironment() { return RecentFiles(defaultStorePath()); }

  /// The list kept in `storePath` ("" = in memory only), read now.
  explicit RecentFiles(std::string storePath);

  /// Puts `path` first, dropping its other spellings and the oldest entry past kMaxFiles, and writes the
  /// store. It is listed absolute, with the symlinks of its existing part resolved and lexically normal
  /// (weakly_canonical): the real place of the file, the spelling every other one is compared in. The list changes even
  /// when the store cannot be written; the error says why ("cannot save .../recent-files.txt: ..."). A path with a line
  /// break, or "", is refused with an error and changes nothing.
  core::Status add(const std::string& path);
  /// Drops `path` (any spelling of it) and writes the store.
  core::Status remove(const std::string& path);
  /// Empties the list and writes the store.
  core::Status clear();

  /// Most recent first.
  const std::vector<std::string>& paths() const { return paths_; }
  /// Whether paths()[index] is a regular file now (asks the file system each time).
  bool exists(std::size_t index) const;
  /// The paths that are regular files now, in order.
  std::vector<std::string> existingPaths() const;
  const std::string& storePath() const { return storePath_; }

 private:
  /// The store's list, or none when it is missing, unreadable or corrupt.
  bool readStore(std::vector<std::string>& out) const;
  core::Status writeStore() const;

  std::string storePath_;
  std::vector<std::string> paths_;
};

}  // namespace continuum::app
