// The editor's file actions and the Curve menu, in-process offscreen, driven as a user would: the
// unsaved-changes question answered "Save as…" and then the pending Quit / New / Open going on (or not, when the
// Save as is cancelled or refused); files dropped on the window (Editor::dropFiles, what GLFW's drop callback
// calls); and the Curve menu's settings on several curves as one undo step, chosen with the mouse.
//
// Buttons and menu rows are found from ImGui's own window state (imgui_internal.h: the window by name, where its
// content starts, the style's sizes), never from the editor's code; each click is checked to have opened what
// it should before the test goes on.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <imgui.h>
#include <imgui_internal.h>

#include "app/editor.hpp"
#include "app/offscreen.hpp"
#include "core/io/document_io.hpp"
#include "temp_dir.hpp"

namespace continuum {
namespace {

using core::Vec2;

const std::string kDataDir = CONTINUUM_APP_TEST_DATA_DIR;
const std::string kTwoCurves = kDataDir + "/two-curves.continuum.json";
const std::string kBroken = kDataDir + "/broken.continuum.json";
const std::string kExample = std::string(CONTINUUM_EXAMPLES_DIR) + "/lecture-continuity.continuum.json";

class EditorActionsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto created = app::OffscreenEditor::create({800, 600});
    ASSERT_TRUE(created.ok()) << created.error().message;
    offscreen_ = std::move(created).value();
    std::istringstream noInput;
    ASSERT_TRUE(app::openDocument(editor(), kTwoCurves, noInput)) << editor().message().text;
    editor().requestView(editor().document().view);
    frames(2);  // ImGui knows its windows (for hovering) from the second frame on.
  }

  app::Editor& editor() { return offscreen_->editor(); }
  void frames(int n) {
    for (int i = 0; i < n; ++i) offscreen_->frame();
  }
  void click(Vec2 at) {
    offscreen_->frame([&](ImGuiIO& io) { io.MousePos = ImVec2(float(at.x), float(at.y)); });
    offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = true; });
    offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = false; });
  }
  void hover(Vec2 at) {
    for (int i = 0; i < 3; ++i) offscreen_->frame([&](ImGuiIO& io) { io.MousePos = ImVec2(float(at.x), float(at.y)); });
  }
  void press(int key) {
    offscreen_->frame([&](ImGuiIO& io) { io.KeysDown[key] = true; });
    offscreen_->frame([&](ImGuiIO& io) { io.KeysDown[key] = false; });
  }
  void pressChord(const std::string& key, app::KeyMods mods = {}) {
    editor().keyPressed({*editor().keys().code(key), mods, false});
    frames(2);
  }
  /// Types into the text field that has the keyboard (a frame first: ImGui drops keys in the frame a field
  /// activates), then Enter.
  void typeAndEnter(const std::string& text) {
    frames(1);
    offscreen_->frame([&](ImGuiIO& io) { io.AddInputCharactersUTF8(text.c_str()); });
    press(*editor().keys().code("Enter"));
    frames(1);
  }
  /// An edit of the opened two-curves document: knot 3 (C¹) made C⁰.
  void edit() {
    editor().controller().select({3});
    pressChord("C", {.shift = true});
    editor().controller().select({});
    ASSERT_TRUE(editor().controller().dirty());
  }

  /// The ImGui window called `name`, drawn in the last frame (null if not).
  static ImGuiWindow* shown(const char* name) {
    ImGuiWindow* w = ImGui::FindWindowByName(name);
    return w && w->Active ? w : nullptr;
  }
  /// The centre of button `index` of the unsaved-changes question, whose buttons are `labels` on the row under
  /// its one line of text.
  static Vec2 questionButton(const std::vector<std::string>& labels, std::size_t index) {
    ImGuiWindow* w = shown("Unsaved changes");
    if (!w) return {-1.0, -1.0};
    const ImGuiStyle& style = ImGui::GetStyle();
    float x = w->DC.CursorStartPos.x;
    for (std::size_t i = 0; i < index; ++i)
      x += ImGui::CalcTextSize(labels[i].c_str()).x + 2.0f * style.FramePadding.x + style.ItemSpacing.x;
    x += 0.5f * (ImGui::CalcTextSize(labels[index].c_str()).x + 2.0f * style.FramePadding.x);
    const float y =
        w->DC.CursorStartPos.y + ImGui::GetFontSize() + style.ItemSpacing.y + 0.5f * ImGui::GetFrameHeight();
    return {x, y};
  }

  /// Clicks button `index` of the question (see questionButton), then draws what it opened.
  void answer(const std::vector<std::string>& labels, std::size_t index) {
    click(questionButton(labels, index));
    frames(2);
  }

  std::unique_ptr<app::OffscreenEditor> offscreen_;
  test::TempDir dir_;
};

