// The editor's pure pieces, without a GL context: the View (world <-> screen), the command line, the
// layout, the canvas's palette and scene; and the executable's exits that never open a display (--help, usage errors).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/options.hpp"
#include "app/scene_builder.hpp"
#include "app/ui_style.hpp"
#include "render/view.hpp"

namespace continuum {
namespace {

using core::Vec2;
using render::ScreenRect;
using render::View;

core::Box<2> box(double x0, double y0, double x1, double y1) {
  core::Box<2> b;
  b.add(Vec2{x0, y0});
  b.add(Vec2{x1, y1});
  return b;
}

// ---- View ----

TEST(View, FittingMapsTheRectangleOntoTheCanvasExactly) {
  // Same aspect ratio: world x0 -> screen 0, x1 -> W, y1 -> top, y0 -> bottom (FORMAT.md's pixel convention).
  const View v = View::fitting(box(-1.5, -1.0, 1.5, 1.0), ScreenRect{0, 0, 1200, 800});
  EXPECT_DOUBLE_EQ(v.scale(), 400.0);
  EXPECT_DOUBLE_EQ(v.toScreen({-1.5, 1.0}).x, 0.0);
  EXPECT_DOUBLE_EQ(v.toScreen({-1.5, 1.0}).y, 0.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.5, -1.0}).x, 1200.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.5, -1.0}).y, 800.0);
  // Pixel column c covers x in [x0 + c (x1 - x0) / W, ...]: its centre maps to c + 0.5.
  const double c = 37.0;
  EXPECT_NEAR(v.toScreen({-1.5 + (c + 0.5) * 3.0 / 1200.0, 0.0}).x, c + 0.5, 1e-9);
}

TEST(View, FittingEnlargesOneAxisAboutTheCentre) {
  // A square world rectangle on a wide canvas: y fills, x is enlarged about the centre.
  const ScreenRect canvas{100, 50, 800, 400};
  const View v = View::fitting(box(0.0, 0.0, 2.0, 2.0), canvas);
  EXPECT_DOUBLE_EQ(v.scale(), 200.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.0, 1.0}).x, 500.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.0, 1.0}).y, 250.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.0, 2.0}).y, 50.0);   // top edge of the canvas
  EXPECT_DOUBLE_EQ(v.toScreen({1.0, 0.0}).y, 450.0);  // bottom edge
  const core::Box<2> visible = v.visibleWorld();
  EXPECT_DOUBLE_EQ(visible.lo.x, -1.0);
  EXPECT_DOUBLE_EQ(visible.hi.x, 3.0);
  EXPECT_DOUBLE_EQ(visible.lo.y, 0.0);
  EXPECT_DOUBLE_EQ(visible.hi.y, 2.0);
}

TEST(View, DegenerateBoxesKeepAFiniteScale) {
  const ScreenRect canvas{0, 0, 400, 300};
  EXPECT_DOUBLE_EQ(View::fitting(box(0.0, 1.0, 4.0, 1.0), canvas).scale(), 100.0);  // a horizontal segment
  EXPECT_DOUBLE_EQ(View::fitting(box(2.0, 2.0, 2.0, 2.0), canvas).scale(), View::kPixelsPerUnitAt100);
  EXPECT_DOUBLE_EQ(View::fitting(core::Box<2>{}, canvas).scale(), View::kPixelsPerUnitAt100);
}

TEST(View, ScreenAndWorldRoundTrip) {
  const View v(ScreenRect{10, 20, 640, 480}, {3.25, -7.5}, 123.0);
  for (const Vec2 w : {Vec2{0, 0}, Vec2{3.25, -7.5}, Vec2{-100.125, 42.5}}) {
    const Vec2 back = v.toWorld(v.toScreen(w));
    EXPECT_NEAR(back.x, w.x, 1e-12 * (1 + std::abs(w.x)));
    EXPECT_NEAR(back.y, w.y, 1e-12 * (1 + std::abs(w.y)));
  }
  // y up in the world is y down on screen.
  EXPECT_LT(v.toScreen({3.25, 0.0}).y, v.toScreen({3.25, -1.0}).y);
}

TEST(View, ZoomAtKeepsThePointUnderTheCursor) {
  View v(ScreenRect{0, 0, 800, 600}, {0.0, 0.0}, 100.0);
  const Vec2 cursor{612.0, 77.0};
  const Vec2 before = v.toWorld(cursor);
  v.zoomAt(cursor, 1.2);
  EXPECT_DOUBLE_EQ(v.scale(), 120.0);
  const Vec2 after = v.toWorld(cursor);
  EXPECT_NEAR(after.x, before.x, 1e-12);
  EXPECT_NEAR(after.y, before.y, 1e-12);
  v.zoomAt(cursor, 1e30);
  EXPECT_DOUBLE_EQ(v.scale(), View::kMaxScale);
  v.zoomAt(cursor, 1e-40);
  EXPECT_DOUBLE_EQ(v.scale(), View::kMinScale);
}

