// The file browser: its model without ImGui (the listing's order, filter and hidden files, symlinks and
// what is left out, going up, typed paths, folders that cannot be read, a folder of 10^4 entries), then the
// dialog in a headless ImGui context (a font atlas built, no GL) driven through io as the window and
// `continuum replay` drive it: clicks, typed characters, Enter and Escape, at 320x240 and 3840x2160.
//
// Every expected listing below is written out by hand from the names the test creates.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/file_browser.hpp"
#include "app/file_listing.hpp"
#include "app/keys.hpp"
#include "app/ui_style.hpp"
#include "scoped_env.hpp"
#include "temp_dir.hpp"

namespace continuum {
namespace {

namespace fs = std::filesystem;
using app::BrowseMode;
using app::FileBrowser;
using app::FileBrowserModel;
using app::FileBrowserRequest;
using app::FolderEntry;
using app::TypedPath;

void touch(const fs::path& path) {
  std::ofstream out(path);
  out << "{}\n";
}

std::vector<std::string> names(const std::vector<FolderEntry>& entries) {
  std::vector<std::string> out;
  for (const FolderEntry& e : entries) out.push_back(e.folder ? e.name + "/" : e.name);
  return out;
}

std::optional<std::size_t> indexOf(const std::vector<FolderEntry>& entries, const std::string& name) {
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (entries[i].name == name) return i;
  }
  return std::nullopt;
}

// A folder with folders and files of mixed case, hidden ones, and names that sort differently by case.
struct Sample {
  test::TempDir dir;
  std::string root = dir.path().string();
  Sample() {
    for (const char* d : {"Zeta", "alpha", "beta", ".git"}) fs::create_directory(dir.path() / d);
    for (const char* f : {"b.json", "A.json", "a.json", "c.TXT", "X.JSON", "notes.json.bak", "json", ".hidden.json"})
      touch(dir.path() / f);
  }
};

// ---- Listing ----

TEST(FileListing, FoldersFirstThenFilesCaseInsensitively) {
  Sample s;
  auto all = app::readFolder(s.root);
  ASSERT_TRUE(all.ok()) << all.error().message;
  const std::vector<std::string> expected = {".git/",  "alpha/", "beta/", "Zeta/", ".hidden.json",   "A.json",
                                             "a.json", "b.json", "c.TXT", "json",  "notes.json.bak", "X.JSON"};
  EXPECT_EQ(names(*all), expected);
}

TEST(FileListing, FilterAndHiddenFiles) {
  Sample s;
  auto all = app::readFolder(s.root);
  ASSERT_TRUE(all.ok()) << all.error().message;
  const auto filters = app::openFilters();
  ASSERT_EQ(filters.size(), 2u);
  EXPECT_EQ(filters[0].label, "*.json");
  EXPECT_EQ(filters[1].label, "All files");
  // *.json, hidden off: every folder but .git, and the names ending in .json in any case.
  EXPECT_EQ(names(app::visibleEntries(*all, filters[0], false)),
            (std::vector<std::string>{"alpha/", "beta/", "Zeta/", "A.json", "a.json", "b.json", "X.JSON"}));
  EXPECT_EQ(names(app::visibleEntries(*all, filters[0], true)),
            (std::vector<std::string>{".git/", "alpha/", "beta/", "Zeta/", ".hidden.json", "A.json", "a.json", "b.json",
                                      "X.JSON"}));
  EXPECT_EQ(names(app::visibleEntries(*all, filters[1], false)),
            (std::vector<std::string>{"alpha/", "beta/", "Zeta/", "A.json", "a.json", "b.json", "c.TXT", "json",
                                      "notes.json.bak", "X.JSON"}));
  // Save's filters follow the extension's last part.
  EXPECT_EQ(app::saveFilters(".continuum.json")[0].label, "*.json");
  EXPECT_TRUE(app::saveFilters(".png")[0].passes("shot.PNG"));
  EXPECT_FALSE(app::saveFilters(".png")[0].passes("shot.png.txt"));
  EXPECT_EQ(app::saveFilters("").size(), 1u);
}

TEST(FileListing, SymlinksCountAsWhatTheyNameAndOddFilesAreLeftOut) {
  test::TempDir dir;
  fs::create_directory(dir.path() / "real");
  touch(dir.path() / "doc.json");
  fs::create_directory_symlink(dir.path() / "real", dir.path() / "link-to-folder");
  fs::create_symlink(dir.path() / "doc.json", dir.path() / "link-to-doc.json");
  fs::create_symlink(dir.path() / "nothing-here", dir.path() / "broken.json");
  ASSERT_EQ(::mkfifo((dir.path() / "pipe.json").c_str(), 0600), 0);
  auto all = app::readFolder(dir.path().string());
  ASSERT_TRUE(all.ok()) << all.error().message;
  EXPECT_EQ(names(*all), (std::vector<std::string>{"link-to-folder/", "real/", "doc.json", "link-to-doc.json"}));
}

TEST(FileListing, FoldersAndParents) {
  EXPECT_EQ(app::parentFolder("/a/b"), "/a");
  EXPECT_EQ(app::parentFolder("/a"), "/");
  EXPECT_EQ(app::parentFolder("/"), "/");
  EXPECT_EQ(app::absoluteFolder("/a/b/../c/"), "/a/c");
  EXPECT_EQ(app::absoluteFolder("/a//b/./"), "/a/b");
  EXPECT_EQ(app::absoluteFolder("/"), "/");
  EXPECT_EQ(app::absoluteFolder("x/y"), (fs::current_path() / "x/y").lexically_normal().string());
  EXPECT_EQ(app::childPath("/", "a"), "/a");
  EXPECT_EQ(app::childPath("/a", "b.json"), "/a/b.json");
}

TEST(FileListing, GoingUpSelectsTheFolderLeftAndStopsAtTheRoot) {
  Sample s;
  FileBrowserModel m;
  m.start(BrowseMode::Open, s.root + "/beta", app::openFilters());
  EXPECT_EQ(m.folder(), s.root + "/beta");
  EXPECT_TRUE(m.entries().empty());
  ASSERT_TRUE(m.up());
  EXPECT_EQ(m.folder(), s.root);
  ASSERT_TRUE(m.selected());
  EXPECT_EQ(m.entries()[*m.selected()].name, "beta");

  FileBrowserModel root;
  root.start(BrowseMode::Open, "/", app::openFilters());
  EXPECT_EQ(root.folder(), "/");
  EXPECT_FALSE(root.up());
  EXPECT_EQ(root.folder(), "/");
  EXPECT_EQ(root.message(), "");
}

TEST(FileListing, StartsInAFilesFolderOrTheNearestReadableAncestor) {
  Sample s;
  FileBrowserModel m;
  m.start(BrowseMode::Save, s.root + "/b.json", {});
  EXPECT_EQ(m.folder(), s.root);
  EXPECT_EQ(m.message(), "");
  m.start(BrowseMode::Open, s.root + "/gone/deeper", {});
  EXPECT_EQ(m.folder(), s.root);
  EXPECT_EQ(m.message(), "Cannot open " + s.root + "/gone/deeper: No such file or directory");
}

TEST(FileListing, FilterAndHiddenKeepTheSelectedName) {
  Sample s;
  FileBrowserModel m;
  m.start(BrowseMode::Open, s.root, app::openFilters());
  m.select(indexOf(m.entries(), "b.json"));
  m.setFilter(1);
  ASSERT_TRUE(m.selected());
  EXPECT_EQ(m.entries()[*m.selected()].name, "b.json");
  m.setShowHidden(true);
  ASSERT_TRUE(m.selected());
  EXPECT_EQ(m.entries()[*m.selected()].name, "b.json");
  m.select(indexOf(m.entries(), "c.TXT"));
  m.setFilter(0);  // c.TXT is not listed any more.
  EXPECT_FALSE(m.selected());
}

TEST(FileListing, SelectionMovesAndStopsAtTheEnds) {
  Sample s;
  FileBrowserModel m;
  m.start(BrowseMode::Open, s.root, app::openFilters());  // 7 entries.
  ASSERT_EQ(m.entries().size(), 7u);
  m.moveSelection(1);
  EXPECT_EQ(m.selected(), 0u);
  m.moveSelection(-1);
  EXPECT_EQ(m.selected(), 0u);
  m.moveSelection(100);
  EXPECT_EQ(m.selected(), 6u);
  m.select(std::nullopt);
  m.moveSelection(-1);
  EXPECT_EQ(m.selected(), 6u);
}

TEST(FileListing, TypedPaths) {
  Sample s;
  const std::string& r = s.root;
  using Kind = TypedPath::Kind;
  auto open = [&](const std::string& typed) { return app::resolveTypedPath(r, typed, BrowseMode::Open); };
  auto save = [&](const std::string& typed) { return app::resolveTypedPath(r, typed, BrowseMode::Save, ".png"); };

  // A folder, absolute or relative, with or without a trailing slash, in both modes.
  for (const std::string& typed :
       {r + "/alpha", std::string("alpha"), std::string("alpha/"), std::string("./beta/../alpha")}) {
    const TypedPath t = open(typed);
    EXPECT_EQ(t.kind, Kind::Folder) << typed;
    EXPECT_EQ(t.path, r + "/alpha") << typed;
    EXPECT_EQ(save(typed).kind, Kind::Folder) << typed;
  }
  EXPECT_EQ(open("..").path, app::parentFolder(r));
  EXPECT_EQ(open("/").path, "/");
  // A file.
  EXPECT_EQ(open("a.json").kind, Kind::File);
  EXPECT_EQ(open("a.json").path, r + "/a.json");
  EXPECT_EQ(open(r + "/alpha/../b.json").path, r + "/b.json");
  EXPECT_EQ(save("b.json").kind, Kind::File);  // Exists: the dialog asks before replacing it.
  EXPECT_EQ(open("a.json/").kind, Kind::Invalid);
  EXPECT_EQ(open("a.json/").message, "Not a folder: " + r + "/a.json");
  // Missing: Open refuses; Save takes a new name in an existing folder, with the extension added.
  EXPECT_EQ(open("missing.json").kind, Kind::Invalid);
  EXPECT_EQ(open("missing.json").message, "No such file or folder: " + r + "/missing.json");
  EXPECT_EQ(save("drawing").kind, Kind::File);
  EXPECT_EQ(save("drawing").path, r + "/drawing.png");
  EXPECT_EQ(save("drawing.v2").path, r + "/drawing.v2");
  EXPECT_EQ(save("alpha/new").path, r + "/alpha/new.png");
  EXPECT_EQ(save("nowhere/new.png").kind, Kind::Invalid);
  EXPECT_EQ(save("nowhere/new.png").message, "No such folder: " + r + "/nowhere");
  EXPECT_EQ(save("a.json/new.png").message, "No such folder: " + r + "/a.json");
  EXPECT_EQ(save("newfolder/").message, "No such folder: " + r + "/newfolder");
  EXPECT_EQ(open("").kind, Kind::Invalid);
  // A FIFO is not a file to open or to save over.
  ASSERT_EQ(::mkfifo((s.dir.path() / "pipe").c_str(), 0600), 0);
  EXPECT_EQ(open("pipe").message, "Not a regular file: " + r + "/pipe");
  EXPECT_EQ(save("pipe").kind, Kind::Invalid);
  // "~" is $HOME.
  const test::ScopedEnv home("HOME", r + "/beta");
  EXPECT_EQ(open("~").path, r + "/beta");
  EXPECT_EQ(open("~/../a.json").path, r + "/a.json");
}

TEST(FileListing, ExtensionIsAddedOnlyToANameWithout) {
  EXPECT_EQ(app::withExtension("drawing", ".continuum.json"), "drawing.continuum.json");
  EXPECT_EQ(app::withExtension("drawing.json", ".continuum.json"), "drawing.json");
  EXPECT_EQ(app::withExtension(".notes", ".png"), ".notes.png");
  EXPECT_EQ(app::withExtension("/a.b/c", ".png"), "/a.b/c.png");
  EXPECT_EQ(app::withExtension("c", ""), "c");
}

// A folder that vanished after it was listed: going into it says why and keeps the listing.
TEST(FileListing, VanishedFolderKeepsTheListing) {
  Sample s;
  FileBrowserModel m;
  m.start(BrowseMode::Open, s.root, app::openFilters());
  const auto before = m.entries();
  const auto beta = indexOf(before, "beta");
  ASSERT_TRUE(beta);
  fs::remove(s.dir.path() / "beta");
  EXPECT_FALSE(m.activate(*beta));
  EXPECT_EQ(m.folder(), s.root);
  EXPECT_EQ(m.entries(), before);
  EXPECT_EQ(m.message(), "Cannot open " + s.root + "/beta: No such file or directory");
  // The next successful change of folder clears the message.
  EXPECT_FALSE(m.enterTyped("alpha"));
  EXPECT_EQ(m.folder(), s.root + "/alpha");
  EXPECT_EQ(m.message(), "");
}

// The check of PermissionDeniedFolderKeepsTheListing; "" when it holds, else what went wrong.
std::string checkLockedFolder(const std::string& root) {
  FileBrowserModel m;
  m.start(BrowseMode::Open, root, app::openFilters());
  const auto before = m.entries();
  const auto locked = indexOf(before, "locked");
  if (!locked) return "locked/ not listed";
  if (m.activate(*locked)) return "activating a folder returned a file";
  if (m.folder() != root) return "the folder changed to " + m.folder();
  if (m.entries() != before) return "the listing changed";
  const std::string expected = "Cannot open " + root + "/locked: Permission denied";
  if (m.message() != expected) return "message '" + m.message() + "', expected '" + expected + "'";
  auto direct = app::readFolder(root + "/locked");
  if (direct.ok()) return "readFolder read a folder of mode 000";
  return {};
}

// Tests run as root, which mode 000 does not stop: the check runs in a child that drops to the unprivileged
// uid 65534 ("nobody") first. Skipped where the child cannot drop (no CAP_SETUID).
TEST(FileListing, PermissionDeniedFolderKeepsTheListing) {
  test::TempDir dir;
  fs::permissions(dir.path(), fs::perms(0755));
  fs::create_directory(dir.path() / "locked");
  touch(dir.path() / "locked" / "secret.json");
  touch(dir.path() / "open.json");
  fs::permissions(dir.path() / "locked", fs::perms::none);
  const std::string root = dir.path().string();
  if (::geteuid() != 0) {
    EXPECT_EQ(checkLockedFolder(root), "");
  } else {
    int channel[2];
    ASSERT_EQ(::pipe(channel), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(channel[0]);
      if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(77);
      const std::string failure = checkLockedFolder(root);
      if (!failure.empty()) (void)!::write(channel[1], failure.data(), failure.size());
      ::_exit(failure.empty() ? 0 : 1);
    }
    ::close(channel[1]);
    std::string failure;
    char buffer[256];
    for (ssize_t n; (n = ::read(channel[0], buffer, sizeof buffer)) > 0;)
      failure.append(buffer, static_cast<std::size_t>(n));
    ::close(channel[0]);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    if (WEXITSTATUS(status) == 77) {
      fs::permissions(dir.path() / "locked", fs::perms::owner_all);
      GTEST_SKIP() << "running as root and unable to drop to uid 65534: a folder of mode 000 cannot be tested";
    }
    EXPECT_EQ(WEXITSTATUS(status), 0) << failure;
  }
  fs::permissions(dir.path() / "locked", fs::perms::owner_all);
}

// 10^4 entries: the listing is read once per change of folder and must not stall the frame it happens in.
TEST(FileListing, TenThousandEntries) {
  test::TempDir dir;
  constexpr int kFiles = 9000, kFolders = 1000;
  char name[32];
  for (int i = 0; i < kFiles; ++i) {
    std::snprintf(name, sizeof name, "%s%05d.json", i % 2 ? "F" : "f", i);
    std::ofstream(dir.path() / name).put('\n');
  }
  for (int i = 0; i < kFolders; ++i) {
    std::snprintf(name, sizeof name, "d%04d", i);
    fs::create_directory(dir.path() / name);
  }
  const auto start = std::chrono::steady_clock::now();
  auto all = app::readFolder(dir.path().string());
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(all.ok()) << all.error().message;
  ASSERT_EQ(all->size(), static_cast<std::size_t>(kFiles + kFolders));
  // By hand: folders d0000..d0999, then f/F00000..08999 by number (the case of the first letter alternates and
  // does not count).
  bool ordered = true;
  for (int i = 0; i < kFolders && ordered; ++i) {
    std::snprintf(name, sizeof name, "d%04d", i);
    ordered = (*all)[static_cast<std::size_t>(i)] == FolderEntry{name, true};
  }
  for (int i = 0; i < kFiles && ordered; ++i) {
    std::snprintf(name, sizeof name, "%s%05d.json", i % 2 ? "F" : "f", i);
    ordered = (*all)[static_cast<std::size_t>(kFolders + i)] == FolderEntry{name, false};
  }
  EXPECT_TRUE(ordered);
  // A quarter of a second is a stall anyone notices; reading and sorting 10^4 names takes far less.
  constexpr double kBoundMs = 250.0;
  std::printf("reading a folder of %d entries: %.1f ms (bound %.0f ms)\n", kFiles + kFolders, ms, kBoundMs);
  EXPECT_LT(ms, kBoundMs);
}

// ---- The dialog, headless ----

// An ImGui context with its font atlas built and GLFW's key map (what the window and replay use), one
// FileBrowser drawn per frame. Keys and the mouse button go down for one frame and up in the next, as replay
// does it.
class Harness {
 public:
  /// `fontScale` times ImGui's 13 px font and `styleScale` times its paddings: (20 / 13, 1.5) is the editor's
  /// look at UI scale 1 (app::kBaseFontPx, app::kBaseStyleScale).
  Harness(float width, float height, float fontScale = 1.0f, float styleScale = 1.0f)
      : context_(ImGui::CreateContext()) {
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.LogFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    io.FontGlobalScale = fontScale;
    ImGui::GetStyle().ScaleAllSizes(styleScale);
    io.DisplaySize = ImVec2(width, height);
    io.DeltaTime = 1.0f / 60.0f;
    app::setGlfwKeyMap(io);
  }
  ~Harness() { ImGui::DestroyContext(context_); }
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  FileBrowser browser;

