// The image tests' main(): before any test, one tiny `continuum render` run probes for an offscreen GL
// context. Exit 1 from it means there is none (FORMAT.md: 1 = environment failure): the program then skips
// loudly (exit 77, the reason on stderr), or fails under CI=true (tests/support/skip_or_fail.hpp), so that CI
// can never pass these tests silently. Any other outcome runs the tests, which then say what is wrong.
#include <iostream>
#include <string>

#include <gtest/gtest.h>

#include "image_support.hpp"
#include "skip_or_fail.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  using namespace continuum::imagetest;
  const std::string probeInput = writeOutputFile("probe.json", R"({"points": [[0, 0], [1, 1]]})");
  const RenderRun probe = runRender("probe", probeInput, {"--size", "16x16"});
  if (probe.process.exitCode == 1)
    return continuum::test::skipOrFail("image_tests", "no offscreen GL context; the probe said: " + describe(probe));
  if (probe.process.exitCode != 0)
    std::cerr << "image tests: the GL probe did not succeed (" << describe(probe) << "); running the tests anyway\n";
  return RUN_ALL_TESTS();
}
