// The editor executable's exits that never open a window (FORMAT.md "One executable"): --help, usage errors
// before any window, and no display at all. The real binary runs as a subprocess under `env -u DISPLAY -u
// WAYLAND_DISPLAY`, so that touching GLFW would fail.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "run_process.hpp"

namespace continuum::test {
namespace {

ProcessResult runWithoutDisplay(std::vector<std::string> args) {
  args.insert(args.begin(), {"-u", "DISPLAY", "-u", "WAYLAND_DISPLAY", CONTINUUM_EXE});
  return runProcess("/usr/bin/env", args);
}

TEST(EditorExecutable, HelpPrintsTheEditorOptionsAndExitsZero) {
  const ProcessResult r = runWithoutDisplay({"--help"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("--size WxH"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--presentation"), std::string::npos);
  EXPECT_NE(r.out.find("--offscreen"), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(EditorExecutable, UnknownOptionIsAUsageError) {
  const ProcessResult r = runWithoutDisplay({"--bogus"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.rfind("continuum: unknown option --bogus", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(EditorExecutable, BadViewIsAUsageErrorBeforeAnyWindow) {
  const ProcessResult r = runWithoutDisplay({"--view", "1,1,0,0"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("x0 < x1"), std::string::npos) << r.err;
}

TEST(EditorExecutable, NoDisplayIsAnEnvironmentError) {
  // Without a display the window cannot open: exit 1 with a message, never a crash.
  const ProcessResult r = runWithoutDisplay({});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.err.rfind("continuum: ", 0), 0u) << r.err;
}

}  // namespace
}  // namespace continuum::test