// ---- The unsaved-changes question's "Save as…" ----

TEST_F(EditorActionsTest, SaveAsFromTheQuestionThenStartsTheNewDocument) {
  // An untitled document (no file): the question offers Save as….
  core::Document doc = editor().document();
  editor().setDocument(doc, "", false);
  frames(1);
  edit();
  editor().requestNew();
  frames(2);
  ASSERT_TRUE(editor().askingToQuit());
  answer({"Save as\u2026", "Discard changes", "Cancel"}, 0);
  ASSERT_FALSE(editor().askingToQuit());
  ASSERT_NE(shown("Save as"), nullptr) << "Save as… did not open the Save as dialog";
  const std::string file = dir_.file("mine.continuum.json");
  typeAndEnter(file);
  frames(1);
  // Saved, then the new document: empty, untitled, clean.
  auto saved = core::loadDocument(file);
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  EXPECT_EQ(saved->curves.size(), 2u);
  EXPECT_EQ(saved->curves[0].knots[1].mode, core::KnotMode::C0);
  EXPECT_TRUE(editor().document().curves.empty()) << editor().message().text;
  EXPECT_EQ(editor().path(), "");
  EXPECT_FALSE(editor().controller().dirty());
  EXPECT_EQ(shown("Save as"), nullptr);
}

TEST_F(EditorActionsTest, SaveAsFromTheQuestionThenQuits) {
  editor().setDocument(editor().document(), "", false);
  frames(1);
  edit();
  editor().requestQuit();
  frames(2);
  answer({"Save as\u2026", "Quit without saving", "Cancel"}, 0);
  ASSERT_NE(shown("Save as"), nullptr);
  EXPECT_FALSE(editor().quitRequested());  // Not before the document is saved.
  const std::string file = dir_.file("before-quit.continuum.json");
  typeAndEnter(file);
  EXPECT_TRUE(std::filesystem::exists(file));
  EXPECT_TRUE(editor().quitRequested());
  EXPECT_FALSE(editor().controller().dirty());
}

TEST_F(EditorActionsTest, SaveAsFromTheQuestionOfACopyThenOpensTheFile) {
  // An example opened as a copy has no file of its own either.
  editor().requestOpen(kExample, true);
  frames(2);
  ASSERT_TRUE(editor().imported());
  editor().controller().select({editor().document().curves[0].knots[1].id});
  const bool wasC0 = editor().document().curves[0].knots[1].mode == core::KnotMode::C0;
  pressChord(wasC0 ? "S" : "C", {.shift = true});
  ASSERT_TRUE(editor().controller().dirty());
  const core::Document edited = editor().document();
  editor().requestOpen(kTwoCurves);
  frames(2);
  answer({"Save as\u2026", "Discard changes", "Cancel"}, 0);
  ASSERT_NE(shown("Save as"), nullptr);
  const std::string file = dir_.file("copy.continuum.json");
  typeAndEnter(file);
  auto saved = core::loadDocument(file);
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  EXPECT_EQ(saved->curves, edited.curves);
  EXPECT_EQ(editor().path(), kTwoCurves);
  auto two = core::loadDocument(kTwoCurves);
  ASSERT_TRUE(two.ok());
  EXPECT_EQ(editor().document().curves, two->curves);
}

