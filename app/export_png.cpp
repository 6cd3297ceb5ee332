#include "app/export_png.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/document_io.hpp"

extern char** environ;

namespace continuum::app {

namespace {

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// A new empty file in the temporary folder, named from `pattern` (which ends in XXXXXX plus `suffixLength`
// characters); "" when none can be made.
std::string temporaryFile(const std::string& pattern, int suffixLength) {
  std::error_code error;
  const std::filesystem::path folder = std::filesystem::temp_directory_path(error);
  std::string path = ((error ? std::filesystem::path("/tmp") : folder) / pattern).string();
  const int fd = mkstemps(path.data(), suffixLength);
  if (fd < 0) return {};
  close(fd);
  return path;
}

// Removes the file when it goes out of scope.
struct Removed {
  std::string path;
  ~Removed() {
    if (!path.empty()) std::remove(path.c_str());
  }
};

}  // namespace

std::vector<std::string> exportArguments(const ExportRequest& request, const std::string& input,
                                         const std::string& out) {
  const core::WorldRect& v = request.document.view;
  std::vector<std::string> args = {"render",
                                   input,
                                   "-o",
                                   out,
                                   "--editor-style",
                                   "--size",
                                   std::to_string(request.size.width) + "x" + std::to_string(request.size.height),
                                   "--view",
                                   number(v.x0) + "," + number(v.y0) + "," + number(v.x1) + "," + number(v.y1),
                                   "--ui-scale",
                                   number(request.uiScale)};
  if (!request.grid) args.push_back("--no-grid");
  return args;
}

core::Status exportPng(const ExportRequest& request, const std::string& out) {
  if (request.size.width < 1 || request.size.height < 1) return core::Error{"the canvas has no area"};
  Removed input{temporaryFile("continuum-export-XXXXXX.continuum.json", 15)};
  Removed log{temporaryFile("continuum-export-XXXXXX.log", 4)};
  if (input.path.empty() || log.path.empty())
    return core::Error{std::string("no temporary file can be made: ") + std::strerror(errno)};
  if (auto saved = core::saveDocument(request.document, input.path); !saved) return saved.error();

  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return core::Error{"this program's own path cannot be read (/proc/self/exe)"};
  self[n] = '\0';

  std::vector<std::string> args = exportArguments(request, input.path, out);
  args.insert(args.begin(), self);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, log.path.c_str(), O_WRONLY | O_TRUNC, 0600);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, self, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return core::Error{std::string("the render verb could not start: ") + std::strerror(spawned)};
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return core::Ok{};
  std::ifstream in(log.path);
  std::string line;
  std::getline(in, line);
  if (line.rfind("render: ", 0) == 0) line.erase(0, 8);
  if (line.empty()) line = WIFSIGNALED(status) ? "the render verb was killed" : "the render verb failed";
  return core::Error{line};
}

}  // namespace continuum::app
