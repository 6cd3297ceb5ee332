// "Skip loudly, fail under CI=true": the one rule for a test that cannot run on this machine (no offscreen GL
// context, no display). ctest reports exit code 77 as skipped (the tests' SKIP_RETURN_CODE); CI sets CI=true,
// and there a skip would hide a test that never ran, so it is a failure instead. The scripts follow the same
// rule through tests/scripts/skip_or_fail.sh.
#pragma once

#include <gtest/gtest.h>

#include <string_view>

namespace continuum::test {

/// The exit code ctest reports as "skipped".
inline constexpr int kSkipExitCode = 77;

/// True when the environment has CI=true: then nothing may be skipped.
bool strictCi();

/// For main(): prints "SKIPPED: WHO: REASON (set CI=true to make this a failure)", or under CI=true
/// "FAILED: WHO: REASON (CI=true: ...)", on stderr and returns the exit code, 77 or 1.
int skipOrFail(std::string_view who, std::string_view reason);

}  // namespace continuum::test

/// For one test: GTEST_SKIP() with REASON (a string expression), or FAIL() with it under CI=true; either way
/// the test returns here.
#define CONTINUUM_SKIP_OR_FAIL(reason)                                     \
  do {                                                                     \
    if (::continuum::test::strictCi())                                     \
      FAIL() << (reason) << " (CI=true: a test that cannot run fails)";    \
    else                                                                   \
      GTEST_SKIP() << (reason) << " (set CI=true to make this a failure)"; \
  } while (false)
