// The editor's pure pieces, without a GL context: the command line, the layout, the canvas's palette and
// scene. (The View is tested with the renderer, tests/render/view_tests.cpp; the executable's exits that never
// open a display with the other verbs, tests/cli/test_editor_cli.cpp.)
#include <cstddef>
#include <iterator>
#include <string>
#include <utility>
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

// The frame-time benchmark's testing aids (tests/scripts/bench_frames.sh).
TEST(EditorOptions, NaiveCanvasAndFrameLog) {
  auto none = parse({});
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->naiveCanvas);
  EXPECT_FALSE(none->frameLog);
  auto o = parse({"doc.json", "--naive-canvas", "--frame-log", "-frames.log"});
  ASSERT_TRUE(o.ok()) << o.error().message;
  EXPECT_TRUE(o->naiveCanvas);
  EXPECT_EQ(*o->frameLog, "-frames.log");
  EXPECT_EQ(*parse({"--frame-log=f.log"})->frameLog, "f.log");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--naive-canvas=yes"}, "--naive-canvas takes no value"},
      {{"--frame-log"}, "--frame-log needs a value"},
      {{"--frame-log="}, "--frame-log needs a file name"},
  };
  for (const auto& [args, expected] : cases) {
    auto e = parse(args);
    ASSERT_FALSE(e.ok()) << args.front();
    EXPECT_NE(e.error().message.find(expected), std::string::npos) << e.error().message;
  }
}

// ---- Layout ----

TEST(Layout, PanelsOnTheRightAndBottomCanvasTheRest) {
  const app::UiMetrics m{1.0f};
  const app::Layout l = app::computeLayout(1200, 800, false, m);
  const double top = app::kBaseMenuBarHeight + app::kBaseToolbarHeight;
  EXPECT_EQ(l.topBar, (ScreenRect{0, 0, 1200, top}));
  EXPECT_EQ(l.canvas, (ScreenRect{0, top, 1200 - app::kBasePanelWidth, 800 - app::kBaseStatusBarHeight - top}));
  EXPECT_EQ(l.panel.x, l.canvas.width);
  EXPECT_EQ(l.panel.y, top);
  EXPECT_EQ(l.panel.x + l.panel.width, 1200.0);
  EXPECT_EQ(l.statusBar.y, l.canvas.y + l.canvas.height);
  EXPECT_EQ(l.statusBar.y + l.statusBar.height, 800.0);
  EXPECT_EQ(l.plot.height, 0.0);
  // The curvature plot takes the bottom of the canvas's column.
  const app::Layout withPlot = app::computeLayout(1200, 800, false, m, 1);
  EXPECT_EQ(withPlot.plot.height, app::kBasePlotHeight);
  EXPECT_EQ(withPlot.plot.y, withPlot.canvas.y + withPlot.canvas.height);
  EXPECT_EQ(withPlot.plot.y + withPlot.plot.height, withPlot.statusBar.y);
  EXPECT_EQ(withPlot.plot.width, withPlot.canvas.width);
  // Three stacked plots take more, never more than half the height between the bars.
  const app::Layout stacked = app::computeLayout(1200, 800, false, m, 3);
  EXPECT_GT(stacked.plot.height, withPlot.plot.height);
  EXPECT_LE(stacked.plot.height, 0.5 * (stacked.statusBar.y - stacked.topBar.height) + 0.5);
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
  o.uiScale = 2.0f;
  const render::Scene at2 = app::buildScene(d, o);
  EXPECT_TRUE(at1.grid.on);
  ASSERT_EQ(at1.curves.size(), 1u);
  EXPECT_EQ(at1.curves[0].colour, render::parseHexColour("#1f3a93"));
  // The document's stroke width at UI scale 1, twice that at 2 (the lecture hall's UI scale grows strokes too).
  EXPECT_EQ(at1.curves[0].widthPx, static_cast<float>(c.style.width));
  EXPECT_EQ(at2.curves[0].widthPx, 2.0f * at1.curves[0].widthPx);
  // Without editor style (the render verb's flags) the UI scale leaves widths alone.
  o.editorStyle = false;
  o.knots = true;
  EXPECT_EQ(app::buildScene(d, o).curves[0].widthPx, o.strokeWidthPx);
  o.editorStyle = true;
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

}  // namespace
}  // namespace continuum
