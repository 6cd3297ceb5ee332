// One number grammar for every numeric option (JSON's), and option errors that stay one short line whatever
// the value holds, through the real executable.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "run_process.hpp"

namespace {

using continuum::test::ProcessResult;
using continuum::test::runProcess;

const std::string kExe = CONTINUUM_EXE;
const std::string kSpline = std::string(CONTINUUM_TEST_DATA_DIR) + "/check/cp_2d_open.json";

ProcessResult check(const std::string& tol) {
  return runProcess(kExe, {"check", kSpline, "--tol", tol});
}

TEST(OptionNumbers, JsonNumbersAreAcceptedAndNothingElse) {
  // 1e-310 underflows to a subnormal double: still a positive finite number, so accepted.
  for (const std::string good : {"1e-8", "0.001", ".5", "3.", "2E-3", "1e+2", "7", "1e-310"}) {
    const ProcessResult r = check(good);
    EXPECT_EQ(r.exitCode, 0) << "'" << good << "': " << r.err;
  }
  for (const std::string bad :
       {" 1e-8", "1e-8 ", "+1e-8", "0x1p-3", "0X10", "inf", "nan", "1e", ".", "-", "1e999", "1,5", "1e-8\n", ""}) {
    const ProcessResult r = check(bad);
    EXPECT_EQ(r.exitCode, 2) << "'" << bad << "'";
    EXPECT_EQ(r.err.rfind("check: --tol needs a positive finite number", 0), 0u) << r.err;
  }
  // --view takes the same numbers as --tol; before, it also took hexadecimal and leading spaces.
  for (const std::string bad : {"0x1,0,2,1", " 0,0,1,1", "0,0,1, 1", "+0,0,1,1"}) {
    const ProcessResult r = runProcess(kExe, {"render", kSpline, "-o", "unused.png", "--view", bad});
    EXPECT_EQ(r.exitCode, 2) << bad;
    EXPECT_EQ(r.err.rfind("render: --view wants four finite numbers", 0), 0u) << r.err;
  }
}

TEST(OptionNumbers, MessagesAreOneShortLine) {
  const std::string longValue = std::string(100000, '9') + "x";
  const std::vector<std::vector<std::string>> cases = {
      {"check", kSpline, "--tol", "1\n2"},
      {"check", kSpline, "--tol", longValue},
      {"render", kSpline, "-o", "unused.png", "--size", "12x\n13"},
      {"render", kSpline, "-o", "unused.png", "--view", longValue},
      {"fit", std::string(CONTINUUM_TEST_DATA_DIR) + "/fit/pts_2d.json", "--param", "chordal\nsecond line"},
      {"fit", "--" + longValue},
      {"--size", "3x\n4"},
      {"check", "no\nsuch.json"},                             // a path is shown on one line too
      {"check", "/tmp/" + std::string(3000, 'p') + ".json"},  // and briefly
      {"render", kSpline, "-o", "/tmp/no\nsuch-folder/" + std::string(3000, 'q') + ".png"},
  };
  for (const auto& args : cases) {
    const ProcessResult r = runProcess(kExe, args);
    // An unwritable output is an environment failure (1); the rest are usage or input errors (2).
    EXPECT_EQ(r.exitCode, args.back().ends_with(".png") && args[2] == "-o" ? 1 : 2) << args[0];
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_LT(r.err.size(), 300u) << r.err.substr(0, 300);
    EXPECT_EQ(r.out, "");
  }
}

}  // namespace
