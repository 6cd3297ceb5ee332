#include "app/file_listing.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <utility>

namespace continuum::app {

namespace fs = std::filesystem;

namespace {

unsigned char folded(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 'A' && u <= 'Z' ? static_cast<unsigned char>(u - 'A' + 'a') : u;
}

bool endsWithFolded(std::string_view text, std::string_view suffix) {
  if (suffix.size() > text.size()) return false;
  const std::string_view tail = text.substr(text.size() - suffix.size());
  return std::equal(tail.begin(), tail.end(), suffix.begin(), [](char a, char b) { return folded(a) == folded(b); });
}

FileFilter allFiles() {
  return {"All files", {}};
}

std::string cannotOpen(const std::string& path, const std::error_code& ec) {
  std::string message = "Cannot open ";
  message += path;
  message += ": ";
  message += ec.message();
  return message;
}

// "~" and "~/..." as $HOME; anything else as it is.
std::string expandHome(const std::string& typed) {
  if (typed != "~" && typed.rfind("~/", 0) != 0) return typed;
  const char* home = std::getenv("HOME");
  if (home == nullptr || *home == '\0') return typed;
  std::string expanded = home;
  expanded += typed.substr(1);
  return expanded;
}

std::string withoutTrailingSeparator(std::string path) {
  while (path.size() > 1 && path.back() == '/') path.pop_back();
  return path;
}

}  // namespace

bool FileFilter::passes(std::string_view fileName) const {
  if (suffixes.empty()) return true;
  return std::any_of(suffixes.begin(), suffixes.end(),
                     [&](const std::string& suffix) { return endsWithFolded(fileName, suffix); });
}

std::vector<FileFilter> openFilters() {
  return {{"*.json", {".json"}}, allFiles()};
}

std::vector<FileFilter> saveFilters(std::string_view extension) {
  const auto dot = extension.find_last_of('.');
  if (dot == std::string_view::npos || dot + 1 >= extension.size()) return {allFiles()};
  const std::string last(extension.substr(dot));
  std::string label = "*";
  label += last;
  return {{label, {last}}, allFiles()};
}

bool listedBefore(const FolderEntry& a, const FolderEntry& b) {
  if (a.folder != b.folder) return a.folder;
  const std::size_t n = std::min(a.name.size(), b.name.size());
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char ca = folded(a.name[i]), cb = folded(b.name[i]);
    if (ca != cb) return ca < cb;
  }
  if (a.name.size() != b.name.size()) return a.name.size() < b.name.size();
  return a.name < b.name;
}

core::Result<std::vector<FolderEntry>> readFolder(const std::string& folder) {
  std::error_code ec;
  fs::directory_iterator it(folder, ec);
  if (ec) return core::Error{cannotOpen(folder, ec)};
  std::vector<FolderEntry> entries;
  for (const fs::directory_iterator end; it != end; it.increment(ec)) {
    // The entry's type comes from the directory itself where the system gives it; only symlinks are followed.
    std::error_code typeError;
    const bool isFolder = it->is_directory(typeError);
    if (!isFolder && !it->is_regular_file(typeError)) continue;
    entries.push_back({it->path().filename().string(), isFolder});
  }
  if (ec) {
    std::string message = "Cannot read ";
    message += folder;
    message += ": ";
    message += ec.message();
    return core::Error{message};
  }
  std::sort(entries.begin(), entries.end(), listedBefore);
  return entries;
}

std::vector<FolderEntry> visibleEntries(const std::vector<FolderEntry>& all, const FileFilter& filter,
                                        bool showHidden) {
  std::vector<FolderEntry> shown;
  for (const FolderEntry& e : all) {
    if (!showHidden && !e.name.empty() && e.name.front() == '.') continue;
    if (!e.folder && !filter.passes(e.name)) continue;
    shown.push_back(e);
  }
  return shown;
}