TEST_F(EditorActionsTest, ACancelledOrRefusedSaveAsFromTheQuestionDoesNothingElse) {
  editor().setDocument(editor().document(), "", false);
  frames(1);
  edit();
  const core::Document edited = editor().document();
  const int escape = editor().keys().escape;
  // Cancelled: Escape in the Save as dialog. The document is still there, unsaved; no new document, no quit.
  for (const bool quit : {false, true}) {
    quit ? editor().requestQuit() : editor().requestNew();
    frames(2);
    answer({"Save as\u2026", quit ? "Quit without saving" : "Discard changes", "Cancel"}, 0);
    ASSERT_NE(shown("Save as"), nullptr);
    frames(1);
    press(escape);
    frames(1);
    EXPECT_EQ(shown("Save as"), nullptr);
    EXPECT_EQ(editor().document(), edited);
    EXPECT_TRUE(editor().controller().dirty());
    EXPECT_FALSE(editor().quitRequested());
  }
  // Refused: a file that is not a document is never written over; the dialog stays, and Escape then closes it
  // with nothing else done.
  const std::string notes = dir_.file("notes.txt");
  std::ofstream(notes) << "my notes";
  editor().requestNew();
  frames(2);
  answer({"Save as\u2026", "Discard changes", "Cancel"}, 0);
  typeAndEnter(notes);
  EXPECT_EQ(editor().message().severity, app::Severity::Error) << editor().message().text;
  EXPECT_NE(shown("Save as"), nullptr);
  press(escape);
  frames(1);
  EXPECT_EQ(editor().document(), edited);
  EXPECT_TRUE(editor().controller().dirty());
  std::ifstream in(notes);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "my notes");
  // A later Save as of its own (Ctrl+Shift+S) saves and does nothing more: the cancelled New is forgotten.
  pressChord("S", {.shift = true, .ctrl = true});
  const std::string file = dir_.file("later.continuum.json");
  typeAndEnter(file);
  EXPECT_TRUE(std::filesystem::exists(file)) << editor().message().text;
  EXPECT_EQ(editor().document(), edited);
  EXPECT_EQ(editor().path(), file);
  EXPECT_FALSE(editor().quitRequested());
}

// ---- Files dropped on the window ----

TEST_F(EditorActionsTest, ADroppedDocumentOpens) {
  editor().dropFiles({kExample});
  frames(1);
  EXPECT_EQ(editor().path(), kExample);
  EXPECT_FALSE(editor().document().caption.empty());
  EXPECT_EQ(editor().message().severity, app::Severity::Info);
  EXPECT_EQ(editor().message().text, "Opened lecture-continuity.continuum.json");
  // An empty drop does nothing.
  editor().dropFiles({});
  frames(1);
  EXPECT_EQ(editor().path(), kExample);
}

TEST_F(EditorActionsTest, ADroppedBrokenFileChangesNothingAndSaysWhy) {
  const core::Document before = editor().document();
  for (const std::string& path : {kBroken, dir_.file("missing.continuum.json")}) {
    editor().dropFiles({path});
    frames(1);
    EXPECT_EQ(editor().document(), before);
    EXPECT_EQ(editor().path(), kTwoCurves);
    EXPECT_EQ(editor().message().severity, app::Severity::Error);
    EXPECT_EQ(editor().message().text.rfind("Could not open " + path + ": ", 0), 0u) << editor().message().text;
  }
}

TEST_F(EditorActionsTest, SeveralDroppedFilesOpenTheFirstAndSayTheOthersWereNot) {
  editor().dropFiles({kExample, kTwoCurves, kBroken});
  frames(1);
  EXPECT_EQ(editor().path(), kExample);
  EXPECT_EQ(editor().message().text,
            "Opened lecture-continuity.continuum.json; 2 other files dropped with it not opened (one document at a "
            "time)");
  EXPECT_EQ(editor().message().severity, app::Severity::Warning);
  // The first one broken: nothing opens, and both facts are said.
  editor().dropFiles({kBroken, kTwoCurves});
  frames(1);
  EXPECT_EQ(editor().path(), kExample);
  EXPECT_NE(editor().message().text.find("Could not open"), std::string::npos) << editor().message().text;
  EXPECT_NE(editor().message().text.find("; 1 other file dropped with it not opened"), std::string::npos)
      << editor().message().text;
  EXPECT_EQ(editor().message().severity, app::Severity::Error);
}

