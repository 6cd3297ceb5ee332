// The editor rendered offscreen (OSMesa): the `--offscreen` path of the real executable, and the shared
// frame code driven in-process with scripted input, at pixel ratio 1 and 2. The canvas is drawn by the
// scene renderer from app::buildScene, the panels by ImGui over it. Pixels are checked where the View
// arithmetic says things are: the stroke colour near points of each curve, knot glyphs in their mode's
// colour, the panel colour inside the panels, the legend in the palette's colours, the canvas background
// and grid away from the curves.
//
// When no offscreen GL context can be made the program exits 77 (ctest: skipped) with the reason on
// stderr, or fails when CI=true (tests/support/skip_or_fail.hpp). Rendered PNGs are kept in CONTINUUM_APP_OUTPUT_DIR
// for a look.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <tuple>

#include <gtest/gtest.h>
#include <imgui.h>

#include "app/editor.hpp"
#include "app/offscreen.hpp"
#include "app/scene_builder.hpp"
#include "app/ui_style.hpp"
#include "core/bezier.hpp"
#include "core/io/document_io.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/scene.hpp"
#include "render/view.hpp"
#include "run_process.hpp"
#include "skip_or_fail.hpp"

namespace continuum {
namespace {

using core::Vec2;
using render::Image;
using render::Rgb;

const std::string kDataDir = CONTINUUM_APP_TEST_DATA_DIR;
const std::string kOutputDir = CONTINUUM_APP_OUTPUT_DIR;
const std::string kTwoCurves = kDataDir + "/two-curves.continuum.json";
const std::string kExample = std::string(CONTINUUM_EXAMPLES_DIR) + "/lecture-continuity.continuum.json";

// Antialiased strokes blend into the background; a pixel on the stroke's centre line of a >= 2 px stroke
// keeps its colour within this per-channel difference (measured: under 20 on llvmpipe).
constexpr int kStrokeTolerance = 40;
// A stroke of width w lies within w/2 + 1 px of the curve; the search radius adds the rounding of the
// sample point to a pixel.
constexpr int kStrokeSearchRadius = 3;

Rgb toRgb(render::Rgba c) {
  const auto channel = [](float v) {
    return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return Rgb{channel(c.r), channel(c.g), channel(c.b)};
}

// A curve's colour as the canvas draws it (the scene builder reads the style with render::parseHexColour).
Rgb curveColour(const core::Curve& c) {
  return toRgb(render::parseHexColour(c.style.color.c_str()));
}

int channelDelta(Rgb a, Rgb b) {
  int d = 0;
  for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(int(a[i]) - int(b[i])));
  return d;
}

bool hasColourNear(const Image& image, Vec2 screen, int radius, Rgb colour, int tolerance) {
  const int cx = static_cast<int>(std::floor(screen.x));
  const int cy = static_cast<int>(std::floor(screen.y));
  for (int y = cy - radius; y <= cy + radius; ++y) {
    for (int x = cx - radius; x <= cx + radius; ++x) {
      if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
      if (channelDelta(image.at(x, y), colour) <= tolerance) return true;
    }
  }
  return false;
}

// Fraction of the pixels in [x0, x1) x [y0, y1) within `tolerance` of `colour`.
double fraction(const Image& image, int x0, int y0, int x1, int y1, Rgb colour, int tolerance = 0) {
  int hits = 0;
  int all = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      ++all;
      if (channelDelta(image.at(x, y), colour) <= tolerance) ++hits;
    }
  }
  return all == 0 ? 0.0 : static_cast<double>(hits) / all;
}

std::string describe(Rgb c) {
  std::ostringstream s;
  s << "rgb(" << int(c[0]) << ", " << int(c[1]) << ", " << int(c[2]) << ")";
  return s.str();
}

core::Box<2> toBox(const core::WorldRect& r) {
  core::Box<2> b;
  b.add(Vec2{r.x0, r.y0});
  b.add(Vec2{r.x1, r.y1});
  return b;
}

core::Document load(const std::string& path) {
  auto d = core::loadDocument(path);
  EXPECT_TRUE(d.ok()) << (d.ok() ? "" : d.error().message);
  return d.ok() ? *d : core::Document{};
}

// Points on the curves (segment midpoints and quarter points), in world units, with the curve's colour.
struct CurvePoint {
  Vec2 world;
  Rgb colour;
  std::int64_t curve;
};

std::vector<CurvePoint> curvePoints(const core::Document& d) {
  std::vector<CurvePoint> points;
  for (const core::Curve& c : d.curves) {
    const Rgb colour = curveColour(c);
    for (const core::Bezier2& segment : core::toSpline(c).segments) {
      for (double u : {0.25, 0.5, 0.75}) points.push_back({core::evaluate(segment, u), colour, c.id});
    }
  }
  return points;
}

// Every sampled curve point inside the canvas (with a margin) shows its stroke colour nearby. `ratio`:
// framebuffer pixels per screen coordinate (the View's unit).
void expectCurvesDrawn(const Image& image, const core::Document& d, const render::View& view, double ratio = 1.0) {
  int checked = 0;
  const render::ScreenRect& c = view.canvas();
  for (const CurvePoint& p : curvePoints(d)) {
    const Vec2 screen = view.toScreen(p.world);
    if (screen.x < c.x + 6 || screen.y < c.y + 6 || screen.x > c.x + c.width - 6 || screen.y > c.y + c.height - 6)
      continue;
    const Vec2 s = ratio * screen;
    ++checked;
    EXPECT_TRUE(hasColourNear(image, s, kStrokeSearchRadius, p.colour, kStrokeTolerance))
        << "curve " << p.curve << ": no pixel within " << kStrokeTolerance << " of " << describe(p.colour) << " within "
        << kStrokeSearchRadius << " px of screen (" << s.x << ", " << s.y << ") = world (" << p.world.x << ", "
        << p.world.y << "); pixel there is " << describe(image.at(int(s.x), int(s.y)));
  }
  EXPECT_GE(checked, 6) << "too few curve points inside the canvas to test";
}