  /// One frame; what draw() returned. Counts the choices, to check that a path is returned once.
  std::optional<std::string> frame() {
    ImGui::NewFrame();
    auto chosen = browser.draw();
    ImGui::Render();
    ImGuiIO& io = ImGui::GetIO();
    for (int key : held_) io.KeysDown[key] = false;
    held_.clear();
    io.MouseDown[0] = false;
    if (chosen) ++choices;
    return chosen;
  }
  /// `n` frames; the first choice in them.
  std::optional<std::string> frames(int n) {
    std::optional<std::string> first;
    for (int i = 0; i < n; ++i) {
      auto chosen = frame();
      if (chosen && !first) first = chosen;
    }
    return first;
  }
  std::optional<std::string> press(ImGuiKey key) {
    ImGuiIO& io = ImGui::GetIO();
    const int code = io.KeyMap[key];
    io.KeysDown[code] = true;
    held_.push_back(code);
    auto chosen = frame();
    return chosen ? chosen : frame();
  }
  /// A click (down in one frame, up in the next) at the centre of `rect`, or at (x, y).
  std::optional<std::string> click(double x, double y) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(static_cast<float>(x), static_cast<float>(y));
    io.MouseDown[0] = true;
    auto chosen = frame();
    return chosen ? chosen : frame();
  }
  std::optional<std::string> click(const render::ScreenRect& rect) { return click(rect.centre().x, rect.centre().y); }
  std::optional<std::string> type(const std::string& text) {
    ImGui::GetIO().AddInputCharactersUTF8(text.c_str());
    return frame();
  }
  /// The centre of entry `i`'s row as the last frame laid it out.
  std::pair<double, double> row(std::size_t i) const {
    const app::FileBrowserLayout& l = browser.layout();
    return {l.list.x + 0.5 * l.list.width, l.firstRowTop + (static_cast<double>(i) + 0.5) * l.rowHeight};
  }