TEST_F(EditorActionsTest, ADropWithUnsavedChangesAsksFirst) {
  edit();
  const core::Document edited = editor().document();
  editor().dropFiles({kExample, kBroken});
  frames(2);
  EXPECT_TRUE(editor().askingToQuit());
  EXPECT_EQ(editor().document(), edited);
  EXPECT_NE(editor().message().text.find("only lecture-continuity.continuum.json opens"), std::string::npos)
      << editor().message().text;
  // Cancel keeps the document; dropped again and answered "Discard changes", the first file opens.
  click(questionButton({"Save and open", "Discard changes", "Cancel"}, 2));
  EXPECT_FALSE(editor().askingToQuit());
  EXPECT_EQ(editor().document(), edited);
  editor().dropFiles({kExample});
  frames(2);
  ASSERT_TRUE(editor().askingToQuit());
  click(questionButton({"Save and open", "Discard changes", "Cancel"}, 1));
  EXPECT_EQ(editor().path(), kExample);
  // Saved as it was: the two-curves file was not written.
  auto two = core::loadDocument(kTwoCurves);
  ASSERT_TRUE(two.ok());
  EXPECT_NE(two->curves, edited.curves);
}

TEST_F(EditorActionsTest, ADropWhileADialogIsOpenOpensNothing) {
  pressChord("S", {.shift = true, .ctrl = true});
  frames(1);
  ASSERT_NE(shown("Save as"), nullptr);
  editor().dropFiles({kExample});
  frames(1);
  EXPECT_EQ(editor().path(), kTwoCurves);
  EXPECT_EQ(editor().message().severity, app::Severity::Warning);
  EXPECT_NE(shown("Save as"), nullptr) << "the dialog was closed by the drop";
  press(editor().keys().escape);
}

// ---- The Curve menu on several curves: one undo step ----

/// Two open interpolate curves (ids 1 and 5), uniform, natural ends.
constexpr const char* kTwoInterpolated = R"({"format": "continuum-document", "version": 1,
 "view": {"x0": -2, "y0": -1.5, "x1": 2, "y1": 1.5},
 "curves": [
  {"id": 1, "closed": false, "kind": "interpolate",
   "interpolation": {"parameterization": "uniform", "end": ["natural", "natural"]},
   "knots": [{"id": 2, "p": [-1.5, -0.5], "in": [-1.5, -0.5], "out": [-1.5, -0.5], "t": 0, "mode": "c2"}, {"id": 3, "p": [-0.5, 0.5], "in": [-0.5, 0.5], "out": [-0.5, 0.5], "t": 1, "mode": "c2"},
             {"id": 4, "p": [1.5, -0.2], "in": [1.5, -0.2], "out": [1.5, -0.2], "t": 2, "mode": "c2"}]},
  {"id": 5, "closed": false, "kind": "interpolate",
   "interpolation": {"parameterization": "uniform", "end": ["natural", "natural"]},
   "knots": [{"id": 6, "p": [-1.5, 1.0], "in": [-1.5, 1.0], "out": [-1.5, 1.0], "t": 0, "mode": "c2"}, {"id": 7, "p": [0, 1.2], "in": [0, 1.2], "out": [0, 1.2], "t": 1, "mode": "c2"},
             {"id": 8, "p": [0.3, 0.4], "in": [0.3, 0.4], "out": [0.3, 0.4], "t": 2, "mode": "c2"}, {"id": 9, "p": [1.4, 1.1], "in": [1.4, 1.1], "out": [1.4, 1.1], "t": 3, "mode": "c2"}]}]})";