// The top-left 40 x 40 px of the canvas: the scene's background and light grid lines only (the renderer's
// grid of the editor-style scene), no curve colour.
void expectBackgroundAtCanvasCorner(const Image& image, const core::Document& d, const render::View& view) {
  app::SceneOptions editorStyle;
  editorStyle.editorStyle = true;
  const render::Scene scene = app::buildScene(d, editorStyle);
  const Rgb background = toRgb(scene.background);
  ASSERT_EQ(background, app::colours::kCanvas) << "the canvas's white is the theme's kCanvas";
  const render::ScreenRect& c = view.canvas();
  const int x0 = int(c.x) + 2, y0 = int(c.y) + 2, x1 = x0 + 40, y1 = y0 + 40;
  for (const CurvePoint& p : curvePoints(d)) {
    const Vec2 s = view.toScreen(p.world);
    ASSERT_FALSE(s.x > x0 - 20 && s.x < x1 + 20 && s.y > y0 - 20 && s.y < y1 + 20)
        << "test data: a curve passes near the canvas corner used for the background check";
  }
  // Grid lines are at most as dark as the major grid colour; between them the canvas is bare; and there
  // are grid lines (the corner is 40 px, the minor spacing about 25 px).
  const int gridDelta = channelDelta(toRgb(scene.grid.major), background);
  EXPECT_EQ(fraction(image, x0, y0, x1, y1, background, gridDelta), 1.0)
      << "canvas corner has pixels darker than the major grid lines " << describe(toRgb(scene.grid.major));
  const double bare = fraction(image, x0, y0, x1, y1, background);
  EXPECT_GE(bare, 0.5) << "canvas corner is not mostly " << describe(background) << "; pixel (" << x0 << ", " << y0
                       << ") is " << describe(image.at(x0, y0));
  EXPECT_LT(bare, 1.0) << "no grid line in the canvas corner";
  for (const core::Curve& curve : d.curves) {
    EXPECT_EQ(fraction(image, x0, y0, x1, y1, curveColour(curve), kStrokeTolerance), 0.0);
  }
}

// The panels' left padding column and the status bar's left padding show the panel colour. `ratio` as above.
void expectPanels(const Image& image, const app::Layout& layout, double ratio = 1.0) {
  const int px = int(ratio * layout.panel.x) + 3;
  const int py0 = int(ratio * layout.panel.y) + 4, py1 = int(ratio * (layout.panel.y + layout.panel.height)) - 4;
  EXPECT_GE(fraction(image, px, py0, px + 2, py1, app::colours::kPanel), 0.9)
      << "side panel's left padding at x = " << px << " is not " << describe(app::colours::kPanel) << "; pixel (" << px
      << ", " << (py0 + py1) / 2 << ") is " << describe(image.at(px, (py0 + py1) / 2));
  const int sy = int(ratio * (layout.statusBar.y + 0.5 * layout.statusBar.height));
  EXPECT_EQ(image.at(int(ratio * layout.statusBar.x) + 3, sy), app::colours::kPanel) << "status bar";
  // The panel starts where the canvas ends: a pixel just left of it is canvas, not panel.
  const int cx = int(ratio * (layout.canvas.x + layout.canvas.width)) - 3;
  const double canvasColumn = fraction(image, cx, py0, cx + 1, py1, app::colours::kPanel);
  EXPECT_LT(canvasColumn, 0.1) << "panel colour left of the panel (x = " << cx << ")";
}

struct ProcessResult {
  int code = -1;
  std::string err;
};

ProcessResult runContinuum(const std::string& args, const std::string& name) {
  const std::string errPath = kOutputDir + "/" + name + ".err";
  // (Built by appending: GCC 12's -Wrestrict misfires on "literal" + std::string.)
  std::string command = "'";
  command += CONTINUUM_EXE;
  command += "' " + args + " 2> '" + errPath + "' < /dev/null";
  const int status = std::system(command.c_str());
  ProcessResult run;
  run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream f(errPath);
  std::stringstream s;
  s << f.rdbuf();
  run.err = s.str();
  return run;
}

Image renderWithExecutable(const std::string& doc, const std::string& extra, const std::string& name, int w, int h) {
  const std::string png = kOutputDir + "/" + name + ".png";
  std::remove(png.c_str());
  const ProcessResult r = runContinuum(
      "'" + doc + "' --offscreen '" + png + "' --size " + std::to_string(w) + "x" + std::to_string(h) + " " + extra,
      name);
  EXPECT_EQ(r.code, 0) << r.err;
  auto image = render::readPng(png);
  EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error().message);
  return image.ok() ? *image : Image{};
}

// ---- The executable's --offscreen path ----

TEST(OffscreenExecutable, DrawsCurvesPanelsAndBackgroundWhereTheViewSays) {
  // 1200x800: the toolbar fits in one row (in a narrower window it wraps, and the canvas starts lower).
  const Image image = renderWithExecutable(kTwoCurves, "", "offscreen_two_curves", 1200, 800);
  ASSERT_EQ(image.width, 1200);
  ASSERT_EQ(image.height, 800);
  const core::Document d = load(kTwoCurves);
  const app::Layout layout = app::computeLayout(1200, 800, false, app::UiMetrics{1.0f});
  const render::View view = render::View::fitting(toBox(d.view), layout.canvas);
  expectCurvesDrawn(image, d, view);
  expectBackgroundAtCanvasCorner(image, d, view);
  expectPanels(image, layout);
  // Knot glyphs: each knot's glyph shows its mode's colour within its radius (a ring's centre is white).
  int knots = 0;
  for (const core::Curve& curve : d.curves) {
    for (const core::Knot& knot : curve.knots) {
      const Vec2 at = view.toScreen(knot.p);
      if (!layout.canvas.contains(at)) continue;
      ++knots;
      const Rgb fill = toRgb(app::modeStyle(knot.mode).fill);
      EXPECT_TRUE(hasColourNear(image, at, int(0.4 * app::kKnotGlyphSizePx), fill, 10))
          << "knot " << knot.id << ": no " << describe(fill) << " at its glyph; pixel is "
          << describe(image.at(int(at.x), int(at.y)));
    }
  }
  EXPECT_GE(knots, 4);
  // The legend in the side panel shows every mode's colour from the same palette.
  const render::ScreenRect& panel = layout.panel;
  for (core::KnotMode mode :
       {core::KnotMode::C0, core::KnotMode::G1, core::KnotMode::C1, core::KnotMode::G2, core::KnotMode::C2}) {
    const Rgb fill = toRgb(app::modeStyle(mode).fill);
    EXPECT_GT(fraction(image, int(panel.x), int(panel.y), int(panel.x + panel.width), int(panel.y + 0.5 * panel.height),
                       fill, 10),
              0.0)
        << "legend: no " << app::modeStyle(mode).label << " colour " << describe(fill) << " in the panel's top half";
  }
}