  int choices = 0;

 private:
  ImGuiContext* context_;
  std::vector<int> held_;
};

FileBrowserRequest openRequest(const std::string& folder) {
  FileBrowserRequest r;
  r.folder = folder;
  return r;
}

FileBrowserRequest saveRequest(const std::string& folder, const std::string& name, const std::string& extension) {
  FileBrowserRequest r;
  r.mode = BrowseMode::Save;
  r.title = "Export PNG";
  r.folder = folder;
  r.name = name;
  r.extension = extension;
  return r;
}

TEST(FileBrowserDialog, ClosedDrawsNothing) {
  Harness h(800, 600);
  EXPECT_FALSE(h.browser.isOpen());
  EXPECT_FALSE(h.frames(2));
}

// The editor leaves the canvas and its tool keys alone while ImGui wants the input: a modal makes it want both.
TEST(FileBrowserDialog, WhileOpenImGuiWantsTheKeyboardAndTheMouse) {
  Sample s;
  Harness h(800, 600);
  h.frame();
  EXPECT_FALSE(ImGui::GetIO().WantCaptureKeyboard);
  h.browser.open(openRequest(s.root));
  h.frames(2);
  EXPECT_TRUE(ImGui::GetIO().WantCaptureKeyboard);
  EXPECT_TRUE(ImGui::GetIO().WantCaptureMouse);
  h.press(ImGuiKey_Escape);
  h.frames(2);
  EXPECT_FALSE(ImGui::GetIO().WantCaptureKeyboard);
}

