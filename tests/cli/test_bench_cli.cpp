// `continuum bench fit` keeps FORMAT.md's promise of at least 0.5 s of repetitions even when one solve takes
// nanoseconds (it used to stop after 10^5 repetitions, 0.02 s of a 3-point input), and still prints its line.
#include <gtest/gtest.h>

#include <chrono>
#include <regex>
#include <string>

#include "run_process.hpp"

namespace {

TEST(BenchCli, ASmallFitIsTimedForHalfASecond) {
  const auto start = std::chrono::steady_clock::now();
  const auto r =
      continuum::test::runProcess(CONTINUUM_EXE, {"bench", "fit", "-"}, R"({"points": [[0, 0], [1, 1], [2, 0]]})");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::regex_match(r.out, std::regex(R"(fit n=3 median_s=[0-9]\.[0-9]{6}e[-+][0-9]{2}\n)"))) << r.out;
  EXPECT_GE(seconds, 0.5);
}

}  // namespace