TEST(OffscreenExecutable, ViewOptionAndPresentationFillTheWholeWindow) {
  const Image image = renderWithExecutable(kTwoCurves, "--presentation --view=-1.75,-1.25,1.75,1.5",
                                           "offscreen_presentation", 800, 600);
  ASSERT_EQ(image.width, 800);
  const core::Document d = load(kTwoCurves);
  const app::Layout layout = app::computeLayout(800, 600, true, app::UiMetrics{1.0f});
  const render::View view = render::View::fitting(toBox({-1.75, -1.25, 1.75, 1.5}), layout.canvas);
  expectCurvesDrawn(image, d, view);
  expectBackgroundAtCanvasCorner(image, d, view);
  // No panels: the right and bottom edges, where they would be, are canvas.
  EXPECT_LT(fraction(image, 795, 10, 797, 590, app::colours::kPanel), 0.05);
  EXPECT_LT(fraction(image, 10, 590, 790, 592, app::colours::kPanel), 0.05);
}

TEST(OffscreenExecutable, ExampleDocumentRenders) {
  const Image image = renderWithExecutable(kExample, "", "offscreen_example", 1200, 800);
  ASSERT_EQ(image.width, 1200);
  ASSERT_EQ(image.height, 800);
  const core::Document d = load(kExample);
  const app::Layout layout = app::computeLayout(1200, 800, false, app::UiMetrics{1.0f});
  expectCurvesDrawn(image, d, render::View::fitting(toBox(d.view), layout.canvas));
  expectPanels(image, layout);
}

// Issue 4: the same code draws the canvas into the window, `--offscreen` and `render --editor-style`. The
// editor's canvas equals the render verb's picture of the same document and view at the canvas's size.
TEST(OffscreenExecutable, CanvasIsWhatRenderEditorStyleDraws) {
  // Same renderer and scene; only the framebuffer size differs, which changes how each vertex rounds when
  // mapped to clip space: measured max 2 levels on about 0.1 % of the pixels (llvmpipe).
  constexpr int kMaxDelta = 4;
  constexpr double kMeanDelta = 0.02;
  const app::Layout layout = app::computeLayout(1200, 800, false, app::UiMetrics{1.0f});
  const int w = int(layout.canvas.width), h = int(layout.canvas.height);
  const int top = int(layout.canvas.y);
  // The example without its caption, which the editor draws over the canvas and the render verb does not.
  auto example = core::loadDocument(kExample);
  ASSERT_TRUE(example.ok()) << example.error().message;
  example->caption.clear();
  const std::string uncaptioned = kOutputDir + "/example_without_caption.continuum.json";
  ASSERT_TRUE(core::saveDocument(*example, uncaptioned).ok());
  const Image editor = renderWithExecutable(uncaptioned, "", "offscreen_example_canvas", 1200, 800);
  const std::string png = kOutputDir + "/render_editor_style.png";
  std::remove(png.c_str());
  const ProcessResult r = runContinuum("render '" + uncaptioned + "' --editor-style --size " + std::to_string(w) + "x" +
                                           std::to_string(h) + " -o '" + png + "'",
                                       "render_editor_style");
  ASSERT_EQ(r.code, 0) << r.err;
  auto verb = render::readPng(png);
  ASSERT_TRUE(verb.ok()) << verb.error().message;
  ASSERT_EQ(verb->width, w);
  ASSERT_EQ(verb->height, h);
  ASSERT_EQ(editor.width, 1200);
  int worst = 0, worstX = 0, worstY = 0;
  double sum = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int d = channelDelta(editor.at(x, y + top), verb->at(x, y));
      sum += d;
      if (d > worst) std::tie(worst, worstX, worstY) = std::tuple(d, x, y);
    }
  }
  const double mean = sum / (double(w) * h);
  std::cerr << "canvas vs render --editor-style: max delta " << worst << " (threshold " << kMaxDelta << "), mean "
            << mean << " (threshold " << kMeanDelta << ")\n";
  EXPECT_LE(worst, kMaxDelta) << "at (" << worstX << ", " << worstY << "): editor "
                              << describe(editor.at(worstX, worstY + top)) << ", render "
                              << describe(verb->at(worstX, worstY));
  EXPECT_LE(mean, kMeanDelta);
}

TEST(OffscreenExecutable, BrokenDocumentStartsEmptyWithAVisibleMessage) {
  const std::string png = kOutputDir + "/offscreen_broken.png";
  const ProcessResult r = runContinuum(
      "'" + kDataDir + "/broken.continuum.json' --offscreen '" + png + "' --size 800x600", "offscreen_broken");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("t does not increase"), std::string::npos) << r.err;
  auto image = render::readPng(png);
  ASSERT_TRUE(image.ok());
  const app::Layout layout = app::computeLayout(800, 600, false, app::UiMetrics{1.0f});
  expectPanels(*image, layout);
  // The message is drawn in the error colour on the status bar.
  const render::ScreenRect& s = layout.statusBar;
  EXPECT_GT(fraction(*image, int(s.x), int(s.y), int(s.x + s.width / 2), int(s.y + s.height), app::colours::kError, 30),
            0.005);
  // Nothing of the broken curve is drawn.
  const render::ScreenRect& c = layout.canvas;
  EXPECT_EQ(fraction(*image, int(c.x), int(c.y), int(c.x + c.width), int(c.y + c.height), Rgb{0x1f, 0x3a, 0x93}, 20),
            0.0);
}

TEST(OffscreenExecutable, MissingDocumentStartsEmpty) {
  const std::string png = kOutputDir + "/offscreen_missing.png";
  const ProcessResult r =
      runContinuum("'" + kDataDir + "/no-such-file.continuum.json' --offscreen '" + png + "'", "offscreen_missing");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("no-such-file"), std::string::npos) << r.err;
  auto image = render::readPng(png);
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->width, 1200);  // the default size
  EXPECT_EQ(image->height, 800);
}

TEST(OffscreenExecutable, UnwritableOutputIsAnEnvironmentError) {
  const ProcessResult r =
      runContinuum("'" + kTwoCurves + "' --offscreen /nonexistent-dir/out.png --size 64x64", "unwritable");
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("/nonexistent-dir/out.png"), std::string::npos) << r.err;
}

// ---- The shared frame code, in-process, driven by scripted input ----

class OffscreenEditorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto created = app::OffscreenEditor::create({800, 600});
    ASSERT_TRUE(created.ok()) << created.error().message;
    offscreen_ = std::move(created).value();
    std::istringstream noInput;
    ASSERT_TRUE(app::openDocument(editor(), kTwoCurves, noInput)) << editor().message().text;
    editor().requestView(editor().document().view);
    offscreen_->frame();
    offscreen_->frame();  // ImGui knows its windows (for hovering) from the second frame on.
  }

  app::Editor& editor() { return offscreen_->editor(); }

  void frameWithMouse(Vec2 at, float wheel = 0.0f) {
    offscreen_->frame([&](ImGuiIO& io) {
      io.MousePos = ImVec2(float(at.x), float(at.y));
      io.MouseWheel = wheel;
    });
  }

  std::unique_ptr<app::OffscreenEditor> offscreen_;
};