TEST(FileBrowserDialog, TypedFilePathAndEnterPicksIt) {
  Sample s;
  Harness h(800, 600);
  h.browser.open(openRequest(s.root));
  EXPECT_TRUE(h.browser.isOpen());
  EXPECT_FALSE(h.frames(2));
  const render::ScreenRect field = h.browser.layout().pathField;
  ASSERT_GT(field.width, 0.0);
  EXPECT_FALSE(h.click(field));  // Activates the field with its text selected; the next characters replace it.
  EXPECT_FALSE(h.type("alpha/../b.json"));
  const auto chosen = h.press(ImGuiKey_Enter);
  ASSERT_TRUE(chosen);
  EXPECT_EQ(*chosen, s.root + "/b.json");
  EXPECT_FALSE(h.browser.isOpen());
  EXPECT_FALSE(h.frames(3));
  EXPECT_EQ(h.choices, 1);
}

TEST(FileBrowserDialog, TypedFolderGoesThereAndAMissingPathSaysSo) {
  Sample s;
  Harness h(800, 600);
  h.browser.open(openRequest(s.root));
  h.frames(2);
  h.click(h.browser.layout().pathField);
  h.type("alpha");
  EXPECT_FALSE(h.press(ImGuiKey_Enter));
  EXPECT_TRUE(h.browser.isOpen());
  EXPECT_EQ(h.browser.model().folder(), s.root + "/alpha");

  h.click(h.browser.layout().pathField);
  h.type(s.root + "/missing.json");
  EXPECT_FALSE(h.press(ImGuiKey_Enter));
  EXPECT_TRUE(h.browser.isOpen());
  EXPECT_EQ(h.browser.model().folder(), s.root + "/alpha");  // Stays where it was.
  EXPECT_EQ(h.browser.model().message(), "No such file or folder: " + s.root + "/missing.json");
}