std::string absoluteFolder(const std::string& path) {
  std::error_code ec;
  fs::path p = path.empty() ? fs::path(".") : fs::path(path);
  if (p.is_relative()) {
    const fs::path absolute = fs::absolute(p, ec);
    if (!ec) p = absolute;
  }
  return withoutTrailingSeparator(p.lexically_normal().string());
}

std::string parentFolder(const std::string& folder) {
  const fs::path p(withoutTrailingSeparator(folder));
  if (!p.has_relative_path()) return p.string();  // The root (or "").
  return withoutTrailingSeparator(p.parent_path().string());
}

std::string childPath(const std::string& folder, const std::string& name) {
  return (fs::path(folder) / name).string();
}

std::string withExtension(const std::string& name, std::string_view extension) {
  const auto slash = name.find_last_of('/');
  const std::string_view base = std::string_view(name).substr(slash == std::string::npos ? 0 : slash + 1);
  if (extension.empty() || base.empty() || base.find('.', 1) != std::string_view::npos) return name;
  std::string extended = name;
  extended += extension;
  return extended;
}

TypedPath resolveTypedPath(const std::string& folder, const std::string& typed, BrowseMode mode,
                           std::string_view extension) {
  if (typed.empty()) return {TypedPath::Kind::Invalid, {}, "Type a folder or a file name"};
  const std::string expanded = expandHome(typed);
  const bool trailingSlash = expanded.back() == '/';
  fs::path p(expanded);
  if (p.is_relative()) p = fs::path(folder) / p;
  std::string path = withoutTrailingSeparator(p.lexically_normal().string());

  std::error_code ec;
  fs::file_status status = fs::status(path, ec);
  if (mode == BrowseMode::Save && status.type() == fs::file_type::not_found && !trailingSlash) {
    const std::string extended = withExtension(path, extension);
    if (extended != path) {
      path = extended;
      status = fs::status(path, ec);
    }
  }
  switch (status.type()) {
    case fs::file_type::directory:
      return {TypedPath::Kind::Folder, path, {}};
    case fs::file_type::regular:
      if (trailingSlash) return {TypedPath::Kind::Invalid, {}, "Not a folder: " + path};
      return {TypedPath::Kind::File, path, {}};
    case fs::file_type::not_found: {
      if (mode == BrowseMode::Open || trailingSlash)
        return {TypedPath::Kind::Invalid, {}, (trailingSlash ? "No such folder: " : "No such file or folder: ") + path};
      const std::string parent = parentFolder(path);
      std::error_code parentError;
      if (!fs::is_directory(parent, parentError)) return {TypedPath::Kind::Invalid, {}, "No such folder: " + parent};
      return {TypedPath::Kind::File, path, {}};
    }
    case fs::file_type::none:  // The status itself failed (a folder on the way that cannot be searched).
      return {TypedPath::Kind::Invalid, {}, cannotOpen(path, ec)};
    default:
      return {TypedPath::Kind::Invalid, {}, "Not a regular file: " + path};
  }
}

void FileBrowserModel::start(BrowseMode mode, const std::string& where, std::vector<FileFilter> filters) {
  mode_ = mode;
  filters_ = filters.empty() ? std::vector<FileFilter>{allFiles()} : std::move(filters);
  filter_ = 0;
  showHidden_ = false;
  folder_.clear();
  all_.clear();
  visible_.clear();
  visibleFolders_ = 0;
  selected_.reset();
  message_.clear();

  std::string folder = absoluteFolder(where);
  std::error_code ec;
  const fs::file_status status = fs::status(folder, ec);
  if (status.type() != fs::file_type::directory && status.type() != fs::file_type::not_found &&
      status.type() != fs::file_type::none)
    folder = parentFolder(folder);  // A file's path: its folder.
  std::string firstError;
  for (std::string tried = folder;;) {
    if (goTo(tried)) break;
    if (firstError.empty()) firstError = message_;
    const std::string parent = parentFolder(tried);
    if (parent == tried) {
      folder_ = folder;
      break;
    }
    tried = parent;
  }
  message_ = firstError;
}