TEST_F(OffscreenEditorTest, WheelZoomsAtTheCursor) {
  const Vec2 cursor{150.0, 200.0};
  frameWithMouse(cursor);
  const render::View before = editor().view();
  frameWithMouse(cursor, 2.0f);
  const render::View after = editor().view();
  EXPECT_NEAR(after.scale(), before.scale() * app::Editor::kWheelZoomStep * app::Editor::kWheelZoomStep, 1e-9);
  const Vec2 a = before.toWorld(cursor), b = after.toWorld(cursor);
  EXPECT_NEAR(a.x, b.x, 1e-12);
  EXPECT_NEAR(a.y, b.y, 1e-12);
  offscreen_->frame();
  const Image image = offscreen_->read();
  EXPECT_TRUE(render::writePng(image, kOutputDir + "/inprocess_zoomed.png").ok());
  expectCurvesDrawn(image, editor().document(), editor().view());
}

TEST_F(OffscreenEditorTest, WheelOverThePanelDoesNotZoom) {
  const app::Layout& layout = editor().layout();
  const Vec2 overPanel{layout.panel.x + 0.5 * layout.panel.width, layout.panel.y + 40.0};
  frameWithMouse(overPanel);
  const double scale = editor().view().scale();
  frameWithMouse(overPanel, 3.0f);
  EXPECT_EQ(editor().view().scale(), scale);
}

TEST_F(OffscreenEditorTest, MiddleDragAndSpaceDragPan) {
  const render::View start = editor().view();
  const Vec2 from{200.0, 300.0};
  const Vec2 to{260.0, 250.0};
  offscreen_->frame([&](ImGuiIO& io) { io.MousePos = ImVec2(float(from.x), float(from.y)); });
  offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Middle] = true; });
  offscreen_->frame([&](ImGuiIO& io) { io.MousePos = ImVec2(float(to.x), float(to.y)); });
  EXPECT_TRUE(editor().interacting());
  offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Middle] = false; });
  EXPECT_FALSE(editor().interacting());
  // The world point that was under `from` is now under `to`.
  const Vec2 grabbed = start.toWorld(from);
  const Vec2 now = editor().view().toScreen(grabbed);
  EXPECT_NEAR(now.x, to.x, 1e-9);
  EXPECT_NEAR(now.y, to.y, 1e-9);

  // Space + left-drag does the same.
  const render::View second = editor().view();
  const int space = editor().keys().space;
  offscreen_->frame([&](ImGuiIO& io) { io.KeysDown[space] = true; });
  offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = true; });
  offscreen_->frame([&](ImGuiIO& io) { io.MousePos = ImVec2(float(from.x), float(from.y)); });
  offscreen_->frame([&](ImGuiIO& io) {
    io.MouseDown[ImGuiMouseButton_Left] = false;
    io.KeysDown[space] = false;
  });
  const Vec2 back = editor().view().toScreen(second.toWorld(to));
  EXPECT_NEAR(back.x, from.x, 1e-9);
  EXPECT_NEAR(back.y, from.y, 1e-9);

  // A left drag without Space does not pan.
  const render::View third = editor().view();
  offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = true; });
  offscreen_->frame([&](ImGuiIO& io) { io.MousePos = ImVec2(float(to.x), float(to.y)); });
  offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = false; });
  EXPECT_EQ(editor().view().centre(), third.centre());
}

TEST_F(OffscreenEditorTest, KeysToggleZoomFitAndQuit) {
  const app::KeyCodes& k = editor().keys();
  // F5: presentation mode hides the panels; the canvas is the whole window and the view keeps its scale.
  const double scale = editor().view().scale();
  editor().keyPressed({k.f5, {}, false});
  offscreen_->frame();
  EXPECT_TRUE(editor().presentation());
  EXPECT_EQ(editor().layout().canvas, (render::ScreenRect{0, 0, 800, 600}));
  EXPECT_EQ(editor().view().scale(), scale);
  offscreen_->frame();
  const Image presentation = offscreen_->read();
  EXPECT_TRUE(render::writePng(presentation, kOutputDir + "/inprocess_presentation.png").ok());
  EXPECT_LT(fraction(presentation, 795, 10, 797, 590, app::colours::kPanel), 0.05);
  expectCurvesDrawn(presentation, editor().document(), editor().view());

  // `=` typed with the cursor away from the canvas zooms about the canvas centre; `-` undoes it.
  offscreen_->frame([](ImGuiIO& io) { io.AddInputCharacter('='); });
  EXPECT_NEAR(editor().view().scale(), scale * app::Editor::kKeyZoomStep, 1e-9);
  offscreen_->frame([](ImGuiIO& io) { io.AddInputCharacter('-'); });
  EXPECT_NEAR(editor().view().scale(), scale, 1e-9);

  // Shift+0: 100 %. Home: fit all, every knot inside the canvas.
  editor().keyPressed({k.digit0, {.shift = true}, false});
  offscreen_->frame();
  EXPECT_DOUBLE_EQ(editor().view().scale(), render::View::kPixelsPerUnitAt100);
  editor().keyPressed({k.home, {}, false});
  offscreen_->frame();
  offscreen_->frame();
  const render::ScreenRect& canvas = editor().layout().canvas;
  for (const core::Curve& c : editor().document().curves) {
    for (const core::Knot& knot : c.knots) {
      EXPECT_TRUE(canvas.contains(editor().view().toScreen(knot.p))) << "knot " << knot.id;
    }
  }

  // F5 again shows the panels; Ctrl+Q asks to quit.
  editor().keyPressed({k.f5, {}, false});
  offscreen_->frame();
  EXPECT_FALSE(editor().presentation());
  EXPECT_FALSE(editor().quitRequested());
  editor().keyPressed({k.q, {.ctrl = true}, false});
  offscreen_->frame();
  EXPECT_TRUE(editor().quitRequested());
}