TEST(FileBrowserDialog, KeyboardOnly) {
  Sample s;
  fs::create_directory(s.dir.path() / "alpha" / "inner");
  touch(s.dir.path() / "alpha" / "x.json");
  Harness h(800, 600);
  h.browser.open(openRequest(s.root));
  h.frames(2);
  EXPECT_FALSE(h.press(ImGuiKey_DownArrow));  // alpha/ (hidden .git is not listed)
  EXPECT_EQ(h.browser.model().selected(), 0u);
  EXPECT_FALSE(h.press(ImGuiKey_Enter));
  EXPECT_EQ(h.browser.model().folder(), s.root + "/alpha");
  EXPECT_FALSE(h.press(ImGuiKey_End));  // x.json, after inner/
  EXPECT_EQ(h.browser.model().selected(), 1u);
  const auto chosen = h.press(ImGuiKey_Enter);
  ASSERT_TRUE(chosen);
  EXPECT_EQ(*chosen, s.root + "/alpha/x.json");
  EXPECT_EQ(h.choices, 1);
}

// The Enter that ends an edit of the path field is the field's: it does not also open the selected entry.
TEST(FileBrowserDialog, EnterInThePathFieldIsNotTheListsEnter) {
  Sample s;
  Harness h(800, 600);
  h.browser.open(openRequest(s.root));
  h.frames(2);
  h.press(ImGuiKey_End);  // X.JSON
  ASSERT_EQ(h.browser.model().selected(), 6u);
  h.click(h.browser.layout().pathField);
  h.type("beta");
  EXPECT_FALSE(h.press(ImGuiKey_Enter));
  EXPECT_TRUE(h.browser.isOpen());
  EXPECT_EQ(h.browser.model().folder(), s.root + "/beta");
  EXPECT_EQ(h.choices, 0);
}

