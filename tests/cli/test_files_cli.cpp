// Hostile files through the real executable: bounded reads (/dev/zero, a file past the input limit,
// --max-input), and writes that go through symlinks, keep a file's permission bits, refuse what is not a
// regular file, and survive a file-size limit (SIGXFSZ ignored: exit 1, no temporary left); pictures and
// geometry beyond an address-space limit are refused with a message. Every write of
// these tests goes into a fresh temporary folder: the device node is one made there.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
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
const std::string kParabola = std::string(CONTINUUM_TEST_DATA_DIR) + "/image/parabola.json";

class FilesCliTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.file(name); }

  static std::string bytes(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  static void expectOneLine(const ProcessResult& r, const std::string& prefix) {
    EXPECT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_LT(r.err.size(), 300u) << "one short line";
    EXPECT_EQ(r.out, "");
  }

  continuum::test::TempDir dir_;
};

TEST_F(FilesCliTest, EndlessAndHugeInputsAreRefusedQuickly) {
  for (const std::string verb : {"check", "fit", "render"}) {
    // The default limit once; the other verbs with a smaller one, which takes less time to reach.
    std::vector<std::string> args{verb, "/dev/zero"};
    if (verb != "check") args.insert(args.end(), {"--max-input", "64K"});
    if (verb == "render") args.insert(args.end(), {"-o", path("out.png")});
    const auto start = std::chrono::steady_clock::now();
    const ProcessResult r = runProcess(kExe, args, "", "", 20.0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exitCode, 2) << verb;
    expectOneLine(r, verb + ": cannot read /dev/zero: larger than the " +
                         std::string(verb == "check" ? "67108864" : "65536") + " bytes an input may have");
    EXPECT_LT(seconds, 10.0) << verb;
  }
  // A regular file one byte past the limit, sparse so the test writes nothing: refused from its size.
  const std::string huge = path("huge.json");
  { std::ofstream(huge) << "[1"; }
  fs::resize_file(huge, (std::size_t{64} << 20) + 1);
  ProcessResult r = runProcess(kExe, {"check", huge});
  EXPECT_EQ(r.exitCode, 2);
  expectOneLine(r, "check: cannot read " + huge + ": larger than the 67108864 bytes");
  // The same file through stdin, which has no size to look at.
  r = runProcess(kExe, {"check", "-", "--max-input", "1M"}, std::string((std::size_t{1} << 20) + 1, ' '));
  EXPECT_EQ(r.exitCode, 2);
  expectOneLine(r, "check: cannot read standard input: larger than the 1048576 bytes");
  // --max-input raises the limit: the file is then read (and refused as JSON, quoted briefly).
  r = runProcess(kExe, {"check", huge, "--max-input", "65M"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.err.find("larger than"), std::string::npos) << r.err;
  r = runProcess(kExe, {"check", kParabola, "--max-input=12"});
  EXPECT_EQ(r.exitCode, 2);
  expectOneLine(r, "check: cannot read " + kParabola + ": larger than the 12 bytes");
  for (const std::string bad : {"0", "-5", "12Q", "1.5M", "", "99999999999999999999"}) {
    r = runProcess(kExe, {"fit", kParabola, "--max-input", bad});
    EXPECT_EQ(r.exitCode, 2) << bad;
    expectOneLine(r, "fit: --max-input wants a size in bytes");
  }
}

TEST_F(FilesCliTest, AnEmptyPathIsAnErrorNotStdin) {
  const ProcessResult r =
      runProcess(kExe, {"check", ""}, "{\"degree\": 1, \"knots\": [0, 1], \"control_points\": [[0, 0], [1, 0]]}");
  EXPECT_EQ(r.exitCode, 2);
  expectOneLine(r, "check: cannot read a file with an empty name");
}

TEST_F(FilesCliTest, WritesGoThroughSymlinksAndKeepPermissions) {
  const std::string target = path("real.png");
  { std::ofstream(target) << "old"; }
  fs::permissions(target, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  fs::create_symlink("real.png", path("link.png"));         // relative, as `ln -s` usually makes them
  fs::create_symlink(path("link.png"), path("link2.png"));  // a chain, absolute
  ProcessResult r = runProcess(kExe, {"render", kParabola, "-o", path("link2.png"), "--size", "50x40"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(path("link.png")));
  EXPECT_TRUE(fs::is_symlink(path("link2.png")));
  EXPECT_EQ(bytes(target).substr(1, 3), "PNG");
  EXPECT_EQ(fs::status(target).permissions() & fs::perms::all,
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  // A dangling link: the file it names is made.
  fs::create_symlink("made.png", path("dangling.png"));
  r = runProcess(kExe, {"render", kParabola, "-o", path("dangling.png"), "--size", "50x40"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(path("dangling.png")));
  EXPECT_EQ(bytes(path("made.png")).substr(1, 3), "PNG");
  // A loop of links is refused.
  fs::create_symlink("loop-b", path("loop-a"));
  fs::create_symlink("loop-a", path("loop-b"));
  r = runProcess(kExe, {"render", kParabola, "-o", path("loop-a"), "--size", "50x40"});
  EXPECT_EQ(r.exitCode, 1);
  expectOneLine(r, "render: cannot save " + path("loop-a") + ": ");
  EXPECT_EQ(dir_.entries(), (std::vector<std::string>{"dangling.png", "link.png", "link2.png", "loop-a", "loop-b",
                                                      "made.png", "real.png"}));
}

TEST_F(FilesCliTest, WhatIsNotARegularFileIsNeverReplaced) {
  ASSERT_EQ(mkfifo(path("fifo").c_str(), 0600), 0);
  fs::create_directory(path("folder"));
  std::vector<std::pair<std::string, std::string>> targets = {{"fifo", "a FIFO"}, {"folder", "a directory"}};
  // A character device of our own, the null device's numbers (needs root; the suite runs as root).
  if (mknod(path("device").c_str(), S_IFCHR | 0600, makedev(1, 3)) == 0) targets.push_back({"device", "a device"});
  fs::create_symlink("fifo", path("to-fifo"));
  targets.push_back({"to-fifo", "a FIFO"});
  for (const auto& [name, kind] : targets) {
    const ProcessResult r = runProcess(kExe, {"render", kParabola, "-o", path(name), "--size", "50x40"});
    EXPECT_EQ(r.exitCode, 1) << name;
    expectOneLine(r, "render: cannot save " + path(name) + ": " + kind + " is there, not a regular file");
  }
  EXPECT_TRUE(fs::is_fifo(path("fifo")));
  EXPECT_TRUE(fs::is_directory(path("folder")));
  EXPECT_TRUE(fs::is_empty(path("folder")));
  if (fs::exists(path("device"))) {
    EXPECT_TRUE(fs::is_character_file(path("device")));
  }
  EXPECT_TRUE(fs::is_symlink(path("to-fifo")));
}

TEST_F(FilesCliTest, DashWritesThePictureToStdout) {
  ProcessResult r = runProcess(kExe, {"render", kParabola, "-o", path("file.png"), "--size", "90x70"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = runProcess(kExe, {"render", kParabola, "-o", "-", "--size", "90x70"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, bytes(path("file.png")));
  EXPECT_EQ(dir_.entries(), std::vector<std::string>{"file.png"}) << "no file named '-'";
  r = runProcess(kExe, {"render", kParabola, "-o", "-", kParabola, "-o", "-"});
  EXPECT_EQ(r.exitCode, 2);
  expectOneLine(r, "render: only one job can write its picture to stdout");
}

TEST_F(FilesCliTest, AnUnusableShaderCacheFolderIsNoWarning) {
  // Mesa warns on stderr when it cannot make its cache folder; here the cache "folder" is a regular file.
  const std::string notAFolder = path("cache-is-a-file");
  { std::ofstream(notAFolder) << "x"; }
  const ProcessResult r = runProcess(
      "/usr/bin/env", {"-u", "MESA_SHADER_CACHE_DIR", "-u", "MESA_SHADER_CACHE_DISABLE", "XDG_CACHE_HOME=" + notAFolder,
                       kExe, "render", kParabola, "-o", path("out.png"), "--size", "40x30"});
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(bytes(path("out.png")).substr(1, 3), "PNG");
}

TEST_F(FilesCliTest, APictureBeyondTheMemoryThereIsIsRefusedNotASignal) {
  // Under a 2 GB address-space limit a 16384x16384 picture (1 GiB per RGBA buffer) used to kill the process
  // inside Mesa (SIGSEGV). Now it is refused by its size, and the job beside it is still drawn.
  const std::string list = path("jobs.txt");
  {
    std::ofstream(list) << kParabola << "\t" << path("huge.png") << "\t--size 16384x16384\n"
                        << kParabola << "\t" << path("small.png") << "\n";
  }
  const ProcessResult r = runProcess(
      "/usr/bin/prlimit", {"--as=2147483648", kExe, "render", "--jobs", list, "--size", "64x48"}, "", "", 60.0);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  expectOneLine(r, "render: job 1 (" + kParabola + "): picture too large: 16384x16384 needs about 3.2 GB, and ");
  EXPECT_FALSE(fs::exists(path("huge.png")));
  EXPECT_EQ(bytes(path("small.png")).substr(1, 3), "PNG");
}

TEST_F(FilesCliTest, AFileSizeLimitIsAWriteErrorAndLeavesNothingBehind) {
  const std::string out = path("picture.png");
  { std::ofstream(out) << "the old picture"; }
  // prlimit (util-linux) runs the program under RLIMIT_FSIZE of 1000 bytes; the PNG is larger.
  const ProcessResult r = runProcess("/usr/bin/prlimit", {"--fsize=1000", kExe, "render", kParabola, "-o", out});
  EXPECT_EQ(r.exitCode, 1) << "not 128 + SIGXFSZ (153): " << r.err;
  expectOneLine(r, "render: cannot save " + out + ": write failed: File too large");
  EXPECT_EQ(bytes(out), "the old picture");
  EXPECT_EQ(dir_.entries(), std::vector<std::string>{"picture.png"}) << "no temporary file left";
}

TEST_F(FilesCliTest, GeometryBeyondTheMemoryThereIsIsRefusedNotASignal) {
  // A zigzag of 20,000 points across the picture: its curve and comb are 1.7 million vertices (about 0.15 GB
  // to draw) that no merging can make smaller (each tooth lies pixels away from the one before), under an
  // address-space limit that leaves less than that once Mesa has started. It used to die inside Mesa
  // (SIGSEGV) or of an uncaught std::bad_alloc; now it is refused with a message: the geometry by its size,
  // or whatever allocation fails first as out of memory. LP_NUM_THREADS pins Mesa's threads (each one
  // reserves address space) to what the limit was chosen for.
  const std::string input = path("zigzag.json");
  {
    std::ofstream out(input);
    out << "{\"points\": [";
    for (int i = 0; i < 20000; ++i) out << (i ? "," : "") << "[" << i * 1e-5 << "," << i % 2 << "]";
    out << "]}";
  }
  const std::string png = path("zigzag.png");
  const ProcessResult r = runProcess("/usr/bin/env",
                                     {"LP_NUM_THREADS=2", "/usr/bin/prlimit", "--as=" + std::to_string(768u << 20),
                                      kExe, "render", input, "-o", png, "--size", "800x600", "--comb"},
                                     "", "", 60.0);
  EXPECT_EQ(r.exitCode, 1) << "not a signal (128 + N): " << r.err;
  EXPECT_TRUE(r.err.rfind("render: picture too large: its geometry (", 0) == 0 ||
              r.err.rfind("render: out of memory", 0) == 0)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(png));
}

}  // namespace
