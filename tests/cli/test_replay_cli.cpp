// `continuum replay DOC EVENTS -o OUT [--shots DIR]` (FORMAT.md) through the real executable: scripted
// gestures run through the editor offscreen, checked on the written document (positions computed here from
// the pixel convention of `render`: with presentation and a view, pixel centre (c + 0.5, r + 0.5) is world
// x0 + (c + 0.5)·w/W, y1 − (r + 0.5)·h/H) and on the shots (a knot's glyph is where the pointer let go).
// Needs an offscreen GL context (OSMesa), as `render` does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/continuity.hpp"
#include "core/io/document_io.hpp"
#include "render/image.hpp"
#include "run_process.hpp"
#include "temp_dir.hpp"

namespace {

using continuum::test::ProcessResult;
using continuum::test::runProcess;
using nlohmann::json;

const std::string kExe = CONTINUUM_EXE;

/// Two curves: curve 1 with knots 10 (-2, 0) C1, 11 (1, 0.5) C1, 12 (2, -1) C1 over t 0, 1, 2 with mirrored
/// handles; curve 2 a short segment far away.
constexpr const char* kDocument = R"({"format": "continuum-document", "version": 1,
 "view": {"x0": -4, "y0": -3, "x1": 4, "y1": 3},
 "curves": [
  {"id": 1, "closed": false, "kind": "handles", "knots": [
    {"id": 10, "p": [-2, 0], "in": [-2.3, 0], "out": [-1.7, 0], "t": 0, "mode": "c1"},
    {"id": 11, "p": [1, 0.5], "in": [0.7, 0.5], "out": [1.3, 0.5], "t": 1, "mode": "c1"},
    {"id": 12, "p": [2, -1], "in": [1.7, -1], "out": [2.3, -1], "t": 2, "mode": "c1"}]},
  {"id": 2, "closed": false, "kind": "handles", "knots": [
    {"id": 20, "p": [-3, 2.5], "in": [-3, 2.5], "out": [-2.8, 2.5], "t": 0, "mode": "c0"},
    {"id": 21, "p": [-2, 2.5], "in": [-2.2, 2.5], "out": [-2, 2.5], "t": 1, "mode": "c0"}]}]})";

/// 800x600 window, presentation, view [-4, 4] x [-3, 3]: 100 px per unit, world origin at pixel (400, 300).
std::string script(const std::string& events) {
  return R"({"format": "continuum-events", "version": 1, "size": [800, 600], "view": [-4, -3, 4, 3],
 "presentation": true, "events": [)" +
         events + "]}";
}

double worldX(double screenX) {
  return -4.0 + screenX * 8.0 / 800.0;
}
double worldY(double screenY) {
  return 3.0 - screenY * 6.0 / 600.0;
}

class ReplayTest : public ::testing::Test {
 protected:
  void SetUp() override { write("doc.continuum.json", kDocument); }
  std::string path(const std::string& name) const { return dir_.file(name); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path(name), std::ios::binary) << text;
  }
  ProcessResult replay(const std::string& events, std::vector<std::string> extra = {}) const {
    write("events.json", events);
    std::vector<std::string> args{"replay", path("doc.continuum.json"), path("events.json"), "-o", path("out.json")};
    args.insert(args.end(), extra.begin(), extra.end());
    return runProcess(kExe, args);
  }
  json written() const {
    std::ifstream in(path("out.json"));
    std::stringstream ss;
    ss << in.rdbuf();
    return json::parse(ss.str());
  }
  static const json& knotOf(const json& doc, int id) {
    for (const json& c : doc["curves"])
      for (const json& k : c["knots"])
        if (k["id"] == id) return k;
    static const json none;
    ADD_FAILURE() << "no knot " << id;
    return none;
  }

  continuum::test::TempDir dir_;
};