TEST(FileBrowserDialog, UpButtonAndDoubleClick) {
  Sample s;
  Harness h(800, 600);
  h.browser.open(openRequest(s.root + "/beta"));
  h.frames(2);
  EXPECT_FALSE(h.click(h.browser.layout().upButton));
  EXPECT_EQ(h.browser.model().folder(), s.root);
  h.frames(2);
  // Entries: alpha/ beta/ Zeta/ A.json a.json b.json X.JSON; a double-click on b.json picks it.
  const auto [x, y] = h.row(5);
  EXPECT_FALSE(h.click(x, y));
  EXPECT_EQ(h.browser.model().selected(), 5u);
  const auto chosen = h.click(x, y);
  ASSERT_TRUE(chosen);
  EXPECT_EQ(*chosen, s.root + "/b.json");
}

TEST(FileBrowserDialog, EscapeAndCancelChooseNothing) {
  Sample s;
  Harness h(800, 600);
  h.browser.open(openRequest(s.root));
  h.frames(2);
  EXPECT_FALSE(h.press(ImGuiKey_Escape));
  EXPECT_FALSE(h.browser.isOpen());
  h.browser.open(openRequest(s.root));
  h.frames(2);
  EXPECT_FALSE(h.click(h.browser.layout().cancelButton));
  EXPECT_FALSE(h.browser.isOpen());
  h.browser.open(openRequest(s.root));
  h.frames(2);
  h.browser.close();
  EXPECT_FALSE(h.frame());
  EXPECT_FALSE(h.browser.isOpen());
  EXPECT_FALSE(h.frames(2));
  EXPECT_EQ(h.choices, 0);
}

