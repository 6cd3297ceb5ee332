// Pixel tests of the Renderer, rendered offscreen (OSMesa, llvmpipe) and read back: strokes keep the
// FORMAT.md contract (inked pixels within w/2 + 1 px of the true curve, pixels within w/2 - 1 px fully
// inked, no gaps along thin strokes) for lines and circles at several widths and zooms; glyph shapes and
// states are distinct; comb teeth, the grid and the canvas clip land where the View says; a 10^4-segment
// spline with its comb and 10^4 glyphs takes a handful of draw calls; a frame prepared on another thread and
// the OSMesa buffer read directly give the same pixels; one OSMesa context resized draws every size as a
// context made at that size. (Typical scenes are goldens of `continuum render`: tests/image/golden_tests.cpp.)
//
// These suites are named Gl*. Without an offscreen context each skips and the program exits 77 (ctest:
// skipped), with the reason on stderr; under CI=true they fail instead. RendererUpload needs no GL: the
// memory check a draw makes before it uploads.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/bezier.hpp"
#include "render/context.hpp"
#include "render/frame.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "skip_or_fail.hpp"
#include "test_scenes.hpp"

namespace continuum::render {
namespace {

using core::Vec2;
using testing::makeView;

const std::string kOutputDir = CONTINUUM_RENDER_OUTPUT_DIR;

bool gContextMissing = false;
std::string gContextError;

int channelDelta(Rgb a, Rgb b) {
  int d = 0;
  for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(int(a[i]) - int(b[i])));
  return d;
}

Rgb toRgb(Rgba c) {
  const auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return {byte(c.r), byte(c.g), byte(c.b)};
}

const Rgb kWhite{255, 255, 255};
const Rgba kInk{0.12f, 0.23f, 0.58f, 1.0f};  // CurveStroke's default colour.

// Fully covered pixels of an opaque stroke show its colour exactly, up to 8-bit rounding of the blend.
constexpr int kSolidTolerance = 2;

class GlTest : public ::testing::Test {
 protected:
  // Creates the context and renderer; false (with the reason recorded) when there is no offscreen GL.
  bool open(Size size) {
    size_ = size;
    auto context = createOffscreenContext(size);
    if (!context) {
      gContextMissing = true;
      gContextError = context.error().message;
      return false;
    }
    context_ = std::move(context).value();
    auto renderer = Renderer::create();
    if (!renderer) {
      ADD_FAILURE() << renderer.error().message;
      return false;
    }
    renderer_ = std::move(renderer).value();
    return true;
  }

  Image render(const Scene& scene, const View& view, double pixelRatio = 1.0) {
    EXPECT_TRUE(renderer_->draw(scene, view, size_, pixelRatio).ok());
    context_->present();
    return readFramebuffer(size_);
  }

  void save(const Image& image, const std::string& name) {
    const std::string path = kOutputDir + "/" + name;
    auto written = writePng(image, path);
    EXPECT_TRUE(written.ok()) << (written.ok() ? "" : written.error().message);
    std::printf("wrote %s\n", path.c_str());
  }

  // A nearest-neighbour enlargement of a part of an image, to look at anti-aliasing.
  static Image magnify(const Image& image, int x0, int y0, int width, int height, int factor) {
    Image out{width * factor, height * factor, {}};
    out.rgb.resize(static_cast<std::size_t>(out.width) * out.height * 3);
    for (int y = 0; y < out.height; ++y) {
      for (int x = 0; x < out.width; ++x) {
        const Rgb p =
            image.at(std::clamp(x0 + x / factor, 0, image.width - 1), std::clamp(y0 + y / factor, 0, image.height - 1));
        for (int c = 0; c < 3; ++c) out.rgb[(static_cast<std::size_t>(y) * out.width + x) * 3 + c] = p[c];
      }
    }
    return out;
  }

  ~GlTest() override {
    renderer_.reset();  // While its context is current.
  }

  Size size_;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
};

#define REQUIRE_GL(size)                                                                        \
  do {                                                                                          \
    if (!open(size)) {                                                                          \
      if (gContextMissing) CONTINUUM_SKIP_OR_FAIL("no offscreen GL context: " + gContextError); \
      FAIL();                                                                                   \
    }                                                                                           \
  } while (false)

// ---- The stroke contract ----

struct StrokeCheck {
  double worstInkedBeyond = -1e9;  // Largest (distance - w/2) of an inked pixel.
  int unfilled = 0;                // Pixels within w/2 - 1 that are not the stroke's colour.
  int gaps = 0;                    // Curve samples whose pixel is not inked.
  int inked = 0;
};

// Checks every pixel of `image` against `distance` (pixel centre -> distance to the true curve, pixels), and
// the pixels under `samples` (points on the curve, pixels) for gaps.
template <class Distance>
StrokeCheck checkStroke(const Image& image, double width, Rgb ink, const std::vector<Vec2>& samples,
                        Distance&& distance) {
  StrokeCheck c;
  const double h = 0.5 * width;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb p = image.at(x, y);
      const bool inked = p != kWhite;
      const double d = distance(Vec2{x + 0.5, y + 0.5}, h);
      if (inked) {
        ++c.inked;
        c.worstInkedBeyond = std::max(c.worstInkedBeyond, d - h);
      }
      if (d <= h - 1.0 && channelDelta(p, ink) > kSolidTolerance) ++c.unfilled;
    }
  }
  for (const Vec2& s : samples) {
    const int x = static_cast<int>(std::floor(s.x)), y = static_cast<int>(std::floor(s.y));
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
    if (image.at(x, y) == kWhite) ++c.gaps;
  }
  return c;
}