class CurveMenuTest : public EditorActionsTest {
 protected:
  void SetUp() override {
    EditorActionsTest::SetUp();
    const std::string file = dir_.file("two-interpolated.continuum.json");
    std::ofstream(file) << kTwoInterpolated;
    auto doc = core::loadDocument(file);
    ASSERT_TRUE(doc.ok()) << doc.error().message;
    editor().setDocument(*doc, file, false);
    editor().controller().select({3, 7});  // A knot of each curve: the menu acts on both.
    frames(2);
  }
  /// Opens the menu bar's Curve menu with a click, hovers its row `row` (a submenu) and clicks that submenu's
  /// row `subRow`. Rows count from the menu's first line ("The selection's curves" is row 0).
  void chooseInCurveMenu(int row, int subRow) {
    ImGuiWindow* bar = shown("##top bar");
    ASSERT_NE(bar, nullptr);
    const ImGuiStyle& style = ImGui::GetStyle();
    // Menu bar labels from the left, each as wide as its text and 2 item spacings apart.
    // (DC.MenuBarOffset is where the last frame's bar ended; a frame's bar starts at this.)
    float x = bar->Pos.x + std::max(bar->WindowPadding.x, style.ItemSpacing.x);
    for (const char* label : {"File", "Edit", "Knot"}) x += ImGui::CalcTextSize(label).x + 2.0f * style.ItemSpacing.x;
    x += 0.5f * style.ItemSpacing.x + 0.5f * ImGui::CalcTextSize("Curve").x;
    const ImRect barRect = bar->MenuBarRect();
    click({x, 0.5f * (barRect.Min.y + barRect.Max.y)});
    const ImGuiID menubar = ImHashStr("##menubar", 0, bar->ID);
    ASSERT_TRUE(ImGui::IsPopupOpen(ImHashStr("Curve", 0, menubar), ImGuiPopupFlags_None)) << "no Curve menu";
    ImGuiWindow* menu = shown("##Menu_00");
    ASSERT_NE(menu, nullptr);
    const float pitch = ImGui::GetFontSize() + style.ItemSpacing.y;
    auto rowCentre = [&](ImGuiWindow* w, int i) {
      return Vec2{w->DC.CursorStartPos.x + 20.0f, w->DC.CursorStartPos.y + i * pitch + 0.5f * ImGui::GetFontSize()};
    };
    hover(rowCentre(menu, row));
    ImGuiWindow* sub = shown("##Menu_01");
    ASSERT_NE(sub, nullptr) << "row " << row << " opened no submenu";
    click(rowCentre(sub, subRow));
    frames(1);
    EXPECT_EQ(shown("##Menu_00"), nullptr) << "the menu stayed open";
  }
  /// One new history entry labelled `label`, and one Ctrl+Z brings back both curves as they were.
  void expectOneUndoStep(const core::Document& before, std::size_t entries, const std::string& label) {
    const core::History& h = editor().controller().history();
    EXPECT_EQ(h.size(), entries + 1);
    EXPECT_EQ(h.undoLabel(), label);
    pressChord("Z", {.ctrl = true});
    EXPECT_EQ(editor().document().curves, before.curves);
  }
};

TEST_F(CurveMenuTest, ParameterizationOfTwoCurvesIsOneUndoStep) {
  const core::Document before = editor().document();
  const std::size_t entries = editor().controller().history().size();
  chooseInCurveMenu(3, 1);  // Parameterization > chordal.
  for (const core::Curve& c : editor().document().curves)
    EXPECT_EQ(c.interpolation.parameterization, core::Parameterization::Chordal) << "curve " << c.id;
  expectOneUndoStep(before, entries, "Set parameterization of 2 curves to chordal");
}

TEST_F(CurveMenuTest, StartConditionOfTwoCurvesIsOneUndoStep) {
  const core::Document before = editor().document();
  const std::size_t entries = editor().controller().history().size();
  chooseInCurveMenu(4, 2);  // Start condition > clamped: each curve gets a tangent, its own there.
  for (const core::Curve& c : editor().document().curves) {
    EXPECT_EQ(c.interpolation.end[0], core::EndCondition::Clamped) << "curve " << c.id;
    EXPECT_TRUE(c.interpolation.startTangent.has_value()) << "curve " << c.id;
  }
  expectOneUndoStep(before, entries, "Set start condition of 2 curves to clamped");
}

TEST_F(CurveMenuTest, KindOfTwoCurvesIsOneUndoStep) {
  const core::Document before = editor().document();
  const std::size_t entries = editor().controller().history().size();
  chooseInCurveMenu(2, 0);  // Kind > Handles.
  for (const core::Curve& c : editor().document().curves)
    EXPECT_EQ(c.kind, core::CurveKind::Handles) << "curve " << c.id;
  expectOneUndoStep(before, entries, "Set kind of 2 curves to handles");
}

}  // namespace
}  // namespace continuum