TEST(FileBrowserDialog, SaveTypesANameAndGetsTheExtension) {
  Sample s;
  Harness h(800, 600);
  h.browser.open(saveRequest(s.root, "untitled.png", ".png"));
  h.frames(3);  // The name field takes the focus, its text selected.
  EXPECT_FALSE(h.type("drawing"));
  const auto chosen = h.press(ImGuiKey_Enter);
  ASSERT_TRUE(chosen);
  EXPECT_EQ(*chosen, s.root + "/drawing.png");
}

// A folder typed as the name goes there and offers the name again (a second Enter saves, not "alpha/alpha").
TEST(FileBrowserDialog, SaveNameOfAFolderGoesThere) {
  Sample s;
  Harness h(800, 600);
  h.browser.open(saveRequest(s.root, "untitled.png", ".png"));
  h.frames(3);
  h.type("alpha");
  EXPECT_FALSE(h.press(ImGuiKey_Enter));
  EXPECT_EQ(h.browser.model().folder(), s.root + "/alpha");
  const auto chosen = h.click(h.browser.layout().okButton);
  ASSERT_TRUE(chosen);
  EXPECT_EQ(*chosen, s.root + "/alpha/untitled.png");
}

TEST(FileBrowserDialog, SaveOverAnExistingFileAsksFirst) {
  Sample s;
  touch(s.dir.path() / "old.png");
  Harness h(800, 600);
  h.browser.open(saveRequest(s.root, "old.png", ".png"));
  h.frames(3);
  EXPECT_FALSE(h.press(ImGuiKey_Enter));
  EXPECT_TRUE(h.browser.isOpen());
  EXPECT_EQ(h.browser.replaceQuestion(), s.root + "/old.png");
  // Escape goes back to the browser, not out of it.
  EXPECT_FALSE(h.press(ImGuiKey_Escape));
  EXPECT_TRUE(h.browser.isOpen());
  EXPECT_EQ(h.browser.replaceQuestion(), "");
  // The Save button asks again; Enter replaces.
  EXPECT_FALSE(h.click(h.browser.layout().okButton));
  EXPECT_EQ(h.browser.replaceQuestion(), s.root + "/old.png");
  const auto chosen = h.press(ImGuiKey_Enter);
  ASSERT_TRUE(chosen);
  EXPECT_EQ(*chosen, s.root + "/old.png");
  EXPECT_EQ(h.choices, 1);
}

TEST(FileBrowserDialog, SaveClickOnAFilePutsItsNameInTheField) {
  Sample s;
  touch(s.dir.path() / "shot.png");
  Harness h(800, 600);
  h.browser.open(saveRequest(s.root, "untitled.png", ".png"));
  h.frames(3);
  // *.png: alpha/ beta/ Zeta/ shot.png.
  const auto [x, y] = h.row(3);
  EXPECT_FALSE(h.click(x, y));
  EXPECT_EQ(h.browser.model().selected(), 3u);
  EXPECT_FALSE(h.click(h.browser.layout().okButton));
  EXPECT_EQ(h.browser.replaceQuestion(), s.root + "/shot.png");
  const auto chosen = h.click(h.browser.layout().okButton);  // Now "Replace".
  ASSERT_TRUE(chosen);
  EXPECT_EQ(*chosen, s.root + "/shot.png");
}