TEST(View, PanMovesThePictureWithTheDrag) {
  View v(ScreenRect{0, 0, 800, 600}, {1.0, 1.0}, 50.0);
  const Vec2 p = v.toScreen({2.0, 3.0});
  v.panBy({30.0, -20.0});
  const Vec2 q = v.toScreen({2.0, 3.0});
  EXPECT_NEAR(q.x - p.x, 30.0, 1e-12);
  EXPECT_NEAR(q.y - p.y, -20.0, 1e-12);
}

TEST(View, SetCanvasKeepsCentreAndScale) {
  View v(ScreenRect{0, 0, 800, 600}, {1.0, 2.0}, 50.0);
  v.setCanvas(ScreenRect{0, 0, 1200, 800});
  EXPECT_EQ(v.centre(), (Vec2{1.0, 2.0}));
  EXPECT_DOUBLE_EQ(v.scale(), 50.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.0, 2.0}).x, 600.0);
}

// ---- Command line ----

core::Result<app::EditorOptions> parse(std::vector<std::string> args) {
  return app::parseEditorOptions(args);
}

TEST(EditorOptions, Defaults) {
  auto o = parse({});
  ASSERT_TRUE(o.ok());
  EXPECT_FALSE(o->document);
  EXPECT_EQ(o->size, (render::Size{1200, 800}));
  EXPECT_FALSE(o->view);
  EXPECT_FALSE(o->presentation);
  EXPECT_FALSE(o->offscreenPng);
}

TEST(EditorOptions, ValuesMayBeginWithAMinusAndUseEquals) {
  auto o = parse({"doc.json", "--view", "-1.5,-1,1.5,1", "--size=640x480", "--presentation"});
  ASSERT_TRUE(o.ok()) << o.error().message;
  EXPECT_EQ(*o->document, "doc.json");
  EXPECT_EQ(*o->view, (core::WorldRect{-1.5, -1.0, 1.5, 1.0}));
  EXPECT_EQ(o->size, (render::Size{640, 480}));
  EXPECT_TRUE(o->presentation);
  auto e = parse({"--view=-2,-1e-3,2e0,1", "--offscreen", "-out.png"});
  ASSERT_TRUE(e.ok()) << e.error().message;
  EXPECT_EQ(*e->view, (core::WorldRect{-2.0, -1e-3, 2.0, 1.0}));
  EXPECT_EQ(*e->offscreenPng, "-out.png");
}

TEST(EditorOptions, DashIsStandardInputAndDoubleDashEndsOptions) {
  auto o = parse({"-"});
  ASSERT_TRUE(o.ok());
  EXPECT_EQ(*o->document, "-");
  auto d = parse({"--size", "10x10", "--", "--size"});
  ASSERT_TRUE(d.ok()) << d.error().message;
  EXPECT_EQ(*d->document, "--size");
  EXPECT_EQ(d->size, (render::Size{10, 10}));
}

TEST(EditorOptions, UsageErrorsNameTheProblem) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--bogus"}, "unknown option --bogus"},
      {{"-x"}, "unknown option -x"},
      {{"--size"}, "--size needs a value"},
      {{"--size", "800"}, "--size wants WxH"},
      {{"--size", "0x600"}, "--size wants WxH"},
      {{"--size", "800x-6"}, "--size wants WxH"},
      {{"--view", "1,2,3"}, "--view wants four"},
      {{"--view", "0,0,1,nan"}, "--view wants four finite numbers"},
      {{"--view", "0,0,1e16,1"}, "--view wants four finite numbers"},
      {{"--view", "1,0,0,1"}, "x0 < x1 and y0 < y1"},
      {{"--presentation=yes"}, "--presentation takes no value"},
      {{"a.json", "b.json"}, "more than one document"},
  };
  for (const auto& [args, expected] : cases) {
    auto o = parse(args);
    ASSERT_FALSE(o.ok()) << args.front();
    EXPECT_EQ(o.error().message.rfind("continuum: ", 0), 0u) << o.error().message;
    EXPECT_NE(o.error().message.find(expected), std::string::npos) << o.error().message;
  }
}

// ---- Layout ----

TEST(Layout, PanelsOnTheRightAndBottomCanvasTheRest) {
  const app::UiMetrics m{1.0f};
  const app::Layout l = app::computeLayout(1200, 800, false, m);
  EXPECT_EQ(l.canvas, (ScreenRect{0, 0, 1200 - app::kBasePanelWidth, 800 - app::kBaseStatusBarHeight}));
  EXPECT_EQ(l.panel.x, l.canvas.width);
  EXPECT_EQ(l.panel.x + l.panel.width, 1200.0);
  EXPECT_EQ(l.statusBar.y, l.canvas.height);
  EXPECT_EQ(l.statusBar.y + l.statusBar.height, 800.0);
  const app::Layout p = app::computeLayout(1200, 800, true, m);
  EXPECT_EQ(p.canvas, (ScreenRect{0, 0, 1200, 800}));
  EXPECT_EQ(p.panel.width, 0.0);
  // A small window keeps at least about half of it for the canvas.
  const app::Layout small = app::computeLayout(400, 300, false, app::UiMetrics{2.0f});
  EXPECT_GE(small.canvas.width, 0.5 * 400);
}