void expectContract(const StrokeCheck& c, const std::string& what) {
  std::printf("%-34s inked %6d, worst inked pixel %+.3f px beyond w/2 (limit +1), unfilled %d, gaps %d\n", what.c_str(),
              c.inked, c.worstInkedBeyond, c.unfilled, c.gaps);
  EXPECT_GT(c.inked, 0) << what;
  EXPECT_LE(c.worstInkedBeyond, 1.0) << what;
  EXPECT_EQ(c.unfilled, 0) << what;
  EXPECT_EQ(c.gaps, 0) << what;
}

std::vector<Vec2> toWorld(const View& view, const std::vector<Vec2>& px) {
  std::vector<Vec2> out;
  for (const Vec2& p : px) out.push_back(view.toWorld(p));
  return out;
}

std::vector<Vec2> toScreen(const View& view, const std::vector<Vec2>& world) {
  std::vector<Vec2> out;
  for (const Vec2& p : world) out.push_back(view.toScreen(p));
  return out;
}

std::vector<Vec2> samplesOf(const std::vector<Vec2>& bezierPx, int perSegment) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i + 3 < bezierPx.size(); i += 3) {
    const core::Bezier2 b{{bezierPx[i], bezierPx[i + 1], bezierPx[i + 2], bezierPx[i + 3]}};
    for (int k = 0; k <= perSegment; ++k) out.push_back(core::evaluate(b, static_cast<double>(k) / perSegment));
  }
  return out;
}

double segmentDistance(Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double t = std::clamp(glm::dot(q - a, ab) / glm::dot(ab, ab), 0.0, 1.0);
  return glm::length(q - (a + t * ab));
}

TEST_F(GlTest, StraightStrokesKeepTheContract) {
  const Size size{256, 192};
  REQUIRE_GL(size);
  const View view = makeView(size, {0.0, 0.0}, 37.0);
  for (double width : {1.0, 2.0, 5.5, 12.0}) {
    for (const auto& [a, b] :
         {std::pair<Vec2, Vec2>{{20.3, 30.7}, {230.1, 160.4}}, std::pair<Vec2, Vec2>{{30.0, 100.5}, {220.0, 100.5}}}) {
      Scene scene;
      CurveStroke line;
      line.bezier = toWorld(view, testing::lineBezier(a, b));
      line.widthPx = static_cast<float>(width);
      scene.curves.push_back(line);
      const Image image = render(scene, view);
      const std::vector<Vec2> samples = samplesOf(testing::lineBezier(a, b), 400);
      const StrokeCheck c =
          checkStroke(image, width, toRgb(kInk), samples, [&](Vec2 q, double) { return segmentDistance(q, a, b); });
      expectContract(c, "line w=" + std::to_string(width).substr(0, 4) + (a.y == b.y ? " horizontal" : " diagonal"));
    }
  }
}

// A circle of four cubic arcs, checked against the exact distance to those cubics.
void checkCircle(GlTest& t, const Image& image, const std::vector<Vec2>& bezierPx, Vec2 centre, double radius,
                 double width, const std::string& what) {
  (void)t;
  // The cubic circle stays within 2.8e-4 R of the true circle: a cheap lower bound far from the stroke.
  const double slack = 3e-4 * radius;
  const StrokeCheck c = checkStroke(image, width, toRgb(kInk), samplesOf(bezierPx, 2000), [&](Vec2 q, double h) {
    const double approx = std::abs(glm::length(q - centre) - radius);
    if (approx - slack > h + 2.0) return approx - slack;
    return testing::distanceToCubics(bezierPx, q);
  });
  expectContract(c, what);
}

TEST_F(GlTest, CirclesOfFourArcsKeepTheContractAtEveryWidth) {
  const Size size{240, 240};
  REQUIRE_GL(size);
  const View view = makeView(size, {0.0, 0.0}, 100.0);
  const Vec2 centre{120.3, 119.6};
  const double radius = 90.0;
  const std::vector<Vec2> px = testing::circleBezier(centre, radius);
  // circleBezier built in pixels (y down) is still a circle; map it to the world for the scene.
  for (double width : {1.0, 2.0, 5.5, 12.0}) {
    Scene scene;
    CurveStroke circle;
    circle.bezier = toWorld(view, px);
    circle.closed = true;
    circle.widthPx = static_cast<float>(width);
    scene.curves.push_back(circle);
    const Image image = render(scene, view);
    if (width == 5.5) save(image, "circle_w5.5.png");
    checkCircle(*this, image, px, centre, radius, width, "circle w=" + std::to_string(width).substr(0, 4));
  }
}