TEST_F(OffscreenEditorTest, QuittingWithUnsavedChangesAsksAndUndoingBackMakesItClean) {
  const app::KeyCodes& k = editor().keys();
  const core::Knot first = editor().document().curves[0].knots[0];
  const Vec2 at = editor().view().toScreen(first.p);
  // A drag of the first knot: the document has unsaved changes, and the title says so.
  offscreen_->frame([&](ImGuiIO& io) { io.MousePos = ImVec2(float(at.x), float(at.y)); });
  offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = true; });
  offscreen_->frame([&](ImGuiIO& io) { io.MousePos = ImVec2(float(at.x + 30), float(at.y + 20)); });
  offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = false; });
  ASSERT_NE(editor().document().curves[0].knots[0].p, first.p);
  EXPECT_NE(editor().title().find('*'), std::string::npos) << editor().title();
  // Ctrl+Q asks instead of quitting.
  editor().keyPressed({k.q, {.ctrl = true}, false});
  offscreen_->frame();
  EXPECT_FALSE(editor().quitRequested());
  EXPECT_TRUE(editor().askingToQuit());
  offscreen_->frame([&](ImGuiIO& io) { io.KeysDown[k.escape] = true; });  // Cancel.
  offscreen_->frame([&](ImGuiIO& io) { io.KeysDown[k.escape] = false; });
  EXPECT_FALSE(editor().askingToQuit());
  EXPECT_FALSE(editor().quitRequested());
  // Undo back to the opened state: clean again, so Ctrl+Q quits at once.
  editor().keyPressed({*k.code("Z"), {.ctrl = true}, false});
  offscreen_->frame();
  EXPECT_EQ(editor().document().curves[0].knots[0].p, first.p);
  EXPECT_EQ(editor().title().find('*'), std::string::npos) << editor().title();
  editor().keyPressed({k.q, {.ctrl = true}, false});
  offscreen_->frame();
  EXPECT_TRUE(editor().quitRequested());
}

// The knot inspector: a field typed into and left with Enter is one edit, one undo entry.
TEST_F(OffscreenEditorTest, KnotInspectorFieldsAreOneUndoStepEach) {
  const app::KeyCodes& k = editor().keys();
  const core::Curve curve = editor().document().curves[0];
  ASSERT_GE(curve.knots.size(), 3u);
  const core::Knot knot = curve.knots[1];
  editor().controller().select({knot.id});
  offscreen_->frame();
  offscreen_->frame();
  const int enter = *k.code("Enter");
  // Clicks the field (its text is selected), types `text` a frame later, then Enter.
  auto type = [&](const std::string& field, const std::string& text) {
    const auto& fields = editor().inspectorFields();
    auto it = fields.find(field);
    ASSERT_NE(it, fields.end()) << "no field " << field;
    // Below the panel's fold: the wheel over the panel scrolls it into sight, as a user would.
    const render::ScreenRect panel = editor().layout().panel;
    for (int i = 0; i < 20 && it->second.y + it->second.height > panel.y + panel.height; ++i) {
      frameWithMouse(panel.centre(), -1.0f);
      it = editor().inspectorFields().find(field);
      ASSERT_NE(it, editor().inspectorFields().end());
    }
    const Vec2 at = it->second.centre();
    offscreen_->frame([&](ImGuiIO& io) { io.MousePos = ImVec2(float(at.x), float(at.y)); });
    offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = true; });
    offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = false; });
    offscreen_->frame([&](ImGuiIO& io) {
      for (char c : text) io.AddInputCharacter(static_cast<unsigned>(c));
    });
    offscreen_->frame([&](ImGuiIO& io) { io.KeysDown[enter] = true; });
    offscreen_->frame([&](ImGuiIO& io) { io.KeysDown[enter] = false; });
    offscreen_->frame();
  };
  const std::size_t entries = editor().controller().history().size();
  type("x", "0.25");
  const core::Knot moved = editor().document().curves[0].knots[1];
  EXPECT_EQ(moved.p.x, 0.25);
  EXPECT_EQ(moved.p.y, knot.p.y);
  EXPECT_EQ(editor().controller().history().size(), entries + 1);
  EXPECT_EQ(editor().controller().history().undoLabel(), "Set x");
  // The out handle's length: the handle keeps its direction and lies that far from the knot.
  type("out r", "0.5");
  const core::Knot longer = editor().document().curves[0].knots[1];
  const Vec2 d = longer.out - longer.p, d0 = moved.out - moved.p;
  EXPECT_NEAR(std::hypot(d.x, d.y), 0.5, 1e-12);
  EXPECT_NEAR(std::atan2(d.y, d.x), std::atan2(d0.y, d0.x), 1e-12);
  EXPECT_EQ(editor().controller().history().size(), entries + 2);
  // The interval after the knot: the next knot's t moves, this one's stays.
  if (curve.kind == core::CurveKind::Handles) {
    type("\u0394 after", "2");
    const core::Curve& c = editor().document().curves[0];
    EXPECT_EQ(c.knots[1].t, knot.t);
    EXPECT_NEAR(c.knots[2].t - c.knots[1].t, 2.0, 1e-12);
    EXPECT_EQ(editor().controller().history().size(), entries + 3);
  }
  // What is not a number within the documents' range is refused with a message, and nothing changes: beyond
  // a double, a decimal comma (never read as "15"), hexadecimal, letters.
  const core::Document before = editor().document();
  for (const char* text : {"1e999", "1,5", "0x10", "abc"}) {
    type("y", text);
    EXPECT_EQ(editor().document(), before) << text;
    EXPECT_EQ(editor().message().severity, app::Severity::Error) << text << ": " << editor().message().text;
  }
  // Ctrl+Z undoes one field at a time: first the last edit.
  editor().keyPressed({*k.code("Z"), {.ctrl = true}, false});
  offscreen_->frame();
  EXPECT_EQ(editor().controller().history().position(), entries + (curve.kind == core::CurveKind::Handles ? 2 : 1));
}