bool FileBrowserModel::goTo(const std::string& folder) {
  const std::string target =
      fs::path(folder).is_relative() ? absoluteFolder(childPath(folder_, folder)) : absoluteFolder(folder);
  auto listing = readFolder(target);
  if (!listing) {
    message_ = listing.error().message;
    return false;
  }
  folder_ = target;
  all_ = std::move(*listing);
  message_.clear();
  rebuild(std::nullopt);
  return true;
}

bool FileBrowserModel::up() {
  const std::string from = folder_;
  const std::string parent = parentFolder(folder_);
  if (parent == folder_ || !goTo(parent)) return false;
  const std::string name = fs::path(from).filename().string();
  for (std::size_t i = 0; i < visible_.size(); ++i) {
    if (visible_[i].folder && visible_[i].name == name) selected_ = i;
  }
  return true;
}

bool FileBrowserModel::refresh() {
  const std::optional<std::string> keep =
      selected_ ? std::optional<std::string>(visible_[*selected_].name) : std::nullopt;
  auto listing = readFolder(folder_);
  if (!listing) {
    message_ = listing.error().message;
    return false;
  }
  all_ = std::move(*listing);
  message_.clear();
  rebuild(keep);
  return true;
}

std::optional<std::string> FileBrowserModel::activate(std::size_t index) {
  if (index >= visible_.size()) return std::nullopt;
  const FolderEntry entry = visible_[index];
  const std::string path = childPath(folder_, entry.name);
  if (entry.folder) {
    goTo(path);
    return std::nullopt;
  }
  return path;
}

std::optional<std::string> FileBrowserModel::enterTyped(const std::string& typed, std::string_view extension) {
  const TypedPath resolved = resolveTypedPath(folder_, typed, mode_, extension);
  switch (resolved.kind) {
    case TypedPath::Kind::Folder:
      goTo(resolved.path);
      return std::nullopt;
    case TypedPath::Kind::File:
      return resolved.path;
    case TypedPath::Kind::Invalid:
      break;
  }
  message_ = resolved.message;
  return std::nullopt;
}

void FileBrowserModel::setFilter(std::size_t index) {
  if (index >= filters_.size() || index == filter_) return;
  const std::optional<std::string> keep =
      selected_ ? std::optional<std::string>(visible_[*selected_].name) : std::nullopt;
  filter_ = index;
  rebuild(keep);
}

void FileBrowserModel::setShowHidden(bool show) {
  if (show == showHidden_) return;
  const std::optional<std::string> keep =
      selected_ ? std::optional<std::string>(visible_[*selected_].name) : std::nullopt;
  showHidden_ = show;
  rebuild(keep);
}

void FileBrowserModel::select(std::optional<std::size_t> index) {
  selected_ = index && *index < visible_.size() ? index : std::nullopt;
}

void FileBrowserModel::moveSelection(long delta) {
  if (visible_.empty() || delta == 0) return;
  const long last = static_cast<long>(visible_.size()) - 1;
  long at = 0;
  if (selected_) {
    at = std::clamp(static_cast<long>(*selected_) + delta, 0L, last);
  } else {
    at = delta > 0 ? std::min(delta - 1, last) : std::max(last + delta + 1, 0L);
  }
  selected_ = static_cast<std::size_t>(at);
}

void FileBrowserModel::rebuild(const std::optional<std::string>& keepSelected) {
  static const FileFilter kEverything = allFiles();
  visible_ = visibleEntries(all_, filter_ < filters_.size() ? filters_[filter_] : kEverything, showHidden_);
  visibleFolders_ = static_cast<std::size_t>(
      std::count_if(visible_.begin(), visible_.end(), [](const FolderEntry& e) { return e.folder; }));
  selected_.reset();
  if (!keepSelected) return;
  for (std::size_t i = 0; i < visible_.size(); ++i) {
    if (visible_[i].name == *keepSelected) selected_ = i;
  }
}

}  // namespace continuum::app