TEST_F(GlTest, ZoomedFarCirclesHaveNoFacets) {
  const Size size{256, 192};
  REQUIRE_GL(size);
  const std::vector<Vec2> world = testing::circleBezier({0.0, 0.0}, 1.0);
  const double diagonal = std::sqrt(0.5);
  // At 3000 px/unit the visible arc bends by ~3 px across the view; at 10^7 it is 10^7 px from the rest.
  for (double scale : {3000.0, 1e7}) {
    const View view = makeView(size, {diagonal, diagonal}, scale);
    Scene scene;
    CurveStroke circle;
    circle.bezier = world;
    circle.closed = true;
    circle.widthPx = 3.0f;
    scene.curves.push_back(circle);
    const Image image = render(scene, view);
    save(image, scale < 1e4 ? "zoom_3000.png" : "zoom_1e7.png");
    const std::vector<Vec2> px = toScreen(view, world);
    // Samples of the visible arc only: segment 0 (the first quadrant) around u = 1/2 (the view's centre,
    // at 45 degrees), 0.01 px apart; the quadrant is about (pi/2) scale pixels long.
    std::vector<Vec2> samples;
    const core::Bezier2 q{{px[0], px[1], px[2], px[3]}};
    const double du = 400.0 / (1.5 * scale);
    for (int k = -40000; k <= 40000; ++k) {
      const Vec2 s = core::evaluate(q, 0.5 + du * k / 40000.0);
      if (s.x >= 0 && s.y >= 0 && s.x < size.width && s.y < size.height) samples.push_back(s);
    }
    const StrokeCheck c = checkStroke(image, 3.0, toRgb(kInk), samples,
                                      [&](Vec2 p, double) { return core::nearestPoint(q, p).distance; });
    expectContract(c, "zoomed circle at " + std::to_string(static_cast<long long>(scale)) + " px/unit");
    EXPECT_GT(samples.size(), 100u);
  }
}

TEST_F(GlTest, PolylinesWithSharpCornersKeepTheContract) {
  const Size size{200, 120};
  REQUIRE_GL(size);
  const View view = makeView(size, {0.0, 0.0}, 50.0);
  const std::vector<Vec2> px{{20.0, 100.0}, {50.0, 20.0}, {80.0, 100.0}, {110.0, 25.0}, {180.0, 60.0}, {120.0, 90.0}};
  for (double width : {1.0, 5.5, 12.0}) {
    Scene scene;
    Polyline line;
    line.points = toWorld(view, px);
    line.widthPx = static_cast<float>(width);
    line.colour = kInk;
    scene.polylines.push_back(line);
    const Image image = render(scene, view);
    if (width == 12.0) {
      save(image, "polyline_w12.png");
      save(magnify(image, 30, 5, 40, 30, 8), "polyline_w12_corner_x8.png");
    }
    if (width == 1.0) save(magnify(image, 30, 5, 40, 30, 8), "polyline_w1_corner_x8.png");
    std::vector<Vec2> samples;
    for (std::size_t i = 0; i + 1 < px.size(); ++i) {
      for (int k = 0; k <= 200; ++k) samples.push_back(px[i] + (k / 200.0) * (px[i + 1] - px[i]));
    }
    const StrokeCheck c = checkStroke(image, width, toRgb(kInk), samples, [&](Vec2 q, double) {
      double d = 1e300;
      for (std::size_t i = 0; i + 1 < px.size(); ++i) d = std::min(d, segmentDistance(q, px[i], px[i + 1]));
      return d;
    });
    expectContract(c, "zigzag polyline w=" + std::to_string(width).substr(0, 4));
  }
}

// ---- Glyphs ----

struct Window {
  int cx, cy, half;
};

// Pixels of the window that differ from the background.
std::vector<bool> maskOf(const Image& image, Window w) {
  std::vector<bool> mask;
  for (int y = w.cy - w.half; y <= w.cy + w.half; ++y) {
    for (int x = w.cx - w.half; x <= w.cx + w.half; ++x) mask.push_back(image.at(x, y) != kWhite);
  }
  return mask;
}

int differingPixels(const Image& image, Window a, Window b) {
  int n = 0;
  for (int dy = -a.half; dy <= a.half; ++dy) {
    for (int dx = -a.half; dx <= a.half; ++dx) {
      if (channelDelta(image.at(a.cx + dx, a.cy + dy), image.at(b.cx + dx, b.cy + dy)) > 8) ++n;
    }
  }
  return n;
}