// Files: a broken file opened from the editor changes nothing; opening with unsaved changes asks first.
TEST_F(OffscreenEditorTest, OpeningABrokenFileChangesNothingAndUnsavedChangesAsk) {
  const core::Document before = editor().document();
  editor().requestOpen(kDataDir + "/broken.continuum.json");
  offscreen_->frame();
  EXPECT_EQ(editor().document(), before);
  EXPECT_EQ(editor().message().severity, app::Severity::Error);
  EXPECT_NE(editor().message().text.find("Could not open"), std::string::npos) << editor().message().text;
  // An edit, then Open: the question, and Escape keeps the document.
  editor().controller().select({before.curves[0].knots[0].id});
  editor().keyPressed({*editor().keys().code("S"), {.shift = true}, false});
  offscreen_->frame();
  ASSERT_TRUE(editor().controller().dirty());
  const core::Document edited = editor().document();
  editor().requestOpen(kExample);
  offscreen_->frame();
  offscreen_->frame();
  EXPECT_TRUE(editor().askingToQuit());
  const int escape = editor().keys().escape;
  offscreen_->frame([&](ImGuiIO& io) { io.KeysDown[escape] = true; });
  offscreen_->frame([&](ImGuiIO& io) { io.KeysDown[escape] = false; });
  EXPECT_FALSE(editor().askingToQuit());
  EXPECT_EQ(editor().document(), edited);
  // Clean again (undo), Open goes ahead at once.
  editor().keyPressed({*editor().keys().code("Z"), {.ctrl = true}, false});
  offscreen_->frame();
  editor().requestOpen(kExample);
  offscreen_->frame();
  EXPECT_FALSE(editor().askingToQuit());
  EXPECT_EQ(editor().path(), kExample);
  EXPECT_FALSE(editor().document().caption.empty());
  EXPECT_FALSE(editor().imported());
  // An example opened as a copy (File > Open example): saving it asks for a name instead of writing over
  // the bundled file, and the bundled file's own name is refused.
  editor().requestOpen(kExample, true);
  offscreen_->frame();
  EXPECT_TRUE(editor().imported());
  EXPECT_FALSE(editor().saveTo(kExample));
  EXPECT_NE(editor().message().text.find("imported from"), std::string::npos) << editor().message().text;
}

// Issue 13: the parameter cursor's slider and a click on a plot move the cursor (stored in the document).
TEST_F(OffscreenEditorTest, TheSliderAndAPlotClickMoveTheParameterCursor) {
  const app::KeyCodes& k = editor().keys();
  const core::Curve curve = editor().document().curves[0];
  editor().controller().select({curve.knots[1].id});
  editor().keyPressed({*k.code("1"), {.ctrl = true}, false});  // The particle: the cursor on this curve.
  editor().keyPressed({*k.code("7"), {.ctrl = true}, false});  // The stacked plots, and the cursor's bar.
  offscreen_->frame();
  offscreen_->frame();
  offscreen_->frame();
  ASSERT_EQ(editor().document().overlays.curve, curve.id);
  const double t0 = curve.knots.front().t;
  const double t1 = curve.closed ? curve.tClose : curve.knots.back().t;
  auto click = [&](Vec2 at) {
    offscreen_->frame([&](ImGuiIO& io) { io.MousePos = ImVec2(float(at.x), float(at.y)); });
    offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = true; });
    offscreen_->frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = false; });
    offscreen_->frame();
  };
  const auto& fields = editor().inspectorFields();
  ASSERT_TRUE(fields.count("cursor t"));
  ASSERT_TRUE(fields.count("plot 1"));
  // Three quarters along the slider: t about three quarters of the way (the grab's width aside).
  const render::ScreenRect slider = fields.at("cursor t");
  click({slider.x + 0.75 * slider.width, slider.y + 0.5 * slider.height});
  EXPECT_NEAR(editor().document().overlays.t, t0 + 0.75 * (t1 - t0), 0.1 * (t1 - t0));
  // A quarter along the κ(t) plot (its frame leaves room for the axis labels): a quarter of the way along the
  // plot's abscissa, which spans both curves' t (the closed curve's, [0, 4], holds the other's, [0, 2]).
  const core::Curve& other = editor().document().curves[1];
  ASSERT_TRUE(other.closed);
  const double a0 = std::min(t0, other.knots.front().t), a1 = std::max(t1, other.tClose);
  const render::ScreenRect plot = editor().inspectorFields().at("plot 1");
  click({plot.x + 0.25 * plot.width, plot.y + 0.5 * plot.height});
  EXPECT_NEAR(editor().document().overlays.t, a0 + 0.25 * (a1 - a0), 0.15 * (a1 - a0));
  // Neither was an edit: nothing to undo, the document clean.
  EXPECT_FALSE(editor().controller().dirty());
}