// ---- The canvas's palette and scene (app/scene_builder.hpp), which the legend shares ----

TEST(Palette, EveryKnotModeHasItsOwnShapeAndColour) {
  constexpr core::KnotMode kModes[] = {core::KnotMode::C0, core::KnotMode::G1, core::KnotMode::C1, core::KnotMode::G2,
                                       core::KnotMode::C2};
  for (std::size_t i = 0; i < std::size(kModes); ++i) {
    const app::ModeStyle a = app::modeStyle(kModes[i]);
    EXPECT_NE(a.shape, render::GlyphShape::HandleDot) << a.label;
    EXPECT_EQ(std::string(a.label).rfind(a.symbol, 0), 0u) << "the label begins with the symbol: " << a.label;
    for (std::size_t j = i + 1; j < std::size(kModes); ++j) {
      const app::ModeStyle b = app::modeStyle(kModes[j]);
      EXPECT_NE(a.shape, b.shape) << a.label << " / " << b.label;
      EXPECT_FALSE(a.fill == b.fill) << a.label << " / " << b.label;
    }
  }
}

TEST(EditorScene, KnotGlyphsUseThePaletteAndGrowWithTheUiScale) {
  core::Document d;
  core::Curve c;
  c.id = 1;
  c.style.color = "#1f3a93";
  c.style.width = 3.0;
  for (int i = 0; i < 3; ++i) {
    core::Knot k;
    k.id = 10 + i;
    k.t = double(i);
    k.p = Vec2{double(i), 0.0};
    k.in = k.p - Vec2{0.25, 0.0};
    k.out = k.p + Vec2{0.25, 0.0};
    k.mode = i == 1 ? core::KnotMode::G1 : core::KnotMode::C0;
    c.knots.push_back(k);
  }
  d.curves.push_back(c);
  app::SceneOptions o;
  o.editorStyle = true;
  const render::Scene at1 = app::buildScene(d, o);
  o.glyphScale = 2.0f;
  const render::Scene at2 = app::buildScene(d, o);
  EXPECT_TRUE(at1.grid.on);
  ASSERT_EQ(at1.curves.size(), 1u);
  EXPECT_EQ(at1.curves[0].colour, render::parseHexColour("#1f3a93"));
  EXPECT_EQ(at2.curves[0].widthPx, at1.curves[0].widthPx) << "stroke widths are the document's, not scaled";
  ASSERT_EQ(at1.glyphs.size(), at2.glyphs.size());
  int knots = 0;
  for (std::size_t i = 0; i < at1.glyphs.size(); ++i) {
    const render::Glyph& g = at1.glyphs[i];
    EXPECT_EQ(at2.glyphs[i].sizePx, 2.0f * g.sizePx);
    if (g.shape == render::GlyphShape::HandleDot) continue;
    ++knots;
    const core::KnotMode mode = g.position.x == 1.0 ? core::KnotMode::G1 : core::KnotMode::C0;
    EXPECT_EQ(g.shape, app::modeStyle(mode).shape);
    EXPECT_EQ(g.fill, app::modeStyle(mode).fill);
    EXPECT_EQ(g.outline, app::kKnotGlyphOutline);
    EXPECT_EQ(g.sizePx, app::kKnotGlyphSizePx);
  }
  EXPECT_EQ(knots, 3);
}

// ---- The executable, without a display ----

struct ProcessResult {
  int code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// Runs the executable with DISPLAY and WAYLAND_DISPLAY unset, so that touching GLFW would fail.
ProcessResult runContinuum(const std::string& args, const std::string& name) {
  const std::string base = std::string(CONTINUUM_GL_OUTPUT_DIR) + "/" + name;
  const std::string command = "env -u DISPLAY -u WAYLAND_DISPLAY '" + std::string(CONTINUUM_EXE) + "' " + args +
                              " > '" + base + ".out' 2> '" + base + ".err' < /dev/null";
  const int status = std::system(command.c_str());
  ProcessResult run;
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(base + ".out");
  run.err = slurp(base + ".err");
  return run;
}

TEST(Executable, HelpPrintsTheEditorOptionsAndExitsZero) {
  const ProcessResult r = runContinuum("--help", "help");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("--size WxH"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--presentation"), std::string::npos);
  EXPECT_NE(r.out.find("--offscreen"), std::string::npos);
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST(Executable, UnknownOptionIsAUsageError) {
  const ProcessResult r = runContinuum("--bogus", "bogus");
  EXPECT_EQ(r.code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(r.err.rfind("continuum: unknown option --bogus", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(Executable, BadViewIsAUsageErrorBeforeAnyWindow) {
  const ProcessResult r = runContinuum("--view 1,1,0,0", "badview");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("x0 < x1"), std::string::npos) << r.err;
}

TEST(Executable, NoDisplayIsAnEnvironmentError) {
  // Without a display the window cannot open: exit 1 with a message, never a crash.
  const ProcessResult r = runContinuum("", "nodisplay");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("continuum: ", 0), 0u) << r.err;
}

}  // namespace
}  // namespace continuum
