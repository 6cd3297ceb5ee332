#include "app/recent_files.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <utility>

#include "core/io/file.hpp"

namespace continuum::app {

namespace fs = std::filesystem;

namespace {

// An environment variable naming an absolute folder, or "".
std::string absoluteFolderVariable(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value != '/') return {};
  return value;
}

// What decides that two spellings are one file, and the spelling listed: the path made absolute (against the
// working directory) with the symlinks of its existing part resolved, then lexically normal. Resolving before
// removing ".." keeps "link/../x" the file it names; a purely lexical form could name another.
std::string canonicalPath(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (ec) p = path;
  const fs::path canonical = fs::weakly_canonical(p, ec);
  return (ec ? p : canonical).lexically_normal().string();
}

bool hasLineBreak(const std::string& path) {
  return path.find_first_of("\r\n") != std::string::npos;
}

// `paths` with later spellings of a file already listed dropped, cut to kMaxFiles.
std::vector<std::string> deduplicated(const std::vector<std::string>& paths) {
  std::vector<std::string> kept, keys;
  for (const std::string& p : paths) {
    if (kept.size() == RecentFiles::kMaxFiles) break;
    std::string key = canonicalPath(p);
    if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    keys.push_back(std::move(key));
    kept.push_back(p);
  }
  return kept;
}

}  // namespace

std::string RecentFiles::defaultStorePath() {
  std::string config = absoluteFolderVariable("XDG_CONFIG_HOME");
  if (config.empty()) {
    const std::string home = absoluteFolderVariable("HOME");
    if (home.empty()) return {};
    config = (fs::path(home) / ".config").string();
  }
  return (fs::path(config) / "continuum" / "recent-files.txt").string();
}

RecentFiles::RecentFiles(std::string storePath) : storePath_(std::move(storePath)) {
  std::vector<std::string> stored;
  if (readStore(stored)) paths_ = std::move(stored);
}

bool RecentFiles::readStore(std::vector<std::string>& out) const {
  if (storePath_.empty()) return false;
  std::error_code ec;
  if (!fs::is_regular_file(storePath_, ec)) return false;  // Missing, or a folder or device in its place.
  const auto text = core::readFile(storePath_, kMaxStoreBytes);
  if (!text || text->find('\0') != std::string::npos) return false;
  std::vector<std::string> paths;
  std::size_t begin = 0;
  while (begin < text->size()) {
    std::size_t end = text->find('\n', begin);
    if (end == std::string::npos) end = text->size();
    std::string line = text->substr(begin, end - begin);
    begin = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // Edited on another system.
    if (line.empty()) continue;
    if (line.front() != '/' || hasLineBreak(line)) return false;  // Not a list of ours: start afresh.
    paths.push_back(std::move(line));
  }
  out = deduplicated(paths);
  return true;
}

core::Status RecentFiles::writeStore() const {
  if (storePath_.empty()) return core::Ok{};
  std::error_code ec;
  fs::create_directories(fs::path(storePath_).parent_path(), ec);
  if (ec) {
    std::string message = "cannot save ";
    message += storePath_;
    message += ": ";
    message += ec.message();
    return core::Error{message};
  }
  std::string text;
  for (const std::string& p : paths_) {
    text += p;
    text += '\n';
  }
  return core::writeFileAtomic(storePath_, text);
}

core::Status RecentFiles::add(const std::string& path) {
  if (path.empty()) return core::Error{"an empty path is not a recent file"};
  if (hasLineBreak(path)) return core::Error{"a path holding a line break is not kept among the recent files"};
  std::vector<std::string> list;
  if (!readStore(list)) list = paths_;
  list.insert(list.begin(), canonicalPath(path));
  paths_ = deduplicated(list);
  return writeStore();
}

core::Status RecentFiles::remove(const std::string& path) {
  std::vector<std::string> list;
  if (!readStore(list)) list = paths_;
  const std::string key = canonicalPath(path);
  list.erase(std::remove_if(list.begin(), list.end(), [&](const std::string& p) { return canonicalPath(p) == key; }),
             list.end());
  paths_ = std::move(list);
  return writeStore();
}

core::Status RecentFiles::clear() {
  paths_.clear();
  return writeStore();
}

bool RecentFiles::exists(std::size_t index) const {
  if (index >= paths_.size()) return false;
  std::error_code ec;
  return fs::is_regular_file(paths_[index], ec);
}

std::vector<std::string> RecentFiles::existingPaths() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < paths_.size(); ++i) {
    if (exists(i)) out.push_back(paths_[i]);
  }
  return out;
}

}  // namespace continuum::app