// Issue 13 item 7: `continuum replay` drives the parameter cursor's slider by mouse. The slider's place comes
// from the editor's layout at the script's size (inspectorFields()' "cursor t": the slider and its label); its
// pixel mapping is ImGui 1.86's for a slider of doubles, worked out here: a grab of style.GrabMinSize, 2 px of
// padding at each end, the pointer floored to a whole pixel, t rounded to the format's 4 decimals.
TEST(ReplayByMouse, DraggingTheSliderAndClickingAPlotMoveTheCursor) {
  const std::string dir = kOutputDir + "/replay_by_mouse";
  std::filesystem::create_directories(dir);
  // Two curves (the second far away, t 0 ... 1); the particle on curve 1, t 0 ... 2, at t = 0, and the κ(t) plot
  // (the panel that holds the cursor's bar).
  const std::string doc = dir + "/doc.continuum.json";
  std::ofstream(doc) << R"({"format": "continuum-document", "version": 1,
 "view": {"x0": -4, "y0": -3, "x1": 4, "y1": 3},
 "curves": [
  {"id": 1, "closed": false, "kind": "handles", "knots": [
    {"id": 10, "p": [-2, 0], "in": [-2.3, 0], "out": [-1.7, 0], "t": 0, "mode": "c1"},
    {"id": 11, "p": [1, 0.5], "in": [0.7, 0.5], "out": [1.3, 0.5], "t": 1, "mode": "c1"},
    {"id": 12, "p": [2, -1], "in": [1.7, -1], "out": [2.3, -1], "t": 2, "mode": "c1"}]},
  {"id": 2, "closed": false, "kind": "handles", "knots": [
    {"id": 20, "p": [-3, 2.5], "in": [-3, 2.5], "out": [-2.8, 2.5], "t": 0, "mode": "c0"},
    {"id": 21, "p": [-2, 2.5], "in": [-2.2, 2.5], "out": [-2, 2.5], "t": 1, "mode": "c0"}]}],
 "overlays": {"curve": 1, "t": 0, "particle": true, "plots": {"curvature": true}}})";
  const double t0 = 0.0, t1 = 2.0;

  // Where the slider is at 1200 x 800, as replay lays the editor out (the same offscreen editor, UI scale 1).
  auto created = app::OffscreenEditor::create({1200, 800});
  ASSERT_TRUE(created.ok()) << created.error().message;
  std::unique_ptr<app::OffscreenEditor> offscreen = std::move(created).value();
  std::istringstream noInput;
  ASSERT_TRUE(app::openDocument(offscreen->editor(), doc, noInput)) << offscreen->editor().message().text;
  offscreen->frame();
  offscreen->frame();
  const auto& fields = offscreen->editor().inspectorFields();
  ASSERT_TRUE(fields.count("cursor t"));
  ASSERT_TRUE(fields.count("plot 0"));
  const render::ScreenRect item = fields.at("cursor t"), plot = fields.at("plot 0");
  // The item is the slider's frame, then ItemInnerSpacing.x, then its label "t".
  const ImGuiStyle& style = ImGui::GetStyle();
  const double frameX0 = item.x, frameX1 = item.x + item.width - style.ItemInnerSpacing.x - ImGui::CalcTextSize("t").x;
  const double grab = style.GrabMinSize, lo = frameX0 + 2.0 + 0.5 * grab, hi = frameX1 - 2.0 - 0.5 * grab;
  ASSERT_GT(hi - lo, 100.0);
  const double onePixel = (t1 - t0) / (hi - lo);
  auto tAt = [&](double x) {
    const double u = std::clamp((std::floor(x) - lo) / (hi - lo), 0.0, 1.0);
    return std::round((t0 + u * (t1 - t0)) * 1e4) / 1e4;
  };
  const double y = item.y + 0.5 * item.height;
  auto at = [](double x, double yy) {
    std::ostringstream s;
    s << "[" << x << ", " << yy << "]";
    return s.str();
  };
  auto replay = [&](const std::string& events) {
    const std::string script = dir + "/events.json";
    std::ofstream(script) << R"({"format": "continuum-events", "version": 1, "size": [1200, 800], "events": [)"
                          << events << "]}";
    const std::string out = dir + "/out.continuum.json";
    std::filesystem::remove(out);
    const test::ProcessResult r = test::runProcess(CONTINUUM_EXE, {"replay", doc, script, "-o", out, "--shots", dir});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    auto written = core::loadDocument(out);
    EXPECT_TRUE(written.ok());
    return written.ok() ? written.value().overlays.t : -1.0;
  };

  // Press a fifth along the slider, drag to seven tenths, let go there.
  const double x1 = std::floor(lo + 0.2 * (hi - lo)) + 0.5, x2 = std::floor(lo + 0.7 * (hi - lo)) + 0.5;
  const double dragged =
      replay("{\"move\": " + at(x1, y) + "}, {\"down\": " + at(x1, y) + "}, {\"move\": " + at(0.5 * (x1 + x2), y) +
             "}, {\"move\": " + at(x2, y) + "}, {\"up\": " + at(x2, y) + "}, {\"shot\": \"slider.png\"}");
  EXPECT_NEAR(dragged, tAt(x2), onePixel) << "slider " << lo << " ... " << hi;
  EXPECT_NEAR(dragged, t0 + 0.7 * (t1 - t0), 2.0 * onePixel);
  // A press alone on the slider's far left: its start.
  EXPECT_NEAR(replay("{\"move\": " + at(frameX0 + 1.5, y) + "}, {\"down\": " + at(frameX0 + 1.5, y) +
                     "}, {\"up\": " + at(frameX0 + 1.5, y) + "}"),
              t0, 1e-12);

  // A click on the κ(t) plot moves the cursor: a quarter and three quarters along it, about a quarter and three
  // quarters of the way (the frame leaves room for the axis labels; both curves' t lie in [0, 2]).
  const double py = plot.y + 0.6 * plot.height;
  for (double f : {0.25, 0.75}) {
    const double px = std::floor(plot.x + f * plot.width) + 0.5;
    const double t = replay("{\"move\": " + at(px, py) + "}, {\"down\": " + at(px, py) + "}, {\"up\": " + at(px, py) +
                            "}, {\"shot\": \"plot.png\"}");
    EXPECT_NEAR(t, t0 + f * (t1 - t0), 0.15 * (t1 - t0)) << "at " << f;
  }
}

TEST_F(OffscreenEditorTest, TheCanvasIsDrawnByTheSceneRenderer) {
  // The editor-style scene of the document, drawn in the renderer's two draw calls: every curve, and every
  // knot and handle glyph (all inside the document's view).
  const render::Scene& scene = editor().scene();
  EXPECT_EQ(scene.curves.size(), editor().document().curves.size());
  EXPECT_TRUE(scene.grid.on);
  const render::RenderStats& stats = offscreen_->renderer().stats();
  EXPECT_EQ(stats.drawCalls, 2);
  EXPECT_EQ(stats.geometry.glyphs, scene.glyphs.size());
  EXPECT_GT(stats.geometry.curvePoints, 0u);
  const Image image = offscreen_->read();
  expectCurvesDrawn(image, editor().document(), editor().view());
  expectBackgroundAtCanvasCorner(image, editor().document(), editor().view());
  expectPanels(image, editor().layout());
}

// A high-dpi window: screen coordinates (ImGui's, the View's) and a framebuffer of twice as many pixels.
TEST(OffscreenEditorHighDpi, PixelRatioTwoDrawsCanvasAndPanelsAtDoubleResolution) {
  constexpr double kRatio = 2.0;
  auto created = app::OffscreenEditor::create({600, 400}, kRatio);
  ASSERT_TRUE(created.ok()) << created.error().message;
  app::OffscreenEditor& offscreen = **created;
  ASSERT_EQ(offscreen.framebufferSize(), (render::Size{1200, 800}));
  std::istringstream noInput;
  ASSERT_TRUE(app::openDocument(offscreen.editor(), kTwoCurves, noInput));
  offscreen.editor().requestView(offscreen.editor().document().view);
  for (int i = 0; i < 3; ++i) offscreen.frame();
  const Image image = offscreen.read();
  EXPECT_TRUE(render::writePng(image, kOutputDir + "/inprocess_hidpi.png").ok());
  ASSERT_EQ(image.width, 1200);
  ASSERT_EQ(image.height, 800);
  const app::Editor& editor = offscreen.editor();
  EXPECT_EQ(editor.layout().canvas,
            app::computeLayout(600, 400, false, app::UiMetrics{1.0f}, false, editor.toolbarRows()).canvas);
  expectCurvesDrawn(image, editor.document(), editor.view(), kRatio);
  expectPanels(image, editor.layout(), kRatio);
  // Glyphs grow with the ratio: the C0 square (half side 0.41 size) covers a point 0.3 size off its centre
  // diagonally only when drawn at twice the size.
  const core::Knot& corner = editor.document().curves[0].knots[0];
  ASSERT_EQ(corner.mode, core::KnotMode::C0);
  const double off = 0.3 * app::kKnotGlyphSizePx * kRatio;
  const Vec2 inside = kRatio * editor.view().toScreen(corner.p) + Vec2{off, off};
  const Rgb fill = toRgb(app::modeStyle(core::KnotMode::C0).fill);
  EXPECT_TRUE(hasColourNear(image, inside, 1, fill, 10))
      << "no " << describe(fill) << " at framebuffer (" << inside.x << ", " << inside.y << "): pixel is "
      << describe(image.at(int(inside.x), int(inside.y)));
}

