// `continuum render` with many pictures in one process (FORMAT.md "Many pictures in one process"), through the
// real executable: every picture of a many-job run is byte for byte the file a separate `render` of that job
// writes (the encoder is deterministic, so equal bytes mean equal pixels); a job's own options override the
// shared ones; a failed job writes nothing, is reported with its number and the others still run; the exit
// code says whether any job had an input (2) or only an environment (1) failure. Needs an offscreen GL
// context (OSMesa), as every render does.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "run_process.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using continuum::test::ProcessResult;
using continuum::test::runProcess;

const std::string kExe = CONTINUUM_EXE;
const std::string kData = CONTINUUM_TEST_DATA_DIR;

std::string data(const std::string& name) {
  return kData + "/" + name;
}

/// A fresh folder under the system's temporary folder, removed at the end of the test.
class RenderJobsTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.file(name); }

  ProcessResult render(const std::vector<std::string>& args, const std::string& input = "") const {
    std::vector<std::string> all{"render"};
    all.insert(all.end(), args.begin(), args.end());
    return runProcess(kExe, all, input);
  }

  /// The file's bytes; empty when it does not exist.
  static std::string bytes(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  /// Width and height from a PNG's IHDR chunk, read by hand (bytes 16-23, big-endian).
  static std::pair<std::uint32_t, std::uint32_t> pngSize(const std::string& png) {
    auto word = [&](std::size_t at) {
      std::uint32_t v = 0;
      for (std::size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(png[at + i]);
      return v;
    };
    if (png.size() < 24 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0 || png.compare(12, 4, "IHDR") != 0)
      return {0, 0};
    return {word(16), word(20)};
  }

  /// The picture a separate `render` of one job writes.
  std::string alone(const std::string& input, std::vector<std::string> options, const std::string& name) const {
    const std::string out = path(name);
    std::vector<std::string> args{input, "-o", out};
    args.insert(args.end(), options.begin(), options.end());
    const ProcessResult r = render(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return bytes(out);
  }

  void writeText(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }

  continuum::test::TempDir dir_;
};

TEST_F(RenderJobsTest, CommandLinePairsGiveWhatSeparateRendersGive) {
  const std::vector<std::string> shared{"--size", "300x200", "--knots"};
  const std::string a = alone(data("image/parabola.json"), shared, "a-alone.png");
  const std::string b = alone(data("app/two-curves.continuum.json"), shared, "b-alone.png");
  ASSERT_EQ(pngSize(a), std::make_pair(300u, 200u));
  ASSERT_NE(a, b);  // Two different pictures: equality below is not that of two blank ones.

  const ProcessResult r =
      render({data("image/parabola.json"), "-o", path("a.png"), data("app/two-curves.continuum.json"), "--output",
              path("b.png"), "--size", "300x200", "--knots"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(bytes(path("a.png")), a);
  EXPECT_EQ(bytes(path("b.png")), b);
}

TEST_F(RenderJobsTest, JobListOptionsOverrideTheSharedOnesPerJob) {
  // Job 2 has a size and a layer of its own; jobs 1 and 3 take the shared ones. Pictures of different sizes
  // go through one context, so job 3 comes after a resize and must still equal its separate render.
  const std::string input = data("app/two-curves.continuum.json");
  writeText("jobs.txt", input + "\t" + path("1.png") + "\n" +                               //
                            "\n" +                                                          // blank: skipped
                            input + "\t" + path("2.png") + "\t--size 160x90  --comb\r\n" +  // CRLF tolerated
                            data("image/parabola.json") + "\t" + path("3.png") + "\n");
  const ProcessResult r = render({"--jobs", path("jobs.txt"), "--size", "240x180", "--polygon"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");

  const std::string one = alone(input, {"--size", "240x180", "--polygon"}, "1-alone.png");
  const std::string two = alone(input, {"--size", "160x90", "--polygon", "--comb"}, "2-alone.png");
  const std::string three = alone(data("image/parabola.json"), {"--size", "240x180", "--polygon"}, "3-alone.png");
  EXPECT_EQ(pngSize(bytes(path("1.png"))), std::make_pair(240u, 180u));
  EXPECT_EQ(pngSize(bytes(path("2.png"))), std::make_pair(160u, 90u));
  EXPECT_EQ(bytes(path("1.png")), one);
  EXPECT_EQ(bytes(path("2.png")), two);
  EXPECT_EQ(bytes(path("3.png")), three);
}

TEST_F(RenderJobsTest, FailedJobsWriteNothingAndTheOthersStillRun) {
  const std::string good = data("image/parabola.json");
  const std::string missing = path("no-such-input.json");
  const std::string unwritable = path("no-such-folder/3.png");
  writeText("jobs.txt", good + "\t" + path("1.png") + "\n" + missing + "\t" + path("2.png") + "\n" + good + "\t" +
                            unwritable + "\n" + good + "\t" + path("4.png") + "\t--size 0x10\n" + good + "\t" +
                            path("5.png") + "\n");
  const ProcessResult r = render({"--jobs", path("jobs.txt"), "--size", "120x80"});
  EXPECT_EQ(r.exitCode, 2) << "an input error (job 2) outweighs an unwritable output (job 3)";
  EXPECT_EQ(r.out, "");
  // One line per failed job, in job order, each naming the job's number and input.
  std::istringstream lines(r.err);
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  EXPECT_EQ(line.rfind("render: job 2 (" + missing + "): cannot read", 0), 0u) << line;
  ASSERT_TRUE(std::getline(lines, line));
  EXPECT_EQ(line.rfind("render: job 3 (" + good + "): cannot save " + unwritable, 0), 0u) << line;
  ASSERT_TRUE(std::getline(lines, line));
  EXPECT_EQ(line.rfind("render: job 4 (" + good + "): --size", 0), 0u) << line;
  EXPECT_FALSE(std::getline(lines, line)) << line;

  const std::string alonePicture = alone(good, {"--size", "120x80"}, "alone.png");
  EXPECT_EQ(bytes(path("1.png")), alonePicture);
  EXPECT_EQ(bytes(path("5.png")), alonePicture);
  EXPECT_FALSE(fs::exists(path("2.png")));
  EXPECT_FALSE(fs::exists(path("4.png")));
  EXPECT_FALSE(fs::exists(path("no-such-folder")));
}

TEST_F(RenderJobsTest, OnlyEnvironmentFailuresExitOne) {
  const std::string good = data("image/parabola.json");
  const ProcessResult r = render({good, "-o", path("1.png"), good, "-o", path("missing/2.png"), "--size", "64x64"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(r.err.rfind("render: job 2 (" + good + "): cannot save", 0), 0u) << r.err;
  EXPECT_EQ(pngSize(bytes(path("1.png"))), std::make_pair(64u, 64u));
}

TEST_F(RenderJobsTest, OneJobReadsStdin) {
  const std::string text = bytes(data("image/parabola.json"));
  const std::string expected = alone(data("image/parabola.json"), {"--size", "100x100"}, "alone.png");
  ProcessResult r = render({"-o", path("stdin.png"), "--size", "100x100"}, text);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(bytes(path("stdin.png")), expected);

  writeText("jobs.txt", "-\t" + path("a.png") + "\n" + data("image/parabola.json") + "\t" + path("b.png") + "\n");
  r = render({"--jobs", path("jobs.txt"), "--size", "100x100"}, text);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(bytes(path("a.png")), expected);
  EXPECT_EQ(bytes(path("b.png")), expected);

  // The list itself from stdin.
  r = render({"--jobs", "-", "--size", "100x100"}, data("image/parabola.json") + "\t" + path("c.png") + "\n");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(bytes(path("c.png")), expected);
}

/// A quadratic spline in check's form with its control points scaled by `scale`.
std::string scaledParabola(double scale) {
  std::ostringstream text;
  text.precision(17);
  text << R"({"degree": 2, "knots": [0, 1], "control_points": [[)" << -scale << ", " << scale << "], [0, " << -scale
       << "], [" << scale << ", " << scale << "]]}";
  return text.str();
}

TEST_F(RenderJobsTest, TheDefaultViewFitsEveryExtentOrSaysWhy) {
  // Scaling the input by a power of two scales every step of the default view and of drawing exactly, so
  // each picture must be the one of the unit-sized curve: nothing clamped to a blank or a dot.
  for (const double scale : {std::ldexp(1.0, 49), std::ldexp(1.0, 30), std::ldexp(1.0, -27), std::ldexp(1.0, -30)}) {
    writeText("scaled.json", scaledParabola(scale));
    writeText("unit.json", scaledParabola(1.0));
    const ProcessResult r = render({path("scaled.json"), "-o", path("scaled.png"), path("unit.json"), "-o",
                                    path("unit.png"), "--size", "160x120", "--knots"});
    ASSERT_EQ(r.exitCode, 0) << scale << ": " << r.err;
    EXPECT_EQ(bytes(path("scaled.png")), bytes(path("unit.png"))) << "scale " << scale;
  }
  // Narrower than the renderer's finest scale: refused with the reason, not drawn as a dot.
  writeText("narrow.json", R"({"degree": 1, "knots": [0, 1], "control_points": [[1, 1], [1.0000000000001, 1]]})");
  const ProcessResult r = render({path("narrow.json"), "-o", path("narrow.png"), "--size", "160x120"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.rfind("render: the drawing's extent needs ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("the renderer supports 1e-16 to 1e+12 (give --view)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("narrow.png")));
}

TEST_F(RenderJobsTest, UsageErrorsRenderNothing) {
  const std::string good = data("image/parabola.json");
  writeText("bad-line.txt", good + "\t" + path("1.png") + "\n" + good + " " + path("2.png") + "\n");
  writeText("empty.txt", "\n\n");
  writeText("stdin-twice.txt", "-\t" + path("1.png") + "\n-\t" + path("2.png") + "\n");
  struct Case {
    std::vector<std::string> args;
    std::string stdinText;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{good, good, "-o", path("1.png")},
       "",
       "render: expected one -o OUT.png for each INPUT, got 2 inputs and 1 outputs"},
      {{good, "-o", path("1.png"), "-o", path("2.png")}, "", "render: expected one -o OUT.png for each INPUT"},
      {{good}, "", "render: -o OUT.png is required"},
      {{"--jobs", path("bad-line.txt")}, "", "render: --jobs line 2: expected INPUT<TAB>OUT.png[<TAB>options]"},
      {{"--jobs", path("empty.txt")}, "", "render: --jobs LIST holds no job"},
      {{"--jobs", path("stdin-twice.txt")}, "", "render: only one job can read its input from stdin"},
      {{"--jobs", "-"}, "-\t" + path("1.png") + "\n", "render: --jobs - reads the list from stdin"},
      {{"--jobs", path("empty.txt"), good}, "", "render: --jobs LIST names every input and output"},
      {{"--jobs", path("missing.txt")}, "", "render: cannot read " + path("missing.txt")},
      {{good, "-o", path("1.png"), good, "-o", path("2.png"), "--size", "9x"}, "", "render: --size"},
  };
  for (const Case& c : cases) {
    const ProcessResult r = render(c.args, c.stdinText);
    EXPECT_EQ(r.exitCode, 2) << c.message << "\n" << r.err;
    EXPECT_EQ(r.err.rfind(c.message, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(path("1.png"))) << c.message;
    EXPECT_FALSE(fs::exists(path("2.png"))) << c.message;
  }
}

}  // namespace