TEST_F(GlTest, GlyphShapesAreDistinctAndWhereTheViewSays) {
  const Size size{360, 80};
  REQUIRE_GL(size);
  const View view = makeView(size, {0.0, 0.0}, 1.0);
  const GlyphShape shapes[] = {GlyphShape::Square,   GlyphShape::Diamond, GlyphShape::Circle,
                               GlyphShape::Triangle, GlyphShape::Ring,    GlyphShape::HandleDot};
  const char* names[] = {"square", "diamond", "circle", "triangle", "ring", "handle dot"};
  Scene scene;
  std::vector<Window> windows;
  for (int i = 0; i < 6; ++i) {
    Glyph g;
    const Vec2 screen{30.5 + 60.0 * i, 40.5};
    g.position = view.toWorld(screen);
    g.shape = shapes[i];
    g.sizePx = 24.0f;
    g.fill = {0.0f, 114 / 255.0f, 178 / 255.0f, 1.0f};
    scene.glyphs.push_back(g);
    windows.push_back({static_cast<int>(screen.x), static_cast<int>(screen.y), 22});
  }
  const Image image = render(scene, view);
  save(image, "glyph_shapes.png");
  std::vector<std::vector<bool>> masks;
  for (const Window& w : windows) masks.push_back(maskOf(image, w));
  for (int i = 0; i < 6; ++i) {
    // Inked pixels are centred on the glyph's position.
    double sx = 0.0, sy = 0.0;
    int n = 0;
    for (int k = 0; k < static_cast<int>(masks[i].size()); ++k) {
      if (!masks[i][k]) continue;
      sx += k % 45 - 22;
      sy += k / 45 - 22;
      ++n;
    }
    ASSERT_GT(n, 40) << names[i];
    EXPECT_NEAR(sx / n, 0.0, 1.0) << names[i];
    if (shapes[i] != GlyphShape::Triangle) {
      EXPECT_NEAR(sy / n, 0.0, 1.0) << names[i];
    }
    // The centre shows the fill (the ring's hole is white).
    const Rgb centre = image.at(windows[i].cx, windows[i].cy);
    if (shapes[i] == GlyphShape::Ring) {
      EXPECT_LE(channelDelta(centre, kWhite), kSolidTolerance) << names[i];
    } else {
      EXPECT_LE(channelDelta(centre, Rgb{0, 114, 178}), kSolidTolerance) << names[i];
    }
    for (int j = 0; j < i; ++j) {
      int differ = 0;
      for (std::size_t k = 0; k < masks[i].size(); ++k) differ += masks[i][k] != masks[j][k];
      const int colours = differingPixels(image, windows[i], windows[j]);
      std::printf("%-10s vs %-10s: %3d pixels of the silhouette, %3d of colour differ\n", names[i], names[j], differ,
                  colours);
      // The circle and the handle dot share a silhouette by design (sizes tell them apart in scenes).
      if (!(shapes[i] == GlyphShape::HandleDot && shapes[j] == GlyphShape::Circle)) {
        EXPECT_GE(std::max(differ, colours), 30) << names[i] << " vs " << names[j];
      }
    }
  }
}

TEST_F(GlTest, SelectedAndHoveredGlyphsDifferFromPlainOnes) {
  const Size size{260, 70};
  REQUIRE_GL(size);
  const View view = makeView(size, {0.0, 0.0}, 1.0);
  Scene scene;
  std::vector<Window> windows;
  const char* names[] = {"plain", "selected", "hovered", "selected + hovered"};
  for (int i = 0; i < 4; ++i) {
    Glyph g;
    const Vec2 screen{35.5 + 60.0 * i, 35.5};
    g.position = view.toWorld(screen);
    g.shape = GlyphShape::Diamond;
    g.sizePx = 14.0f;
    g.fill = {86 / 255.0f, 180 / 255.0f, 233 / 255.0f, 1.0f};
    g.selected = i == 1 || i == 3;
    g.hovered = i == 2 || i == 3;
    scene.glyphs.push_back(g);
    windows.push_back({static_cast<int>(screen.x), static_cast<int>(screen.y), 25});
  }
  const Image image = render(scene, view);
  save(image, "glyph_states.png");
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < i; ++j) {
      const int differ = differingPixels(image, windows[i], windows[j]);
      std::printf("%-18s vs %-18s: %3d pixels differ\n", names[i], names[j], differ);
      EXPECT_GE(differ, 40) << names[i] << " vs " << names[j];
    }
  }
  // The selection ring and the hover ring show their colours.
  const auto nearColour = [&](Window w, Rgb colour, int tolerance) {
    for (int dy = -w.half; dy <= w.half; ++dy)
      for (int dx = -w.half; dx <= w.half; ++dx)
        if (channelDelta(image.at(w.cx + dx, w.cy + dy), colour) <= tolerance) return true;
    return false;
  };
  EXPECT_TRUE(nearColour(windows[1], toRgb(scene.selection), 4));
  EXPECT_FALSE(nearColour(windows[0], toRgb(scene.selection), 4));
  EXPECT_TRUE(nearColour(windows[2], Rgb{255, 195, 51}, 12));  // The hover colour at its alpha over white.
}

// ---- Comb, grid, canvas ----

bool inside(const Image& image, Vec2 p) {
  return p.x >= 0.0 && p.y >= 0.0 && p.x < image.width && p.y < image.height;
}