TEST_F(ReplayTest, ADragMovesTheKnotToWhereThePointerLetGo) {
  // Knot 11 is at world (1, 0.5): pixel (500, 250).
  const ProcessResult r = replay(script(R"({"down": [500.5, 250.5]}, {"move": [520.5, 240.5]},
      {"move": [540.5, 230.5]}, {"up": [540.5, 230.5]})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const json doc = written();
  const json& k = knotOf(doc, 11);
  EXPECT_NEAR(k["p"][0].get<double>(), worldX(540.5), 1e-12);
  EXPECT_NEAR(k["p"][1].get<double>(), worldY(230.5), 1e-12);
  // The handles came along (C¹ knot moved: same offset).
  EXPECT_NEAR(k["out"][0].get<double>(), 1.3 + worldX(540.5) - 1.0, 1e-12);
  EXPECT_NEAR(k["in"][1].get<double>(), 0.5 + worldY(230.5) - 0.5, 1e-12);
  EXPECT_NE(r.err.find("Move knot 11"), std::string::npos) << r.err;
}

TEST_F(ReplayTest, UndoKeyRestoresTheKnotAndModeKeysChangeModes) {
  const ProcessResult r = replay(script(R"({"down": [500.5, 250.5]}, {"move": [540.5, 230.5]},
      {"up": [540.5, 230.5]}, {"key": "Ctrl+Z"}, {"key": "Shift+C"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json doc = written();
  const json& k = knotOf(doc, 11);
  EXPECT_EQ(k["p"][0].get<double>(), 1.0);
  EXPECT_EQ(k["p"][1].get<double>(), 0.5);
  EXPECT_EQ(k["mode"], "c0");  // The knot stayed selected after the undo.
  EXPECT_EQ(knotOf(doc, 10)["mode"], "c1");
}

TEST_F(ReplayTest, EscapeDuringADragLeavesTheDocumentAsItWas) {
  const ProcessResult r = replay(script(R"({"down": [500.5, 250.5]}, {"move": [600.5, 100.5]},
      {"key": "Escape"}, {"up": [600.5, 100.5]})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json doc = written();
  const json& k = knotOf(doc, 11);
  EXPECT_EQ(k["p"][0].get<double>(), 1.0);
  EXPECT_EQ(k["out"][0].get<double>(), 1.3);
}

TEST_F(ReplayTest, TheShotShowsTheKnotGlyphWhereThePointerLetGo) {
  const ProcessResult r = replay(script(R"({"shot": "before.png"}, {"down": [500.5, 250.5]}, {"move": [600.5, 150.5]},
      {"up": [600.5, 150.5]}, {"move": [700.5, 550.5]}, {"shot": "after.png"})"),
                                 {"--shots", path("shots")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto before = continuum::render::readPng(path("shots/before.png"));
  auto after = continuum::render::readPng(path("shots/after.png"));
  ASSERT_TRUE(before.ok() && after.ok());
  ASSERT_EQ(after->width, 800);
  ASSERT_EQ(after->height, 600);
  // The C¹ glyph is a blue disc (28, 110, 214); its centre pixel is where the knot is.
  auto isGlyphBlue = [](continuum::render::Rgb c) {
    return std::abs(c[0] - 28) < 30 && std::abs(c[1] - 110) < 30 && std::abs(c[2] - 214) < 30;
  };
  // Before: blue at (500, 250), not at (600, 150). After: the other way round.
  EXPECT_TRUE(isGlyphBlue(before->at(500, 250)));
  EXPECT_FALSE(isGlyphBlue(before->at(600, 150)));
  EXPECT_TRUE(isGlyphBlue(after->at(600, 150)));
  EXPECT_FALSE(isGlyphBlue(after->at(500, 250)));
}

TEST_F(ReplayTest, APenCurveIsWrittenWithChordParameters) {
  // P, then clicks at world (0, -1), (1, -1), (1, -2) (pixels (400, 400), (500, 400), (500, 500)), Enter.
  const ProcessResult r = replay(script(R"({"key": "P"}, {"down": [400.5, 400.5]}, {"up": [400.5, 400.5]},
      {"down": [500.5, 400.5]}, {"up": [500.5, 400.5]}, {"down": [500.5, 500.5]}, {"up": [500.5, 500.5]},
      {"key": "Enter"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json doc = written();
  ASSERT_EQ(doc["curves"].size(), 3u);
  const json& knots = doc["curves"][2]["knots"];
  ASSERT_EQ(knots.size(), 3u);
  EXPECT_NEAR(knots[1]["t"].get<double>() - knots[0]["t"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(knots[2]["t"].get<double>() - knots[1]["t"].get<double>(), 1.0, 1e-12);
  EXPECT_NEAR(knots[2]["p"][1].get<double>(), worldY(500.5), 1e-12);
}

TEST_F(ReplayTest, ADoubleClickNeedsTwoClicksWithinTheDoubleClickTime) {
  // The curve passes through (−0.5, y) somewhere; click on it at the point of segment 0 at u = 0.5:
  // B(0.5) of (-2,0), (-1.7,0), (0.7,0.5), (1,0.5) = (-0.5, 0.25) -> pixel (350, 275).
  const std::string clicks = R"({"down": [350.5, 275.5]}, {"up": [350.5, 275.5]})";
  const ProcessResult slow = replay(script(clicks + R"(, {"wait": 0.5}, )" + clicks));
  ASSERT_EQ(slow.exitCode, 0) << slow.err;
  EXPECT_EQ(written()["curves"][0]["knots"].size(), 3u);
  const ProcessResult fast = replay(script(clicks + ", " + clicks));
  ASSERT_EQ(fast.exitCode, 0) << fast.err;
  EXPECT_EQ(written()["curves"][0]["knots"].size(), 4u);
}

TEST_F(ReplayTest, ErrorsNameTheEventAndWriteNothing) {
  struct Case {
    std::string events, expected;
  };
  const Case cases[] = {
      {R"({"down": [900, 10]})", "event 0: position"},
      {R"({"move": [1, 1]}, {"key": "Shift+Nope"})", "event 1: unknown key 'Nope'"},
      {R"({"jump": [1, 1]})", "event 0: unknown event"},
      {R"({"down": [1, 1], "button": "fourth"})", "event 0: unknown button"},
      {R"({"move": [1, 1], "mods": "hyper"})", "event 0: unknown modifier"},
      {R"({"shot": "x.png"})", "event 0: a shot needs --shots DIR"},
      {R"({"wait": -1})", "event 0: wait"},
      {R"({"shot": "a\u0000b.png"})", "event 0: shot"},
      {R"({"move": [1, 1], "mods": "shift+shift"})", "event 0: modifier shift given twice"},
  };
  for (const Case& c : cases) {
    std::filesystem::remove(path("out.json"));
    const ProcessResult r = replay(script(c.events));
    EXPECT_EQ(r.exitCode, 2) << c.events << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(path("out.json"))) << c.events;
  }
  // Another format, a newer version, an unreadable document.
  std::filesystem::remove(path("out.json"));
  ProcessResult r = replay(R"({"format": "x", "version": 1, "events": []})");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("continuum-events"), std::string::npos) << r.err;
  r = replay(R"({"format": "continuum-events", "version": 7, "events": []})");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("version 7"), std::string::npos) << r.err;
  write("doc.continuum.json", "{");
  r = replay(script(""));
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_FALSE(std::filesystem::exists(path("out.json")));
}

TEST_F(ReplayTest, ARefusedGestureIsNotAnError) {
  // Shift+B at an end knot: nothing to break; the document is written as it was and the reason is on stderr.
  const ProcessResult r = replay(script(R"({"down": [200.5, 300.5]}, {"up": [200.5, 300.5]}, {"key": "Shift+B"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(written()["curves"].size(), 2u);
  EXPECT_FALSE(r.err.empty());
}

TEST_F(ReplayTest, NothingAfterTheEditorQuitsIsRun) {
  // Ctrl+Q with nothing unsaved quits at once: the drag of knot 11 (pixel (500, 250)) and the shot after it
  // are not run, the document is written as it was, stderr counts the events left, and it is no error.
  ProcessResult r = replay(script(R"({"key": "Ctrl+Q"}, {"down": [500.5, 250.5]}, {"move": [540.5, 230.5]},
      {"up": [540.5, 230.5]}, {"shot": "after.png"})"),
                           {"--shots", path("shots")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  json doc = written();
  EXPECT_EQ(knotOf(doc, 11)["p"], json::array({1, 0.5})) << r.err;
  EXPECT_NE(r.err.find("replay: the editor quit at event 0; the 4 events after it were not run"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(path("shots/after.png")));
  // With unsaved changes Ctrl+Q only asks: the question cancelled (Escape), the editor runs on and the drag
  // moves the knot (a frame after the question closes: the canvas gets the mouse back then); a quit as the last
  // event leaves nothing to count.
  r = replay(script(R"({"key": "Ctrl+A"}, {"key": "Shift+C"}, {"key": "Escape"}, {"key": "Ctrl+Q"}, {"wait": 0.1},
      {"key": "Escape"}, {"wait": 0.1}, {"down": [500.5, 250.5]}, {"move": [540.5, 230.5]}, {"up": [540.5, 230.5]})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  doc = written();
  EXPECT_NEAR(knotOf(doc, 11)["p"][0].get<double>(), worldX(540.5), 1e-12) << r.err;
  EXPECT_EQ(r.err.find("not run"), std::string::npos) << r.err;
  r = replay(script(R"({"down": [500.5, 250.5]}, {"up": [500.5, 250.5]}, {"key": "Ctrl+Q"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err.find("not run"), std::string::npos) << r.err;
}

TEST_F(ReplayTest, ModesSetByKeysHoldInTheWrittenDocumentByTheClassifier) {
  // Ctrl+A then Shift+G (G²), then a drag of knot 11: every interior joint of curve 1 measures G ≥ 2, or
  // the editor said why not.
  const ProcessResult r = replay(script(R"({"key": "Ctrl+A"}, {"key": "Shift+G"}, {"down": [500.5, 250.5]},
      {"move": [520.5, 240.5]}, {"move": [530.5, 235.5]}, {"up": [530.5, 235.5]})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(path("out.json"));
  std::stringstream ss;
  ss << in.rdbuf();
  auto doc = continuum::core::parseDocument(ss.str());
  ASSERT_TRUE(doc.ok()) << doc.error().message;
  const bool degraded = r.err.find("cannot hold") != std::string::npos;
  for (const auto& joint : continuum::core::classifyJoints(continuum::core::toSpline(doc->curves[0]))) {
    EXPECT_GE(joint.C, 0);
    if (!degraded) {
      EXPECT_GE(joint.G, 2) << "joint " << joint.index << "\n" << r.err;
    }
  }
  for (const auto& k : doc->curves[0].knots) EXPECT_EQ(k.mode, continuum::core::KnotMode::G2);
}

TEST_F(ReplayTest, ABoxSelectionMovesManyKnotsTogether) {
  // A box from pixel (150, 180) to (560, 320) holds knots 10 (200, 300) and 11 (500, 250), not 12 (600, 400).
  const ProcessResult r = replay(script(R"({"down": [150.5, 180.5]}, {"move": [300.5, 250.5]},
      {"move": [560.5, 320.5]}, {"up": [560.5, 320.5]}, {"down": [200.5, 300.5]}, {"move": [210.5, 300.5]},
      {"move": [230.5, 290.5]}, {"up": [230.5, 290.5]})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json doc = written();
  // Knot 10 went from (-2, 0) to the pointer; knot 11 by the same offset; knot 12 stayed.
  const double dx = worldX(230.5) + 2.0, dy = worldY(290.5);
  EXPECT_NEAR(knotOf(doc, 10)["p"][0].get<double>(), -2.0 + dx, 1e-12);
  EXPECT_NEAR(knotOf(doc, 11)["p"][0].get<double>(), 1.0 + dx, 1e-12);
  EXPECT_NEAR(knotOf(doc, 11)["p"][1].get<double>(), 0.5 + dy, 1e-12);
  EXPECT_EQ(knotOf(doc, 12)["p"][0].get<double>(), 2.0);
  EXPECT_NE(r.err.find("Move 2 knots"), std::string::npos) << r.err;
}

TEST_F(ReplayTest, ZoomingOutAsFarAsItGoesStillSavesAndATinyWaitRuns) {
  // 200 wheel notches out, a jump of 1e15 notches, and a wait too short for a float: the view stays within
  // what a document stores (±1e15), so the document is written, and nothing aborts.
  std::string events;
  for (int i = 0; i < 200; ++i) events += R"({"wheel": [400, 300], "dy": -1}, )";
  events += R"({"wheel": [400, 300], "dy": -1e15}, {"wait": 1e-50})";
  const ProcessResult r = replay(script(events));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const json doc = written();
  for (const char* k : {"x0", "y0", "x1", "y1"}) EXPECT_LE(std::abs(doc["view"][k].get<double>()), 1e15) << k;
  // A script view at the limit, widened for the window's aspect ratio, is kept within it too.
  const ProcessResult wide = replay(R"({"format": "continuum-events", "version": 1, "size": [800, 600],
      "view": [-1e15, -1e15, 1e15, 1e15], "events": [{"move": [10, 10]}]})");
  ASSERT_EQ(wide.exitCode, 0) << wide.err;
}

TEST_F(ReplayTest, CtrlSSavesTheEditedDocumentOverItsOwnFile) {
  const ProcessResult r = replay(script(R"({"down": [500.5, 250.5]}, {"move": [540.5, 230.5]},
      {"up": [540.5, 230.5]}, {"key": "Ctrl+S"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("Saved doc.continuum.json"), std::string::npos) << r.err;
  std::ifstream in(path("doc.continuum.json"));
  std::stringstream ss;
  ss << in.rdbuf();
  const json saved = json::parse(ss.str());
  EXPECT_NEAR(knotOf(saved, 11)["p"][0].get<double>(), worldX(540.5), 1e-12);
}

TEST_F(ReplayTest, AnImportIsSavedAsANewDocumentNeverOverItsInput) {
  const std::string points = R"({"points": [[0, 0], [0.5, 0.3], [1, 0], [1.5, 0.3]]})";
  write("points.json", points);
  auto run = [&](const std::string& name) {
    // Ctrl+S on an import asks for a name; its field takes the keyboard one frame after the dialog opens
    // (the wait), starts selected, so typing replaces it; Enter saves.
    write("events.json", R"({"format": "continuum-events", "version": 1, "events": [{"key": "Ctrl+S"},
        {"wait": 0.1}, {"text": ")" +
                             name + R"("}, {"key": "Enter"}, {"key": "Escape"}]})");
    return runProcess(kExe, {"replay", path("points.json"), path("events.json"), "-o", path("out.json")});
  };
  ProcessResult r = run(path("points.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("imported from"), std::string::npos) << r.err;
  std::ifstream original(path("points.json"));
  std::stringstream ss;
  ss << original.rdbuf();
  EXPECT_EQ(ss.str(), points);  // The input is never written over.
  // The same file by another spelling is refused too.
  r = run(dir_.path().string() + "/./points.json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("imported from"), std::string::npos) << r.err;
  std::ifstream again(path("points.json"));
  std::stringstream ss2;
  ss2 << again.rdbuf();
  EXPECT_EQ(ss2.str(), points);
  r = run(path("mine.continuum.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("Saved mine.continuum.json"), std::string::npos) << r.err;
  auto saved = continuum::core::loadDocument(path("mine.continuum.json"));
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  EXPECT_EQ(saved->curves.size(), 1u);
  EXPECT_EQ(saved->curves[0].knots.size(), 4u);
}

// ---- Every menu action that has a shortcut, by its key (the menus call the same actions) ----

TEST_F(ReplayTest, EditMenuKeysUndoRedoSelectAllAndDelete) {
  // Click knot 11, Delete; Ctrl+Z brings it back, Ctrl+Shift+Z deletes it again, Ctrl+Z, Ctrl+Y again.
  ProcessResult r = replay(script(R"({"down": [500.5, 250.5]}, {"up": [500.5, 250.5]}, {"key": "Delete"},
      {"key": "Ctrl+Z"}, {"key": "Ctrl+Shift+Z"}, {"key": "Ctrl+Z"}, {"key": "Ctrl+Y"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  json doc = written();
  ASSERT_EQ(doc["curves"][0]["knots"].size(), 2u) << r.err;
  EXPECT_EQ(doc["curves"][0]["knots"][1]["id"], 12);
  // Ctrl+A selects every knot: Shift+C then makes all of them C⁰; Escape deselects, so Shift+S does nothing.
  r = replay(script(R"({"key": "Ctrl+A"}, {"key": "Shift+C"}, {"key": "Escape"}, {"key": "Shift+S"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  doc = written();
  for (const json& c : doc["curves"])
    for (const json& k : c["knots"]) EXPECT_EQ(k["mode"], "c0") << "knot " << k["id"];
}

TEST_F(ReplayTest, KnotMenuKeysStepTheSelectionBreakJoinAndClose) {
  // Tab steps from knot 10 to 11, Shift+Tab back to 10 and Tab again to 11: Shift+S makes 11 G¹.
  ProcessResult r = replay(script(R"({"down": [200.5, 300.5]}, {"up": [200.5, 300.5]}, {"key": "Tab"},
      {"key": "Shift+Tab"}, {"key": "Tab"}, {"key": "Shift+S"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  json doc = written();
  EXPECT_EQ(knotOf(doc, 11)["mode"], "g1");
  EXPECT_EQ(knotOf(doc, 10)["mode"], "c1");
  // Shift+B at knot 11 cuts curve 1 in two: three curves.
  r = replay(script(R"({"down": [500.5, 250.5]}, {"up": [500.5, 250.5]}, {"key": "Shift+B"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(written()["curves"].size(), 3u) << r.err;
  // Knot 12 (end of curve 1) and knot 20 (start of curve 2) selected, Shift+J joins them: one curve.
  r = replay(script(R"({"down": [600.5, 400.5]}, {"up": [600.5, 400.5]},
      {"down": [100.5, 50.5], "mods": "shift"}, {"up": [100.5, 50.5], "mods": "shift"}, {"key": "Shift+J"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  doc = written();
  ASSERT_EQ(doc["curves"].size(), 1u) << r.err;
  EXPECT_EQ(doc["curves"][0]["knots"].size(), 5u);
  // Alt+C closes the selected knot's curve.
  r = replay(script(R"({"down": [500.5, 250.5]}, {"up": [500.5, 250.5]}, {"key": "Alt+C"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  doc = written();
  EXPECT_EQ(doc["curves"][0]["closed"], true);
  EXPECT_EQ(doc["curves"][1]["closed"], false);
}

TEST_F(ReplayTest, CurveAndViewMenuKeysCombZoomFitPlotAndPanels) {
  // Ctrl+K turns every comb on (nothing selected). '=' zooms in by 1.25, '-' out again; the written view
  // is the canvas's.
  ProcessResult r = replay(script(R"({"move": [400.5, 300.5]}, {"key": "Ctrl+K"}, {"text": "="})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  json doc = written();
  for (const json& c : doc["curves"]) EXPECT_EQ(c["comb"]["on"], true);
  auto width = [](const json& d) { return d["view"]["x1"].get<double>() - d["view"]["x0"].get<double>(); };
  EXPECT_NEAR(width(doc), 8.0 / 1.25, 1e-9);
  // Shift+0 is 100 %: 1 unit = 100 px, so the 800-pixel canvas shows 8 units.
  r = replay(script(R"({"move": [400.5, 300.5]}, {"text": "="}, {"text": "="}, {"key": "Shift+0"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NEAR(width(written()), 8.0, 1e-9);
  // Shift+1 (and Home) fit all: every knot inside the view, which is smaller than the starting one.
  for (const char* key : {"Shift+1", "Home"}) {
    r = replay(script(std::string(R"({"text": "-"}, {"text": "-"}, {"key": ")") + key + R"("})"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    doc = written();
    const json& v = doc["view"];
    EXPECT_LT(width(doc), 8.0) << key;
    for (const json& c : doc["curves"]) {
      for (const json& k : c["knots"]) {
        EXPECT_GT(k["p"][0].get<double>(), v["x0"].get<double>()) << key;
        EXPECT_LT(k["p"][0].get<double>(), v["x1"].get<double>()) << key;
        EXPECT_GT(k["p"][1].get<double>(), v["y0"].get<double>()) << key;
        EXPECT_LT(k["p"][1].get<double>(), v["y1"].get<double>()) << key;
      }
    }
  }
  // Shift+2 fits the selection: knot 20 at (-3, 2.5) with its handle, far smaller than the whole.
  r = replay(script(R"({"down": [100.5, 50.5]}, {"up": [100.5, 50.5]}, {"key": "Shift+2"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  doc = written();
  EXPECT_LT(width(doc), 2.0);
  EXPECT_LT(doc["view"]["x0"].get<double>(), -3.0);
  EXPECT_GT(doc["view"]["x1"].get<double>(), -2.8);
  // Ctrl+Shift+K shows the curvature plot, F5 the panels, '#' turns the grid off and '%' snapping on.
  r = replay(script(R"({"key": "Ctrl+Shift+K"}, {"key": "F5"}, {"text": "#"}, {"text": "%"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* said : {"Curvature plot shown", "Panels shown", "Grid off", "Snapping to the grid on"})
    EXPECT_NE(r.err.find(said), std::string::npos) << said << " in: " << r.err;
}

TEST_F(ReplayTest, FileMenuKeysNewAndExportPng) {
  // Ctrl+N on a clean document: an empty one at once.
  ProcessResult r = replay(script(R"({"key": "Ctrl+N"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(written()["curves"].size(), 0u) << r.err;
  // With unsaved changes Ctrl+N asks; Escape keeps the document.
  r = replay(script(R"({"key": "Ctrl+A"}, {"key": "Shift+C"}, {"key": "Ctrl+N"}, {"wait": 0.1}, {"key": "Escape"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(written()["curves"].size(), 2u) << r.err;
  // Ctrl+Shift+E writes the canvas: the same pixels as the canvas itself (a shot in presentation mode, the
  // view filling the window), which is what `render --editor-style` draws.
  const std::string png = path("export.png");
  r = replay(script(R"({"shot": "canvas.png"}, {"key": "Ctrl+Shift+E"}, {"wait": 0.1}, {"text": ")" + png +
                    R"("}, {"key": "Enter"})"),
             {"--shots", path("shots")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("Exported export.png (800\u00d7600)"), std::string::npos) << r.err;
  auto exported = continuum::render::readPng(png);
  auto canvas = continuum::render::readPng(path("shots/canvas.png"));
  ASSERT_TRUE(exported.ok() && canvas.ok()) << r.err;
  ASSERT_EQ(exported->width, 800);
  ASSERT_EQ(exported->height, 600);
  // Same scene and renderer; the editor's frame and the render verb's differ only where a vertex rounds
  // differently: a few levels on a small fraction of the pixels (issue 4's measurement).
  long total = 0;
  int worst = 0;
  for (int y = 0; y < 600; ++y)
    for (int x = 0; x < 800; ++x)
      for (int ch = 0; ch < 3; ++ch) {
        const int d = std::abs(exported->at(x, y)[ch] - canvas->at(x, y)[ch]);
        worst = std::max(worst, d);
        total += d;
      }
  EXPECT_LE(worst, 4);
  EXPECT_LT(static_cast<double>(total) / (800.0 * 600 * 3), 0.05);
}

TEST_F(ReplayTest, SaveAsAndExportNeverWriteOverAnotherKindOfFileAndAskBeforeReplacing) {
  auto contents = [&](const std::string& name) {
    std::ifstream in(path(name), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  const std::string original = contents("doc.continuum.json");
  auto dialog = [&](const std::string& key, const std::string& name, int enters) {
    std::string events = R"({"key": "Ctrl+A"}, {"key": "Shift+C"}, {"key": ")" + key + R"("}, {"wait": 0.1},
        {"text": ")" + path(name) +
                         R"("})";
    // The field takes the keyboard again a frame after the question: a wait before each further Enter.
    for (int i = 0; i < enters; ++i)
      events += i == 0 ? R"(, {"key": "Enter"})" : R"(, {"wait": 0.1}, {"key": "Enter"})";
    events += R"(, {"key": "Escape"})";
    return replay(script(events));
  };
  // Export PNG onto the document itself: refused, the document untouched.
  ProcessResult r = dialog("Ctrl+Shift+E", "doc.continuum.json", 2);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("is not a PNG"), std::string::npos) << r.err;
  EXPECT_EQ(contents("doc.continuum.json"), original);
  // Save as onto a file that is not a document: refused.
  write("notes.txt", "my notes");
  r = dialog("Ctrl+Shift+S", "notes.txt", 2);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("is not a Continuum document"), std::string::npos) << r.err;
  EXPECT_EQ(contents("notes.txt"), "my notes");
  // Save as onto another document: the first Enter asks, so nothing is written yet; a second one replaces it.
  write("other.continuum.json", original);
  r = dialog("Ctrl+Shift+S", "other.continuum.json", 1);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(contents("other.continuum.json"), original) << r.err;
  r = dialog("Ctrl+Shift+S", "other.continuum.json", 2);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("Saved other.continuum.json"), std::string::npos) << r.err;
  auto saved = continuum::core::loadDocument(path("other.continuum.json"));
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  EXPECT_EQ(saved->curves[0].knots[1].mode, continuum::core::KnotMode::C0);
}

TEST_F(ReplayTest, TheLectureKeysStepThroughTheFiguresInOrder) {
  const std::string examples = CONTINUUM_EXAMPLES_DIR;
  auto captionOf = [&](const std::string& file) {
    auto doc = continuum::core::loadDocument(examples + "/" + file);
    EXPECT_TRUE(doc.ok()) << file;
    return doc.ok() ? doc->caption : std::string();
  };
  auto run = [&](const std::string& events) {
    write("events.json", R"({"format": "continuum-events", "version": 1, "events": [)" + events + "]}");
    return runProcess(
        kExe, {"replay", examples + "/lecture-continuity.continuum.json", path("events.json"), "-o", path("out.json")});
  };
  // From the first figure, Ctrl+PageDown opens the second (the joint rules), twice the third.
  ProcessResult r = run(R"({"key": "Ctrl+PageDown"})");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(written()["caption"], captionOf("joint-modes.continuum.json")) << r.err;
  r = run(R"({"key": "Ctrl+PageDown"}, {"key": "Ctrl+PageDown"})");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(written()["caption"], captionOf("c1-unequal.continuum.json")) << r.err;
  // Ctrl+PageUp goes back, and not before the first.
  r = run(R"({"key": "Ctrl+PageDown"}, {"key": "Ctrl+PageUp"}, {"key": "Ctrl+PageUp"})");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(written()["caption"], captionOf("lecture-continuity.continuum.json")) << r.err;
  // A figure opens as a copy: the bundled file is never written (Ctrl+S asks for a name instead).
  const std::string before = captionOf("joint-modes.continuum.json");
  r = run(R"({"key": "Ctrl+PageDown"}, {"key": "Ctrl+A"}, {"key": "Shift+C"}, {"key": "Ctrl+S"}, {"key": "Escape"})");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto bundled = continuum::core::loadDocument(examples + "/joint-modes.continuum.json");
  ASSERT_TRUE(bundled.ok());
  bool notAllC0 = false;
  for (const auto& k : bundled->curves[0].knots) notAllC0 = notAllC0 || k.mode != continuum::core::KnotMode::C0;
  EXPECT_TRUE(notAllC0) << "the bundled example was written over";
  EXPECT_EQ(bundled->caption, before);
}

// A cursor step that would pass a joint stops on it: on the bundled joint-modes example (one curve, knots at
// t = 0 ... 6, its cursor stored at the G² joint t = 4), '{' steps back by 6/20 = 0.3: 3.7, 3.4, 3.1, then the
// C¹ joint at exactly 3 rather than 2.8; '[' (0.03) from 3 goes to 2.97; ']' back onto 3 exactly, '}' from
// there to 3.3.
TEST_F(ReplayTest, CursorStepsStopOnTheJoints) {
  const std::string example = std::string(CONTINUUM_EXAMPLES_DIR) + "/joint-modes.continuum.json";
  const auto run = [&](const std::string& keys) {
    write("events.json", script(keys));
    const ProcessResult r = runProcess(kExe, {"replay", example, path("events.json"), "-o", path("out.json")});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return written()["overlays"]["t"].get<double>();
  };
  EXPECT_NEAR(run(R"({"text": "{"}, {"text": "{"}, {"text": "{"})"), 3.1, 1e-12) << "no joint yet";
  EXPECT_EQ(run(R"({"text": "{"}, {"text": "{"}, {"text": "{"}, {"text": "{"})"), 3.0);
  EXPECT_NEAR(run(R"({"text": "{"}, {"text": "{"}, {"text": "{"}, {"text": "{"}, {"text": "["})"), 2.97, 1e-12);
  EXPECT_EQ(run(R"({"text": "{"}, {"text": "{"}, {"text": "{"}, {"text": "{"}, {"text": "["}, {"text": "]"})"), 3.0);
  EXPECT_NEAR(run(R"({"text": "{"}, {"text": "{"}, {"text": "{"}, {"text": "{"}, {"text": "}"})"), 3.3, 1e-12);
}

// Issue 13: the overlay toggles and the parameter cursor, by key, as stored in the written document.
TEST_F(ReplayTest, OverlayKeysAndTheParameterCursorAreStoredInTheDocument) {
  // Knot 11 selected: Ctrl+1 puts the particle on its curve (1, t 0 ... 2) at its start; Ctrl+2, 3, 5, 6 and 7
  // the other overlays; Ctrl+4 the construction at knot 11. Then ']' steps 1/200 of the range, '}' 1/20.
  ProcessResult r = replay(script(R"({"down": [500.5, 250.5]}, {"up": [500.5, 250.5]}, {"key": "Ctrl+1"},
      {"key": "Ctrl+2"}, {"key": "Ctrl+3"}, {"key": "Ctrl+4"}, {"key": "Ctrl+5"}, {"key": "Ctrl+6"},
      {"key": "Ctrl+7"}, {"text": "]"}, {"text": "]"}, {"text": "}"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  json doc = written();
  const json& o = doc["overlays"];
  EXPECT_EQ(o["curve"], 1);
  EXPECT_EQ(o["particle"], true);
  EXPECT_EQ(o["decasteljau"], true);
  EXPECT_EQ(o["hodograph"], true);
  EXPECT_EQ(o["construction"], 11);
  EXPECT_EQ(o["parameterizations"], true);
  EXPECT_EQ(o["influence"], true);
  EXPECT_EQ(o["plots"]["speed"], true);
  EXPECT_EQ(o["plots"]["curvature"], true);
  EXPECT_EQ(o["plots"]["arc_length"], true);
  EXPECT_NEAR(o["t"].get<double>(), 2.0 * (0.005 + 0.005 + 0.05), 1e-12);
  // '[' and '{' step back, and not before the start of an open curve.
  r = replay(script(R"({"down": [500.5, 250.5]}, {"up": [500.5, 250.5]}, {"key": "Ctrl+1"}, {"text": "}"},
      {"text": "["}, {"text": "{"}, {"text": "{"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(written()["overlays"]["t"].get<double>(), 0.0);
  // Ctrl+P plays: 30 frames of 1/60 s at speed 1 move the cursor 0.5 s / 8 s of the range.
  std::string frames;
  for (int i = 0; i < 30; ++i) frames += R"(, {"wait": 0.016666666666666666})";
  r = replay(script(R"({"down": [500.5, 250.5]}, {"up": [500.5, 250.5]}, {"key": "Ctrl+P"})" + frames +
                    R"(, {"key": "Ctrl+P"}, {"wait": 1})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  doc = written();
  EXPECT_EQ(doc["overlays"]["particle"], true) << "Ctrl+P turns the particle on";
  // The key's own frame and the pause's count too: 32 frames of 1/60 s (the pause stops before its frame's step).
  const double t = doc["overlays"]["t"].get<double>();
  EXPECT_GT(t, 2.0 * 30.0 / 60.0 / 8.0 - 1e-9);
  EXPECT_LT(t, 2.0 * 33.0 / 60.0 / 8.0);
  // Again: toggles off.
  r = replay(script(R"({"key": "Ctrl+1"}, {"key": "Ctrl+1"}, {"key": "Ctrl+7"}, {"key": "Ctrl+7"})"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  doc = written();
  EXPECT_EQ(doc["overlays"]["particle"], false);
  EXPECT_EQ(doc["overlays"]["plots"]["speed"], false);
}

}  // namespace
