// The file browser's model, without ImGui: a folder read into sorted entries, the filter and the hidden-file
// rule, going up, what a typed path means (a folder to go to, a file picked, or a message why neither), and
// the state of one browsing session (folder, listing, selection, message). app/file_browser.hpp draws it;
// tests drive it directly. Includes no GL, GLFW or ImGui header.
//
// Paths are strings as the rest of the editor has them. Folders are held absolute and lexically normal, with
// no trailing separator but for "/" itself (absoluteFolder). Nothing here throws: every file-system call
// takes an error_code, and a failure becomes a message naming the path and the system's reason ("Cannot
// open /srv/x: Permission denied").
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace continuum::app {

/// Open picks a file that exists; Save picks a folder and a name (which may exist: the dialog asks).
enum class BrowseMode { Open, Save };

/// Which files a listing shows (folders are always shown).
struct FileFilter {
  std::string label;                  ///< What the filter menu says: "*.json", "All files".
  std::vector<std::string> suffixes;  ///< A name passes when it ends with one of them (ASCII case-insensitive).
                                      ///< Empty: every name passes.
  bool passes(std::string_view fileName) const;
};

/// Open's filters: "*.json" (documents, fit inputs and splines are all JSON), then "All files".
std::vector<FileFilter> openFilters();
/// Save's filters for the extension a name gets: the extension's last part (".continuum.json" -> "*.json",
/// ".png" -> "*.png"), then "All files"; only "All files" for no extension.
std::vector<FileFilter> saveFilters(std::string_view extension);

struct FolderEntry {
  std::string name;  ///< The file name only.
  bool folder = false;
  bool operator==(const FolderEntry&) const = default;
};

/// The listing order: folders before files, then by name compared ASCII case-insensitively ("b" after "A"),
/// names equal but for case in byte order ("A" before "a"). Bytes above ASCII compare as they are.
bool listedBefore(const FolderEntry& a, const FolderEntry& b);

/// Every entry of `folder`, in listing order. A folder is a directory or a symlink to one; a file is a
/// regular file or a symlink to one; anything else (a broken link, a device, a FIFO, a socket) is left out:
/// there is nothing to open or to save over. Fails when the folder cannot be opened or read through ("Cannot
/// open /a/b: Permission denied", "... No such file or directory", "... Not a directory").
core::Result<std::vector<FolderEntry>> readFolder(const std::string& folder);

/// The entries of `all` that a listing shows: every folder and the files that pass `filter`; names beginning
/// with "." only when `showHidden`. Keeps the order.
std::vector<FolderEntry> visibleEntries(const std::vector<FolderEntry>& all, const FileFilter& filter, bool showHidden);

/// `path` made absolute (against the working directory) and lexically normal, without a trailing separator
/// ("/" stays "/"). Reads the file system only for the working directory.
std::string absoluteFolder(const std::string& path);
/// The folder above an absoluteFolder(); "/" for "/".
std::string parentFolder(const std::string& folder);
/// `folder` joined with an entry's `name`.
std::string childPath(const std::string& folder, const std::string& name);

/// `name` with `extension` appended when its file name has no extension of its own (no "." after its first
/// character): "drawing" -> "drawing.png", ".notes" -> ".notes.png", "drawing.v2" stays.
std::string withExtension(const std::string& name, std::string_view extension);

/// What a path typed into the dialog means.
struct TypedPath {
  enum class Kind { Folder, File, Invalid };
  Kind kind = Kind::Invalid;
  std::string path;     ///< Folder: the folder to go to; File: the file picked (absolute, lexically normal).
  std::string message;  ///< Invalid: why it is neither ("No such file or folder: /a/b.json").
};

/// Resolves `typed` against `folder` (an absoluteFolder()): a leading "~" or "~/" is $HOME, a relative path is
/// taken inside `folder`. An existing folder is a Folder in both modes; an existing regular file is a File
/// (Save asks before replacing it). Save also takes a name that does not exist yet in an existing folder,
/// with `extension` added as withExtension() does (a Folder if that name is one). Invalid: nothing typed, a
/// missing path in Open, a missing folder in Save, a trailing "/" after a file, a device or FIFO, a path that
/// cannot be looked at (the system's reason).
TypedPath resolveTypedPath(const std::string& folder, const std::string& typed, BrowseMode mode,
                           std::string_view extension = {});

/// One browsing session: where it is, what it lists, what is selected, and the last message. A folder that
/// cannot be read leaves everything as it was but the message, so the listing stays usable. The listing is
/// read from the file system only when the folder changes (goTo, up, refresh); the filter and the hidden
/// rule apply to what was read.
class FileBrowserModel {
 public:
  /// Starts a session in `where` (a folder, or a file whose folder is meant; "" = the working directory).
  /// When that cannot be read the message says why and the session starts in its nearest readable ancestor
  /// (or, when there is none, in `where` with an empty listing). `filters` empty: only "All files".
  void start(BrowseMode mode, const std::string& where, std::vector<FileFilter> filters);

  /// Reads `folder` (absolute, or relative to the current folder) and makes it the current one, with no
  /// selection. False when it cannot be read: the message says why and the rest is left as it was.
  bool goTo(const std::string& folder);
  /// Goes to the parent folder, with the folder it came from selected. False at "/" or when the parent
  /// cannot be read.
  bool up();
  /// Reads the current folder again, keeping the selected name when it is still listed.
  bool refresh();

  /// Entry `index` of entries(): a folder is gone into (nothing returned); a file's path is returned.
  std::optional<std::string> activate(std::size_t index);
  /// A path typed into the dialog (resolveTypedPath with this session's mode): a folder is gone into, a file's
  /// path is returned; otherwise the message says why.
  std::optional<std::string> enterTyped(const std::string& typed, std::string_view extension = {});

  void setFilter(std::size_t index);  ///< Keeps the selected name when it is still listed.
  void setShowHidden(bool show);      ///< Keeps the selected name when it is still listed.
  void select(std::optional<std::size_t> index);
  /// Moves the selection by `delta` entries, stopping at the ends; from no selection, down starts at the
  /// first entry and up at the last.
  void moveSelection(long delta);
  void setMessage(std::string message) { message_ = std::move(message); }

  BrowseMode mode() const { return mode_; }
  const std::string& folder() const { return folder_; }
  /// What the listing shows, folders first (visibleEntries of the current folder).
  const std::vector<FolderEntry>& entries() const { return visible_; }
  std::size_t folderCount() const { return visibleFolders_; }  ///< The folders among entries().
  std::optional<std::size_t> selected() const { return selected_; }
  const std::vector<FileFilter>& filters() const { return filters_; }
  std::size_t filter() const { return filter_; }
  bool showHidden() const { return showHidden_; }
  /// The last failure ("Cannot open /a: Permission denied"), "" after a successful change of folder.
  const std::string& message() const { return message_; }

 private:
  void rebuild(const std::optional<std::string>& keepSelected);

  BrowseMode mode_ = BrowseMode::Open;
  std::string folder_;
  std::vector<FolderEntry> all_;
  std::vector<FolderEntry> visible_;
  std::size_t visibleFolders_ = 0;
  std::optional<std::size_t> selected_;
  std::vector<FileFilter> filters_;
  std::size_t filter_ = 0;
  bool showHidden_ = false;
  std::string message_;
};

}  // namespace continuum::app