TEST_F(GlTest, CombTeethEnvelopesAndTicksAreDrawn) {
  const Size size{800, 500};
  REQUIRE_GL(size);
  const View view = makeView(size, {0.0, 0.0}, 50.0);
  const core::BezierSpline2 spline = testing::waveSpline(24);
  const Scene scene = testing::combScene(spline);
  const Image image = render(scene, view);
  save(image, "comb_wave.png");
  const SegmentSet& teeth = scene.combTeeth[0];
  int checked = 0, reddish = 0;
  for (std::size_t i = 0; i < teeth.a.size(); ++i) {
    const Vec2 a = view.toScreen(teeth.a[i]), b = view.toScreen(teeth.b[i]);
    if (glm::length(b - a) < 8.0) continue;
    const Vec2 m = 0.5 * (a + b);
    if (!inside(image, m)) continue;
    const Rgb p = image.at(static_cast<int>(m.x), static_cast<int>(m.y));
    ++checked;
    if (p[0] > p[1] + 40 && p[0] > p[2] + 40) ++reddish;
  }
  std::printf("teeth midpoints: %d of %d reddish\n", reddish, checked);
  ASSERT_GT(checked, 100);
  EXPECT_GE(reddish, checked * 95 / 100);
  // Every envelope point and tick end is inked.
  int missing = 0;
  int present = 0;
  const auto check = [&](Vec2 w) {
    const Vec2 p = view.toScreen(w);
    if (!inside(image, p)) return;
    ++present;
    if (image.at(static_cast<int>(p.x), static_cast<int>(p.y)) == kWhite) ++missing;
  };
  for (const Polyline& envelope : scene.polylines) {
    for (const Vec2& w : envelope.points) check(w);
  }
  for (const Vec2& w : scene.ticks[0].a) check(w);
  for (const Vec2& w : scene.ticks[0].b) check(w);
  EXPECT_GT(present, 300);
  EXPECT_EQ(missing, 0);
}

TEST_F(GlTest, GridLinesAndAxesAreCrispAndWhereTheViewSays) {
  const Size size{400, 300};
  REQUIRE_GL(size);
  const View view = makeView(size, {0.0, 0.0}, 100.0);  // Minor step 0.2 (20 px), major 1 (100 px).
  Scene scene;
  scene.grid.on = true;
  const Image image = render(scene, view);
  save(image, "grid_100.png");
  const Rgb minor = toRgb(scene.grid.minor), major = toRgb(scene.grid.major), axes = toRgb(scene.grid.axes);
  // Columns: x = 0.2 -> 220, x = 1 -> 300, x = 0 -> 200; row 155 lies between horizontal lines (y = -0.05).
  EXPECT_LE(channelDelta(image.at(220, 155), minor), 1);
  EXPECT_LE(channelDelta(image.at(300, 155), major), 1);
  EXPECT_LE(channelDelta(image.at(200, 155), axes), 1);
  EXPECT_LE(channelDelta(image.at(221, 155), kWhite), 1) << "one pixel wide";
  EXPECT_LE(channelDelta(image.at(219, 155), kWhite), 1) << "one pixel wide";
  // Rows: y = 0 -> 150 (axis), y = 1 -> 50 (major), y = 0.2 -> 130 (minor); column 210 between lines.
  EXPECT_LE(channelDelta(image.at(210, 150), axes), 1);
  EXPECT_LE(channelDelta(image.at(210, 50), major), 1);
  EXPECT_LE(channelDelta(image.at(210, 130), minor), 1);
  EXPECT_LE(channelDelta(image.at(210, 140), kWhite), 1);
  // Zoomed out the spacing adapts: at 7 px/unit the candidates near 25 px are 2 units (14 px) and 10 units
  // (70 px); 14 px is nearer in log scale, with major lines every 10 units.
  const Image zoomed = render(scene, makeView(size, {0.0, 0.0}, 7.0));
  save(zoomed, "grid_7.png");
  EXPECT_LE(channelDelta(zoomed.at(214, 155), minor), 1);  // x = 2 -> 200 + 14.
  EXPECT_LE(channelDelta(zoomed.at(270, 155), major), 1);  // x = 10 -> 200 + 70.
}

TEST_F(GlTest, DrawingStaysInsideTheCanvas) {
  const Size size{300, 200};
  REQUIRE_GL(size);
  const View view(ScreenRect{50.0, 40.0, 200.0, 100.0}, {0.0, 0.0}, 100.0);
  Scene scene;
  scene.grid.on = true;
  CurveStroke wide;
  wide.bezier = testing::lineBezier({-10.0, -10.0}, {10.0, 10.0});
  wide.widthPx = 12.0f;
  scene.curves.push_back(wide);
  Glyph g;
  g.position = {0.99, 0.49};  // Near the canvas corner: its halo would reach outside.
  g.selected = true;
  scene.glyphs.push_back(g);
  const Rgb outside{10, 20, 30};
  beginFrame(size, outside);
  const Image image = render(scene, view);
  save(image, "canvas_clip.png");
  int leaked = 0, inside = 0;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const bool in = x >= 50 && x < 250 && y >= 40 && y < 140;
      if (!in && image.at(x, y) != outside) ++leaked;
      if (in && image.at(x, y) == outside) ++inside;
    }
  }
  EXPECT_EQ(leaked, 0);
  EXPECT_EQ(inside, 0) << "the canvas is cleared to the scene's background";
}