// Probes for an offscreen context before any test: none means skipped (exit 77), or failed under CI=true.
// Issue 12: every panel, menu and dialog once, in a tiny window and in a 4K one (no crash, no ImGui error),
// with the UI at 2x and the high-contrast theme too.
TEST(OffscreenEditorEverything, EveryPanelMenuAndDialogAtTinyAndHugeSizes) {
  for (const render::Size size : {render::Size{320, 240}, render::Size{3840, 2160}, render::Size{1200, 800}}) {
    SCOPED_TRACE(std::to_string(size.width) + "x" + std::to_string(size.height));
    auto created = app::OffscreenEditor::create(size);
    ASSERT_TRUE(created.ok()) << created.error().message;
    app::OffscreenEditor& offscreen = **created;
    app::Editor& editor = offscreen.editor();
    std::istringstream noInput;
    ASSERT_TRUE(app::openDocument(editor, kExample, noInput)) << editor.message().text;
    editor.requestView(editor.document().view);
    editor.setPlotShown(true);
    offscreen.frame();
    offscreen.frame();
    const app::KeyCodes& k = editor.keys();
    auto press = [&](const std::string& key, app::KeyMods mods = {}) {
      editor.keyPressed({*k.code(key), mods, false});
      offscreen.frame();
      offscreen.frame();
    };
    // Escape as ImGui sees it (menus and popups close), then as the editor sees it.
    auto closeWithEscape = [&]() {
      offscreen.frame([&](ImGuiIO& io) { io.KeysDown[k.escape] = true; });
      offscreen.frame([&](ImGuiIO& io) { io.KeysDown[k.escape] = false; });
    };
    auto click = [&](float x, float y) {
      offscreen.frame([&](ImGuiIO& io) { io.MousePos = ImVec2(x, y); });
      offscreen.frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = true; });
      offscreen.frame([&](ImGuiIO& io) { io.MouseDown[ImGuiMouseButton_Left] = false; });
    };
    // A knot selected, so the inspectors show their fields.
    editor.controller().select({editor.document().curves[0].knots[1].id});
    for (int styleRound = 0; styleRound < 2; ++styleRound) {
      if (styleRound == 1) editor.requestStyle({2.0f, app::Theme::HighContrast});
      offscreen.frame();
      const float scale = editor.metrics().scale;
      // Each tab of the side panel.
      for (app::Editor::PanelTab tab : {app::Editor::PanelTab::Knot, app::Editor::PanelTab::Curve,
                                        app::Editor::PanelTab::Continuity, app::Editor::PanelTab::View}) {
        editor.showPanelTab(tab);
        offscreen.frame();
        offscreen.frame();
      }
      // Each menu of the menu bar: clicked open along the bar, then the pointer runs down it (opening its
      // submenus by hovering); Escape closes it. A 4K frame costs a lot on llvmpipe: there only one menu.
      const render::ScreenRect bar = editor.layout().topBar;
      const float barY = static_cast<float>(bar.y) + 0.5f * editor.metrics().menuBarHeight();
      const float row = ImGui::GetFrameHeight();
      const float barEnd = size.width > 2000 ? 40.0f : std::min<float>(static_cast<float>(bar.width), 520.0f * scale);
      for (float x = 6.0f; x < barEnd; x += 30.0f * scale) {
        click(x, barY);
        for (float y = barY + row; y < std::min<float>(static_cast<float>(size.height), 16 * row); y += row) {
          offscreen.frame([&](ImGuiIO& io) { io.MousePos = ImVec2(x + 20.0f * scale, y); });
        }
        closeWithEscape();
        // In a tiny window a menu taller than the window covers the bar, so a click there can choose an
        // item (New, an example...): then start again from the example, answering any question.
        if (editor.askingToQuit()) closeWithEscape();
        if (editor.document().curves.size() != 2 || editor.controller().dirty()) {
          ASSERT_TRUE(app::openDocument(editor, kExample, noInput)) << editor.message().text;
          offscreen.frame();
        }
        editor.controller().select({editor.document().curves[0].knots[1].id});
      }
      // Every dialog, each closed by Escape: open, save as, export, help, the mode menu, and the
      // unsaved-changes question of quitting and of New.
      for (const auto& [key, mods] :
           std::vector<std::pair<std::string, app::KeyMods>>{{"O", {.ctrl = true}},
                                                             {"S", {.shift = true, .ctrl = true}},
                                                             {"E", {.shift = true, .ctrl = true}},
                                                             {"V", {}}}) {
        press(key, mods);
        offscreen.frame();
        closeWithEscape();
        EXPECT_FALSE(ImGui::GetIO().WantCaptureKeyboard) << "a dialog stayed open";
      }
      offscreen.frame([](ImGuiIO& io) { io.AddInputCharacter('?'); });
      offscreen.frame([](ImGuiIO& io) { io.AddInputCharacter('?'); });
      editor.controller().select({editor.document().curves[0].knots[1].id});
      const bool wasC0 = editor.document().curves[0].knots[1].mode == core::KnotMode::C0;
      press(wasC0 ? "S" : "C", {.shift = true});  // An edit: the document has unsaved changes.
      ASSERT_TRUE(editor.controller().dirty());
      press("Q", {.ctrl = true});
      EXPECT_TRUE(editor.askingToQuit());
      closeWithEscape();
      press("N", {.ctrl = true});
      EXPECT_TRUE(editor.askingToQuit());
      closeWithEscape();
      EXPECT_FALSE(editor.quitRequested());
      EXPECT_EQ(editor.document().curves.size(), 2u);
      press("Z", {.ctrl = true});
      // The plot hidden and shown again, presentation on and off.
      press("K", {.shift = true, .ctrl = true});
      press("K", {.shift = true, .ctrl = true});
      press("F5");
      press("F5");
      EXPECT_TRUE(offscreen.canvasStatus().ok());
    }
    EXPECT_EQ(editor.metrics().scale, 2.0f);
    EXPECT_EQ(editor.theme(), app::Theme::HighContrast);
    const Image last = offscreen.read();
    EXPECT_EQ(last.width, size.width);
    if (size.width == 1200) {
      EXPECT_TRUE(render::writePng(last, kOutputDir + "/everything_1200x800.png").ok());
    }
  }
}

}  // namespace
}  // namespace continuum

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  auto context = continuum::render::createOffscreenContext({16, 16});
  if (!context.ok()) return continuum::test::skipOrFail("app_offscreen_tests", context.error().message);
  context.value().reset();
  return RUN_ALL_TESTS();
}
