// The recent-files list: where it is stored ($XDG_CONFIG_HOME, else $HOME/.config, else nowhere), its order,
// cap and one entry per file whatever the spelling, files that vanished, the store's exact text, two
// instances sharing it, and stores that are corrupt or cannot be written. XDG_CONFIG_HOME and HOME point into
// a temporary folder for each test and are restored after it.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/recent_files.hpp"
#include "scoped_env.hpp"
#include "temp_dir.hpp"

namespace continuum {
namespace {

namespace fs = std::filesystem;
using app::RecentFiles;

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class RecentFilesTest : public ::testing::Test {
 protected:
  test::TempDir dir_;
  const std::string config_ = dir_.file("config");
  // The documents' folder by its real path, so that the paths written below are those the list keeps.
  const std::string docs_ = (fs::canonical(dir_.path()) / "docs").string();
  const std::string store_ = config_ + "/continuum/recent-files.txt";
  test::ScopedEnv xdg_{"XDG_CONFIG_HOME", config_};
  test::ScopedEnv home_{"HOME", dir_.file("home")};

  void SetUp() override { fs::create_directory(docs_); }
  /// A document that exists: docs/<name>.
  std::string doc(const std::string& name) const {
    const std::string path = docs_ + "/" + name;
    write(path, "{}\n");
    return path;
  }
};

TEST_F(RecentFilesTest, WhereTheListIsStored) {
  EXPECT_EQ(RecentFiles::defaultStorePath(), store_);
  {
    const test::ScopedEnv noXdg("XDG_CONFIG_HOME", std::nullopt);
    EXPECT_EQ(RecentFiles::defaultStorePath(), dir_.file("home") + "/.config/continuum/recent-files.txt");
    const test::ScopedEnv noHome("HOME", std::nullopt);
    EXPECT_EQ(RecentFiles::defaultStorePath(), "");
  }
  {
    // The XDG rule: an empty or relative value is ignored.
    const test::ScopedEnv relative("XDG_CONFIG_HOME", std::string("relative/config"));
    EXPECT_EQ(RecentFiles::defaultStorePath(), dir_.file("home") + "/.config/continuum/recent-files.txt");
    const test::ScopedEnv empty("XDG_CONFIG_HOME", std::string());
    EXPECT_EQ(RecentFiles::defaultStorePath(), dir_.file("home") + "/.config/continuum/recent-files.txt");
  }
}

TEST_F(RecentFilesTest, MostRecentFirstAtMostTenEachOnce) {
  RecentFiles recent = RecentFiles::fromEnvironment();
  EXPECT_TRUE(recent.paths().empty());
  std::vector<std::string> added;
  for (int i = 0; i < 12; ++i) {
    std::string name = "d";
    name += std::to_string(i);
    name += ".json";
    added.push_back(doc(name));
    ASSERT_TRUE(recent.add(added.back()).ok());
  }
  // d11 ... d2: the two oldest fell off.
  std::vector<std::string> expected;
  for (int i = 11; i >= 2; --i) expected.push_back(added[static_cast<std::size_t>(i)]);
  EXPECT_EQ(recent.paths(), expected);
  // Opening d5 again moves it to the front, once.
  ASSERT_TRUE(recent.add(added[5]).ok());
  expected.erase(std::find(expected.begin(), expected.end(), added[5]));
  expected.insert(expected.begin(), added[5]);
  EXPECT_EQ(recent.paths(), expected);
  EXPECT_EQ(recent.paths().size(), RecentFiles::kMaxFiles);
}

TEST_F(RecentFilesTest, OneFileUnderManySpellings) {
  const std::string a = doc("a.json");
  fs::create_directory(docs_ + "/sub");
  fs::create_symlink(a, docs_ + "/link.json");
  fs::create_directory_symlink(docs_, dir_.file("docs-link"));  // The fixture's docs_ is real: no symlink on its way.
  RecentFiles recent(store_);
  ASSERT_TRUE(recent.add(a).ok());
  ASSERT_TRUE(recent.add(docs_ + "/./a.json").ok());
  ASSERT_TRUE(recent.add(docs_ + "/sub/../a.json").ok());
  ASSERT_TRUE(recent.add(docs_ + "//a.json").ok());
  ASSERT_TRUE(recent.add(docs_ + "/link.json").ok());
  ASSERT_TRUE(recent.add(fs::relative(a).string()).ok());  // Relative to the working directory.
  ASSERT_TRUE(recent.add(dir_.file("docs-link") + "/a.json").ok());
  // One entry, under the file's real place.
  EXPECT_EQ(recent.paths(), (std::vector<std::string>{a}));
  // ".." after a symlinked folder is the folder above the link's target, not above the link.
  fs::create_directory(docs_ + "/sub/deeper");
  fs::create_directory_symlink(docs_ + "/sub/deeper", docs_ + "/jump");
  const std::string b = doc("sub/b.json");
  ASSERT_TRUE(recent.add(docs_ + "/jump/../b.json").ok());
  EXPECT_EQ(recent.paths(), (std::vector<std::string>{b, a}));
}

TEST_F(RecentFilesTest, FilesThatVanishedStayListed) {
  const std::string a = doc("a.json"), b = doc("b.json");
  RecentFiles recent(store_);
  ASSERT_TRUE(recent.add(a).ok());
  ASSERT_TRUE(recent.add(b).ok());
  fs::remove(a);
  EXPECT_EQ(recent.paths(), (std::vector<std::string>{b, a}));
  EXPECT_TRUE(recent.exists(0));
  EXPECT_FALSE(recent.exists(1));
  EXPECT_FALSE(recent.exists(2));
  EXPECT_EQ(recent.existingPaths(), (std::vector<std::string>{b}));
  // A missing file still dedupes against its own spelling.
  ASSERT_TRUE(recent.add(docs_ + "/./a.json").ok());
  EXPECT_EQ(recent.paths(), (std::vector<std::string>{a, b}));
  // A folder is not an existing file.
  ASSERT_TRUE(recent.add(docs_).ok());
  EXPECT_FALSE(recent.exists(0));
}

TEST_F(RecentFilesTest, StoreIsOnePathALineWrittenAtomically) {
  const std::string a = doc("a.json"), b = doc("b.json");
  RecentFiles recent = RecentFiles::fromEnvironment();
  ASSERT_TRUE(recent.add(a).ok());
  ASSERT_TRUE(recent.add(b).ok());
  EXPECT_EQ(read(store_), b + "\n" + a + "\n");
  // Nothing but the store in its folder: no temporary left behind.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(config_ + "/continuum")) names.push_back(e.path().filename().string());
  EXPECT_EQ(names, (std::vector<std::string>{"recent-files.txt"}));
  ASSERT_TRUE(recent.remove(docs_ + "/./a.json").ok());
  EXPECT_EQ(read(store_), b + "\n");
  ASSERT_TRUE(recent.clear().ok());
  EXPECT_EQ(read(store_), "");
}

TEST_F(RecentFilesTest, TwoInstancesShareTheStore) {
  const std::string a = doc("a.json"), b = doc("b.json"), c = doc("c.json");
  RecentFiles first = RecentFiles::fromEnvironment();
  ASSERT_TRUE(first.add(a).ok());
  RecentFiles second = RecentFiles::fromEnvironment();
  EXPECT_EQ(second.paths(), (std::vector<std::string>{a}));
  ASSERT_TRUE(second.add(b).ok());
  // The first keeps what the second added when it adds a file of its own.
  ASSERT_TRUE(first.add(c).ok());
  EXPECT_EQ(first.paths(), (std::vector<std::string>{c, b, a}));
  EXPECT_EQ(RecentFiles::fromEnvironment().paths(), (std::vector<std::string>{c, b, a}));
}

TEST_F(RecentFilesTest, CorruptOrUnreadableStoreReadsAsEmpty) {
  const std::string a = doc("a.json");
  fs::create_directories(config_ + "/continuum");
  const std::string nul("/x.json\n\0garbage\n", 17);
  for (const std::string& text : {nul, std::string("\x89PNG\r\n\x1a\n binary"), std::string("relative/path.json\n"),
                                  std::string(RecentFiles::kMaxStoreBytes + 1, '/')}) {
    write(store_, text);
    RecentFiles recent = RecentFiles::fromEnvironment();
    EXPECT_TRUE(recent.paths().empty()) << text.substr(0, 20);
    // The next change replaces the corrupt store.
    ASSERT_TRUE(recent.add(a).ok());
    EXPECT_EQ(read(store_), a + "\n");
  }
  // Blank lines and CRLF endings are read; later spellings of a file listed and lines past ten are dropped.
  std::string text = "\r\n";
  text += a;
  text += "\r\n\n";
  text += docs_;
  text += "/./a.json\n";
  for (int i = 0; i < 12; ++i) text += docs_ + "/n" + std::to_string(i) + ".json\n";
  write(store_, text);
  RecentFiles recent = RecentFiles::fromEnvironment();
  ASSERT_EQ(recent.paths().size(), RecentFiles::kMaxFiles);
  EXPECT_EQ(recent.paths()[0], a);
  EXPECT_EQ(recent.paths()[1], docs_ + "/n0.json");
  EXPECT_EQ(recent.paths()[9], docs_ + "/n8.json");
  // A folder where the store should be: empty list, and a change says it cannot be saved but still lists.
  fs::remove(store_);
  fs::create_directory(store_);
  RecentFiles blocked = RecentFiles::fromEnvironment();
  EXPECT_TRUE(blocked.paths().empty());
  const core::Status saved = blocked.add(a);
  ASSERT_FALSE(saved.ok());
  EXPECT_NE(saved.error().message.find(store_), std::string::npos) << saved.error().message;
  EXPECT_EQ(blocked.paths(), (std::vector<std::string>{a}));
}

TEST_F(RecentFilesTest, PathsWithLineBreaksAreNotListed) {
  const std::string a = doc("a.json");
  const std::string odd = doc("two\nlines.json");
  RecentFiles recent = RecentFiles::fromEnvironment();
  ASSERT_TRUE(recent.add(a).ok());
  EXPECT_FALSE(recent.add(odd).ok());
  EXPECT_FALSE(recent.add(docs_ + "/cr\r.json").ok());
  EXPECT_FALSE(recent.add("").ok());
  EXPECT_EQ(recent.paths(), (std::vector<std::string>{a}));
  EXPECT_EQ(read(store_), a + "\n");
}

TEST_F(RecentFilesTest, WithNoPlaceToStoreItIsKeptInMemory) {
  const test::ScopedEnv noXdg("XDG_CONFIG_HOME", std::nullopt);
  const test::ScopedEnv noHome("HOME", std::nullopt);
  const std::string a = doc("a.json"), b = doc("b.json");
  RecentFiles recent = RecentFiles::fromEnvironment();
  EXPECT_EQ(recent.storePath(), "");
  ASSERT_TRUE(recent.add(a).ok());
  ASSERT_TRUE(recent.add(b).ok());
  EXPECT_EQ(recent.paths(), (std::vector<std::string>{b, a}));
  EXPECT_TRUE(RecentFiles::fromEnvironment().paths().empty());
  EXPECT_FALSE(fs::exists(config_));
  EXPECT_FALSE(fs::exists(dir_.file("home")));
}

}  // namespace
}  // namespace continuum