TEST_F(GlTest, PixelRatioScalesWidthsAndSizes) {
  const Size size{200, 200};
  REQUIRE_GL(size);
  // Screen 100 x 100 on a 200 x 200 framebuffer; a horizontal stroke of 3 screen px is 6 device px.
  const View view = makeView({100, 100}, {0.0, 0.0}, 50.0);
  Scene scene;
  CurveStroke line;
  line.bezier = testing::lineBezier({-0.8, 0.0}, {0.8, 0.0});
  line.widthPx = 3.0f;
  scene.curves.push_back(line);
  const Image image = render(scene, view, 2.0);
  int solid = 0;
  for (int y = 0; y < size.height; ++y) solid += channelDelta(image.at(100, y), toRgb(kInk)) <= kSolidTolerance;
  EXPECT_EQ(solid, 6) << "column 100 crosses the stroke at rows 97..102";
  EXPECT_LE(channelDelta(image.at(100, 100), toRgb(kInk)), kSolidTolerance) << "centred at framebuffer row 100";
}

TEST_F(GlTest, TenThousandSegmentsWithCombAndGlyphsTakeAHandfulOfDrawCalls) {
  const Size size{1600, 1000};
  REQUIRE_GL(size);
  const core::BezierSpline2 spline = testing::waveSpline(10000);
  const Scene scene = testing::combScene(spline, {true, true, 16});
  const View view = makeView(size, {0.0, 0.0}, 100.0);
  const Image image = render(scene, view);
  save(image, "wave_10k_comb_glyphs.png");
  save(magnify(image, 180, 80, 120, 80, 5), "wave_10k_comb_glyphs_x5.png");
  const RenderStats& s = renderer_->stats();
  std::printf(
      "draw calls %d; curve points %zu, polyline points %zu, segments %zu, glyphs %zu; %zu vertices, "
      "%zu triangles; build %.1f ms\n",
      s.drawCalls, s.geometry.curvePoints, s.geometry.polylinePoints, s.geometry.segments, s.geometry.glyphs,
      s.strokeVertices, s.strokeTriangles, s.buildMilliseconds);
  EXPECT_LE(s.drawCalls, 10);
  EXPECT_EQ(s.geometry.glyphs, 10001u);
  const Image plain = render(testing::combScene(spline), view);
  save(plain, "wave_10k_comb.png");
  save(magnify(plain, 180, 80, 120, 80, 5), "wave_10k_comb_x5.png");
}

// ---- Typical scenes, saved for a look ----

Rgba rgb(int r, int g, int b, float a = 1.0f) {
  return {r / 255.0f, g / 255.0f, b / 255.0f, a};
}

// ---- Set-up paths: another thread's frame, the in-memory buffer, resizing ----

/// Strokes and glyphs of every shape: both programs at work.
Scene everyProgramScene(const View& view) {
  Scene scene;
  CurveStroke stroke;
  stroke.bezier = testing::circleBezier(view.toWorld({60.0, 40.0}), 25.0 / view.scale());
  stroke.closed = true;
  stroke.widthPx = 3.0f;
  scene.curves.push_back(stroke);
  for (int i = 0; i < 6; ++i) {
    Glyph g;
    g.position = view.toWorld({130.0 + 22.0 * i, 40.5});
    g.shape = static_cast<GlyphShape>(i);
    g.sizePx = 14.0f;
    g.selected = i == 2;
    scene.glyphs.push_back(g);
  }
  return scene;
}

int differingBytes(const Image& a, const Image& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.rgb.size() && i < b.rgb.size(); ++i) n += a.rgb[i] != b.rgb[i];
  return n + static_cast<int>(a.rgb.size() > b.rgb.size() ? a.rgb.size() - b.rgb.size() : b.rgb.size() - a.rgb.size());
}

TEST_F(GlTest, AFramePreparedOnAnotherThreadDrawsTheSame) {
  // As `continuum render` does it: another thread builds the frame while this one draws (other frames here);
  // the frame must not need the scene afterwards, and a frame prepared again must keep nothing of before.
  const Size size{280, 80};
  REQUIRE_GL(size);
  const View view = makeView(size, {0.0, 0.0}, 1.0);
  PreparedFrame frame;
  Image direct;
  RenderStats directStats;
  {
    Scene scene = everyProgramScene(view);
    scene.background = rgb(240, 250, 230);
    scene.selection = rgb(200, 30, 30);
    direct = render(scene, view, 1.5);
    directStats = renderer_->stats();
    std::thread builder([&] { Renderer::prepare(scene, view, size, 1.5, frame); });
    for (int i = 0; i < 4; ++i) render(scene, view);
    builder.join();
  }  // The scene is gone.
  ASSERT_GT(directStats.drawCalls, 1);
  ASSERT_GT(directStats.geometry.glyphs, 0u);
  EXPECT_TRUE(renderer_->draw(frame).ok());
  context_->present();
  EXPECT_EQ(differingBytes(readFramebuffer(size), direct), 0);
  EXPECT_EQ(renderer_->stats().drawCalls, directStats.drawCalls);
  EXPECT_EQ(renderer_->stats().strokeTriangles, directStats.strokeTriangles);
  EXPECT_EQ(renderer_->stats().geometry.glyphs, directStats.geometry.glyphs);

  // A smaller scene (one stroke, no glyphs, another background) prepared into the same frame.
  Scene small;
  CurveStroke stroke;
  stroke.bezier = {view.toWorld({20.0, 60.0}), view.toWorld({60.0, 10.0}), view.toWorld({120.0, 10.0}),
                   view.toWorld({160.0, 60.0})};
  small.curves.push_back(stroke);
  small.background = rgb(250, 240, 255);
  const Image smallDirect = render(small, view);
  Renderer::prepare(small, view, size, 1.0, frame);
  EXPECT_TRUE(frame.geometry.glyphs.empty());
  EXPECT_TRUE(renderer_->draw(frame).ok());
  context_->present();
  EXPECT_EQ(differingBytes(readFramebuffer(size), smallDirect), 0);
  EXPECT_EQ(renderer_->stats().drawCalls, 1);
  EXPECT_EQ(renderer_->stats().geometry.glyphs, 0u);
}