TEST(FileBrowserDialog, NamesThatLookLikeImGuiIdsOrFormats) {
  test::TempDir dir;
  touch(dir.path() / "a##b.json");
  touch(dir.path() / "###c %s %n.json");
  Harness h(800, 600);
  h.browser.open(openRequest(dir.path().string()));
  h.frames(2);
  h.press(ImGuiKey_DownArrow);  // "###c %s %n.json" ('#' before 'a')
  const auto chosen = h.press(ImGuiKey_Enter);
  ASSERT_TRUE(chosen);
  EXPECT_EQ(*chosen, dir.file("###c %s %n.json"));
}

// Both modes on a folder of 10^4 entries at a tiny and a 4K display: no ImGui assertion, the dialog within
// the display, the selection scrolled into sight (where the list has room for rows at all), and a frame that
// costs what a screenful costs.
TEST(FileBrowserDialog, SmallAndLargeDisplaysAndALargeFolder) {
  test::TempDir dir;
  char name[32];
  for (int i = 0; i < 10000; ++i) {
    std::snprintf(name, sizeof name, "e%05d.json", i);
    std::ofstream(dir.path() / name).put('\n');
  }
  struct Display {
    float width, height, fontScale, styleScale;
  };
  constexpr float kEditorFont = app::kBaseFontPx / 13.0f;
  const Display displays[] = {{320, 240, 1.0f, 1.0f},
                              {320, 240, kEditorFont, app::kBaseStyleScale},
                              {3840, 2160, 2.0f * kEditorFont, 2.0f * app::kBaseStyleScale}};
  for (const Display d : displays) {
    for (const BrowseMode mode : {BrowseMode::Open, BrowseMode::Save}) {
      const std::string label = std::to_string(static_cast<int>(d.width)) + "x" +
                                std::to_string(static_cast<int>(d.height)) + " font x" + std::to_string(d.fontScale) +
                                (mode == BrowseMode::Open ? " open" : " save");
      SCOPED_TRACE(label);
      Harness h(d.width, d.height, d.fontScale, d.styleScale);
      h.browser.open(mode == BrowseMode::Open
                         ? openRequest(dir.path().string())
                         : saveRequest(dir.path().string(), "untitled.continuum.json", ".continuum.json"));
      h.frames(3);
      const render::ScreenRect w = h.browser.layout().window;
      EXPECT_GE(w.x, 0.0);
      EXPECT_GE(w.y, 0.0);
      EXPECT_LE(w.x + w.width, d.width);
      EXPECT_LE(w.y + w.height, d.height);
      // Leave the name field (Save) so that the keys move the list: click the list's frame.
      if (mode == BrowseMode::Save) h.click(h.browser.layout().list.x + 2.0, h.browser.layout().list.y + 2.0);
      h.press(ImGuiKey_End);
      EXPECT_EQ(h.browser.model().selected(), 9999u);
      h.frames(2);
      const render::ScreenRect list = h.browser.layout().list;
      if (list.height >= 3.0 * h.browser.layout().rowHeight) {
        // The last row is inside the list's frame after scrolling.
        const auto [x, y] = h.row(9999);
        EXPECT_GT(y, list.y);
        EXPECT_LT(y, list.y + list.height);
      } else {
        std::printf("%s: the list is %.0f px high, less than 3 rows: scrolling not checked\n", label.c_str(),
                    list.height);
      }
      h.press(ImGuiKey_PageUp);
      h.press(ImGuiKey_Home);
      EXPECT_EQ(h.browser.model().selected(), 0u);
      const auto start = std::chrono::steady_clock::now();
      h.frames(10);
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / 10.0;
      // A frame of the dialog must cost a small part of a 60 Hz frame whatever the folder holds.
      constexpr double kBoundMs = 8.0;
      std::printf("%s: list %.0f px high, a frame of the dialog over 10^4 entries %.3f ms (bound %.0f ms)\n",
                  label.c_str(), list.height, ms, kBoundMs);
      EXPECT_LT(ms, kBoundMs);
      EXPECT_FALSE(h.press(ImGuiKey_Escape));
      EXPECT_FALSE(h.browser.isOpen());
    }
  }
}

}  // namespace
}  // namespace continuum
