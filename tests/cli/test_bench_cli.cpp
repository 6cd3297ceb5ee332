// `continuum bench fit` keeps FORMAT.md's promise of at least 0.5 s of repetitions even when one solve takes
// nanoseconds (it used to stop after 10^5 repetitions, 0.02 s of a 3-point input), and still prints its line;
// `continuum bench edit` prints its line and its stage lines as docs/cli.md says, and refuses bad arguments
// with exit 2.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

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

/// A fit input of n points along a wave.
std::string waveInput(int n) {
  std::string json = R"({"points": [)";
  for (int i = 0; i < n; ++i) {
    json += i > 0 ? ",[" : "[";
    json += std::to_string(0.5 * i);
    json += ",";
    json += std::to_string(std::sin(0.7 * i));
    json += "]";
  }
  json += "]}";
  return json;
}

TEST(BenchCli, EditPrintsItsLineThenTheStages) {
  const auto r =
      continuum::test::runProcess(CONTINUUM_EXE, {"bench", "edit", "-", "--comb", "--size", "400x300"}, waveInput(40));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string number = R"([0-9]\.[0-9]{6}e[-+][0-9]{2})";
  std::string pattern = "edit n=40";
  for (const char* key : {" median_s=", " naive_s="}) pattern += key, pattern += number;
  pattern += "\nstages";
  for (const char* key : {" model_s=", " scene_s=", " naive_solve_s=", " naive_scene_s="})
    pattern += key, pattern += number;
  pattern += " visible_segments=[0-9]+\nscene";
  for (const char* key : {" data_s=", " emit_s=", " assemble_s="}) pattern += key, pattern += number;
  pattern += " emitted_segments=[0-9]+ tested_chunks=[0-9]+ assembled_segments=[0-9]+ rebuilt=0\n";
  const std::regex expected(pattern);
  EXPECT_TRUE(std::regex_match(r.out, expected)) << r.out;
  // All of the curve is in the document's view.
  EXPECT_NE(r.out.find("visible_segments=39\n"), std::string::npos) << r.out;
}

TEST(BenchCli, EditRefusesBadArgumentsWithExitTwo) {
  const std::string input = waveInput(10);
  const std::vector<std::vector<std::string>> bad = {
      {"bench", "edit"},                                      // No FILE.
      {"bench", "edit", "-", "-"},                            // Two.
      {"bench", "edit", "-", "--size", "0x100"},              // No canvas.
      {"bench", "edit", "-", "--view", "1,2,3"},              // Three numbers.
      {"bench", "edit", "-", "--frobnicate"},                 // No such option.
      {"bench", "edit", "/nonexistent/continuum-input.json"}  // No such file.
  };
  for (const auto& args : bad) {
    const auto r = continuum::test::runProcess(CONTINUUM_EXE, args, input);
    EXPECT_EQ(r.exitCode, 2) << args.back() << ": " << r.out << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // Too few knots to drag the middle one of.
  const auto r = continuum::test::runProcess(CONTINUUM_EXE, {"bench", "edit", "-"}, R"({"points": [[0, 0], [1, 1]]})");
  EXPECT_EQ(r.exitCode, 2) << r.err;
}

}  // namespace