TEST_F(GlTest, TheOffscreenBufferHoldsThePresentedFrame) {
  const Size size{97, 61};  // Odd sizes: no row padding may hide in the comparison.
  REQUIRE_GL(size);
  auto* osmesa = dynamic_cast<OsMesaContext*>(context_.get());
  if (osmesa == nullptr) GTEST_SKIP() << "the offscreen context is not OSMesa";
  const View view = makeView(size, {0.0, 0.0}, 1.0);
  const Image readBack = render(everyProgramScene(view), view);  // The circle, and glyphs off the canvas.
  // pixels(): RGBA rows bottom-first; readFramebuffer(): RGB rows top-first.
  int differ = 0;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      const std::uint8_t* rgba =
          osmesa->pixels() + (static_cast<std::size_t>(size.height - 1 - y) * size.width + x) * 4;
      const Rgb expected = readBack.at(x, y);
      for (int c = 0; c < 3; ++c) differ += rgba[c] != expected[c];
    }
  }
  EXPECT_EQ(differ, 0);
  // And the PNG written straight from it is that picture.
  const std::string path = kOutputDir + "/osmesa_buffer.png";
  ASSERT_TRUE(writePng(RgbaPixels{osmesa->pixels(), size.width, size.height, true}, path).ok());
  auto png = readPng(path);
  ASSERT_TRUE(png.ok()) << png.error().message;
  EXPECT_EQ(differingBytes(*png, readBack), 0);

  // A second context draws the same (and starts all zero).
  auto second = OsMesaContext::create(size);
  ASSERT_TRUE(second.ok()) << second.error().message;
  const std::uint8_t* fresh = (*second)->pixels();
  EXPECT_TRUE(std::all_of(fresh, fresh + static_cast<std::size_t>(size.width) * size.height * 4,
                          [](std::uint8_t b) { return b == 0; }));
  {
    auto renderer = Renderer::create();
    ASSERT_TRUE(renderer.ok()) << renderer.error().message;
    EXPECT_TRUE((*renderer)->draw(everyProgramScene(view), view, size).ok());
    (*second)->present();
    EXPECT_EQ(differingBytes(readFramebuffer(size), readBack), 0);
  }
  second->reset();
  ASSERT_TRUE(context_->makeCurrent().ok());  // The fixture's renderer is destroyed on its own context.
}

bool allZero(const std::uint8_t* bytes, Size size) {
  return std::all_of(bytes, bytes + static_cast<std::size_t>(size.width) * size.height * 4,
                     [](std::uint8_t b) { return b == 0; });
}

TEST_F(GlTest, AResizedContextDrawsEverySizeAsAContextMadeAtThatSize) {
  const Size first{97, 61};
  REQUIRE_GL(first);
  auto* osmesa = dynamic_cast<OsMesaContext*>(context_.get());
  if (osmesa == nullptr) GTEST_SKIP() << "the offscreen context is not OSMesa";
  render(everyProgramScene(makeView(first, {0.0, 0.0}, 1.0)), makeView(first, {0.0, 0.0}, 1.0));
  // Bigger, smaller, then taller than wide, through the one context and renderer: each time a fresh buffer
  // all zero, a 3 px diagonal from near one corner to near the other that keeps the stroke contract, the
  // same picture in pixels(), and every pixel as a context and renderer created at that size draw it.
  Scene lastScene;
  View lastView;
  Image lastImage;
  for (const Size size : {Size{320, 200}, Size{41, 23}, Size{150, 310}}) {
    const std::string what = std::to_string(size.width) + "x" + std::to_string(size.height);
    ASSERT_TRUE(osmesa->resize(size).ok()) << what;
    ASSERT_EQ(osmesa->framebufferSize(), size) << what;
    EXPECT_TRUE(allZero(osmesa->pixels(), size)) << what;
    const View view = makeView(size, {0.0, 0.0}, 10.0);
    const Vec2 a{5.3, 4.7}, b{size.width - 6.1, size.height - 5.2};
    Scene scene;
    CurveStroke line;
    line.bezier = toWorld(view, testing::lineBezier(a, b));
    line.widthPx = 3.0f;
    scene.curves.push_back(line);
    EXPECT_TRUE(renderer_->draw(scene, view, size).ok());
    context_->present();
    const Image image = readFramebuffer(size);
    expectContract(checkStroke(image, 3.0, toRgb(kInk), samplesOf(testing::lineBezier(a, b), 400),
                               [&](Vec2 q, double) { return segmentDistance(q, a, b); }),
                   "resized to " + what);
    int differ = 0;
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        const std::uint8_t* rgba =
            osmesa->pixels() + (static_cast<std::size_t>(size.height - 1 - y) * size.width + x) * 4;
        for (int c = 0; c < 3; ++c) differ += rgba[c] != image.at(x, y)[c];
      }
    }
    EXPECT_EQ(differ, 0) << what << ": pixels() against the read-back";
    {
      auto fresh = OsMesaContext::create(size);
      ASSERT_TRUE(fresh.ok()) << fresh.error().message;
      auto renderer = Renderer::create();
      ASSERT_TRUE(renderer.ok()) << renderer.error().message;
      EXPECT_TRUE((*renderer)->draw(scene, view, size).ok());
      (*fresh)->present();
      EXPECT_EQ(differingBytes(readFramebuffer(size), image), 0) << what << ": against a context made at that size";
    }
    ASSERT_TRUE(context_->makeCurrent().ok());
    lastScene = scene;
    lastView = view;
    lastImage = image;
  }

  // A refused size changes nothing: the size, the buffer and the picture in it stay.
  const Size last = osmesa->framebufferSize();
  const std::uint8_t* buffer = osmesa->pixels();
  const std::vector<std::uint8_t> before(buffer, buffer + static_cast<std::size_t>(last.width) * last.height * 4);
  for (const Size bad : {Size{0, 10}, Size{10, -1}, Size{16385, 10}, Size{10, 16385}}) {
    const core::Status refused = osmesa->resize(bad);
    ASSERT_FALSE(refused.ok()) << bad.width << "x" << bad.height;
    EXPECT_NE(refused.error().message.find("out of range"), std::string::npos) << refused.error().message;
    EXPECT_EQ(osmesa->framebufferSize(), last);
    EXPECT_EQ(osmesa->pixels(), buffer);
    EXPECT_TRUE(std::equal(before.begin(), before.end(), osmesa->pixels()));
  }
  // And the context still draws at that size as before.
  EXPECT_TRUE(renderer_->draw(lastScene, lastView, last).ok());
  context_->present();
  EXPECT_EQ(differingBytes(readFramebuffer(last), lastImage), 0);
}

// ---- Without GL: the memory check before an upload ----

TEST(RendererUpload, GeometryBeyondTheAddressSpaceLeftIsRefused) {
  PreparedFrame frame;
  frame.framebuffer = {64, 64};
  frame.geometry.strokes.vertices.resize(4'000'000);  // 112 MB.
  frame.geometry.glyphs.resize(1000);
  EXPECT_EQ(Renderer::uploadBytes(frame), 4'000'000u * sizeof(StrokeVertex) + 1000u * sizeof(GlyphInstance));

  // An address-space limit 64 MB above what is mapped now: less than twice the upload plus the driver's part.
  rlimit saved{};
  ASSERT_EQ(::getrlimit(RLIMIT_AS, &saved), 0);
  std::uint64_t pages = 0;
  std::ifstream("/proc/self/statm") >> pages;
  const rlim_t mapped = static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
  rlimit tight = saved;
  tight.rlim_cur = mapped + (64u << 20);
  if (saved.rlim_cur != RLIM_INFINITY && saved.rlim_cur < tight.rlim_cur) tight.rlim_cur = saved.rlim_cur;
  ASSERT_EQ(::setrlimit(RLIMIT_AS, &tight), 0);
  const core::Status refused = Renderer::uploadFits(frame);
  ASSERT_EQ(::setrlimit(RLIMIT_AS, &saved), 0);

  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(
      refused.error().message.rfind(
          "picture too large: its geometry (4000000 vertices, 1000 glyphs) needs about 0.29 GB to draw, and 0.0", 0),
      0u)
      << refused.error().message;

  // Without the limit, small frames are not looked at; this one fits where the system has the memory.
  PreparedFrame small;
  small.geometry.strokes.vertices.resize(1000);
  EXPECT_TRUE(Renderer::uploadFits(small).ok());
  std::uint64_t availableKb = 0;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;) {
    std::uint64_t kb = 0;
    meminfo >> kb;
    if (key == "MemAvailable:") availableKb = kb;
  }
  if (saved.rlim_cur == RLIM_INFINITY && availableKb > 1'000'000) {
    EXPECT_TRUE(Renderer::uploadFits(frame).ok());
  }
}

}  // namespace
}  // namespace continuum::render

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  const int result = RUN_ALL_TESTS();
  if (continuum::render::gContextMissing)
    return continuum::test::skipOrFail(
        "render_tests", "the pixel tests: no offscreen OpenGL context (" + continuum::render::gContextError + ")");
  return result;
}
