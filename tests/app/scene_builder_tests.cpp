// The scene builder through a view (SceneOptions::view): what is off the canvas is left out and what is finer
// than a pixel merged, so that a scene's size follows the pixels it covers; at normal densities the geometry
// the renderer builds from it is the very geometry of the scene built without the view; SceneBuilder::bounds
// is sceneBounds of the whole scene. CPU only: the geometry is render::buildSceneGeometry's.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "app/scene_builder.hpp"
#include "core/io/document_io.hpp"
#include "render/flatten.hpp"

namespace continuum {
namespace {

using core::Vec2;
using render::ScreenRect;

const std::string kLecture = std::string(CONTINUUM_EXAMPLES_DIR) + "/lecture-continuity.continuum.json";

core::Document lecture() {
  auto d = core::loadDocument(kLecture);
  EXPECT_TRUE(d.ok()) << d.error().message;
  return d.ok() ? *d : core::Document{};
}

/// A closed curve of `segments` cubic arcs approximating a circle (handles tangent, 4/3 tan(pi / 2n) of the
/// radius long); with `wobble`, the radius of knot i is multiplied by 1 + wobble sin(period i), so that the
/// curvature changes sign along it.
core::Curve circle(int segments, Vec2 centre, double radius, std::int64_t firstId, double wobble = 0.0,
                   double period = 0.0) {
  core::Curve c;
  c.id = firstId++;
  c.closed = true;
  const double h = 4.0 / 3.0 * std::tan(std::numbers::pi / (2.0 * segments));
  for (int i = 0; i < segments; ++i) {
    const double angle = 2.0 * std::numbers::pi * i / segments;
    const double r = radius * (1.0 + wobble * std::sin(period * i));
    const Vec2 radial{std::cos(angle), std::sin(angle)}, tangent{-radial.y, radial.x};
    core::Knot k;
    k.id = firstId++;
    k.t = i;
    k.p = centre + r * radial;
    k.in = k.p - h * r * tangent;
    k.out = k.p + h * r * tangent;
    k.mode = core::KnotMode::C1;
    c.knots.push_back(k);
  }
  c.tClose = segments;
  return c;
}

core::Document documentOf(std::vector<core::Curve> curves) {
  core::Document d;
  d.curves = std::move(curves);
  return d;
}

render::View viewOf(const core::Box<2>& world, ScreenRect canvas) {
  return render::View::fitting(world, canvas);
}

core::Box<2> box(Vec2 lo, Vec2 hi) {
  core::Box<2> b;
  b.add(lo);
  b.add(hi);
  return b;
}

render::SceneGeometry geometryOf(const render::Scene& scene, const render::View& view, double ratio) {
  render::SceneGeometry g;
  const ScreenRect& c = view.canvas();
  buildSceneGeometry(scene, view, static_cast<int>(std::lround((c.x + c.width) * ratio)),
                     static_cast<int>(std::lround((c.y + c.height) * ratio)), ratio, g);
  return g;
}

/// Glyphs of `merged` are glyphs of `all`, and every glyph of `all` has one of its shape (a knot mode, or a
/// handle dot: each merges in its own cells) in `merged` within a merging cell's diagonal (`cellPx`, the
/// larger cell, times √2), which is less than half the knot glyph's size.
void expectMergedGlyphs(const render::SceneGeometry& merged, const render::SceneGeometry& all, double cellPx,
                        const std::string& what) {
  const auto kind = [](const render::GlyphInstance& g) { return g.flags & 0xffu; };
  for (const render::GlyphInstance& u : merged.glyphs) {
    EXPECT_TRUE(std::any_of(all.glyphs.begin(), all.glyphs.end(),
                            [&](const render::GlyphInstance& v) {
                              return u.x == v.x && u.y == v.y && u.radius == v.radius && u.flags == v.flags;
                            }))
        << what << ": a glyph at " << u.x << ", " << u.y << " that the whole scene does not draw";
  }
  for (const render::GlyphInstance& v : all.glyphs) {
    EXPECT_TRUE(std::any_of(merged.glyphs.begin(), merged.glyphs.end(),
                            [&](const render::GlyphInstance& u) {
                              return kind(u) == kind(v) && std::hypot(u.x - v.x, u.y - v.y) <= cellPx * std::sqrt(2.0);
                            }))
        << what << ": nothing drawn near the glyph at " << v.x << ", " << v.y;
  }
}

void expectSameGeometry(const render::SceneGeometry& a, const render::SceneGeometry& b, const std::string& what,
                        bool glyphsMerge = false) {
  ASSERT_EQ(a.strokes.vertices.size(), b.strokes.vertices.size()) << what;
  for (std::size_t i = 0; i < a.strokes.vertices.size(); ++i) {
    const render::StrokeVertex &u = a.strokes.vertices[i], &v = b.strokes.vertices[i];
    ASSERT_TRUE(u.x == v.x && u.y == v.y && u.along == v.along && u.across == v.across && u.length == v.length &&
                u.halfWidth == v.halfWidth && u.colour == v.colour)
        << what << ": vertex " << i;
  }
  EXPECT_EQ(a.strokes.indices, b.strokes.indices) << what;
  if (glyphsMerge) {
    expectMergedGlyphs(a, b, app::kGlyphCellFraction * app::kKnotGlyphSizePx, what);
    return;
  }
  ASSERT_EQ(a.glyphs.size(), b.glyphs.size()) << what;
  for (std::size_t i = 0; i < a.glyphs.size(); ++i) {
    const render::GlyphInstance &u = a.glyphs[i], &v = b.glyphs[i];
    EXPECT_TRUE(u.x == v.x && u.y == v.y && u.radius == v.radius && u.fill == v.fill && u.outline == v.outline &&
                u.flags == v.flags)
        << what << ": glyph " << i;
  }
}

std::size_t teethOf(const render::Scene& s) {
  std::size_t n = 0;
  for (const auto& set : s.combTeeth) n += set.a.size();
  return n;
}
std::size_t ticksOf(const render::Scene& s) {
  std::size_t n = 0;
  for (const auto& set : s.ticks) n += set.a.size();
  return n;
}
std::size_t polylinePointsOf(const render::Scene& s) {
  std::size_t n = 0;
  for (const auto& l : s.polylines) n += l.points.size();
  return n;
}

// ---- Normal densities: the same pictures ----

/// `whole` (a scene built without a view) less the handles SceneOptions::view says are not drawn through
/// `view`: those closer to their knot than the knot glyph's radius (5.5 px at UI scale 1) on the screen, but
/// for selected knots. Handle lines are the scene's 1 px polylines through a knot; dots its HandleDot glyphs.
render::Scene withoutHandlesUnderTheirKnots(render::Scene whole, const core::Document& doc, const render::View& view,
                                            const std::set<std::int64_t>& selected) {
  const double r = 0.5 * app::kKnotGlyphSizePx;
  const auto hidden = [&](const core::Knot& k, Vec2 q) {
    return !selected.count(k.id) && glm::length(view.toScreen(q) - view.toScreen(k.p)) < r;
  };
  std::vector<render::Polyline> lines;
  for (render::Polyline& line : whole.polylines) {
    const core::Knot* knot = nullptr;
    if (line.widthPx == 1.0f && line.points.size() <= 3)
      for (const core::Curve& c : doc.curves)
        for (const core::Knot& k : c.knots)
          if (std::find(line.points.begin(), line.points.end(), k.p) != line.points.end()) knot = &k;
    if (knot) {
      std::erase_if(line.points, [&](Vec2 q) { return q != knot->p && hidden(*knot, q); });
      if (line.points.size() < 2) continue;
    }
    lines.push_back(std::move(line));
  }
  whole.polylines = std::move(lines);
  std::erase_if(whole.glyphs, [&](const render::Glyph& g) {
    if (g.shape != render::GlyphShape::HandleDot) return false;
    for (const core::Curve& c : doc.curves)
      for (const core::Knot& k : c.knots)
        if ((g.position == k.in || g.position == k.out) && hidden(k, g.position)) return true;
    return false;
  });
  return whole;
}

TEST(SceneThroughAView, AtNormalDensityDrawsTheSameGeometryAsTheWholeScene) {
  const core::Document doc = lecture();
  ASSERT_EQ(doc.curves.size(), 2u);
  app::SceneOptions editor;  // As comb_editor.png and the editor's canvas.
  editor.editorStyle = true;
  editor.comb = true;
  app::SceneOptions layers;  // As knots_polygon.png, with a selection and a comb.
  layers.knots = layers.polygon = layers.comb = true;
  layers.selected = {3, 5};
  layers.hovered = 4;
  const core::Box<2> stored = box({doc.view.x0, doc.view.y0}, {doc.view.x1, doc.view.y1});
  struct Case {
    const char* name;
    render::View view;
    double ratio;
    bool crowded = false;  ///< Glyphs closer than half their size (kGlyphCellFraction), handles under knots.
  };
  const ScreenRect small{0, 0, 480, 360};
  const std::vector<Case> cases = {
      {"the document's view", viewOf(stored, small), 1.0},
      {"zoomed in on the open curve (most of the rest off the canvas)", viewOf(box({-1.0, 0.2}, {-0.2, 0.9}), small),
       1.0},
      {"a canvas inside a larger window, pixel ratio 2", viewOf(stored, {140, 60, 500, 400}), 2.0},
      {"far away (nothing on the canvas)", viewOf(box({40, 40}, {41, 41}), small), 1.0},
      // Teeth less than a pixel apart (a quarter of a pixel in the tiny one), but never more than
      // kTeethPerPixel of them in one place.
      {"a thumbnail", viewOf(stored, {0, 0, 96, 72}), 1.0, true},
      {"tiny", viewOf(stored, {0, 0, 24, 18}), 1.0, true},
  };
  for (const app::SceneOptions& options : {editor, layers}) {
    const render::Scene whole = app::buildScene(doc, options);
    for (const Case& c : cases) {
      app::SceneOptions through = options;
      through.view = app::SceneView{c.view, c.ratio};
      const render::Scene scene = app::buildScene(doc, through);
      const render::Scene want =
          c.crowded ? withoutHandlesUnderTheirKnots(whole, doc, c.view, options.selected) : whole;
      if (!c.crowded) {
        ASSERT_EQ(want.polylines.size(),
                  withoutHandlesUnderTheirKnots(whole, doc, c.view, options.selected).polylines.size())
            << c.name << ": a handle under its knot at a normal density";
      }
      expectSameGeometry(geometryOf(scene, c.view, c.ratio), geometryOf(want, c.view, c.ratio), c.name, c.crowded);
      EXPECT_LE(teethOf(scene), teethOf(whole)) << c.name;
      EXPECT_LE(scene.glyphs.size(), whole.glyphs.size()) << c.name;
    }
  }
}

// Glyph merging never hides a mode and never merges glyphs that overlap by less than half: three knots on a
// diagonal at 100 px per unit, a G¹ one 7.5 px (5.3 px along each axis) from a C⁰ one, another C⁰ one 7.5 px
// further (two of one mode, clear of each other), and two C¹ ones at one place 1 px beside the last (one mode,
// one place: one of the two is drawn).
TEST(SceneThroughAView, GlyphMergingKeepsEveryModeAndGlyphsClearOfEachOther) {
  core::Curve c;
  c.id = 1;
  const double d = 0.075 / std::sqrt(2.0);
  const std::vector<std::pair<Vec2, core::KnotMode>> knots = {{{0, 0}, core::KnotMode::C0},
                                                              {{d, d}, core::KnotMode::G1},
                                                              {{2 * d, 2 * d}, core::KnotMode::C0},
                                                              {{2 * d + 0.01, 2 * d}, core::KnotMode::C1},
                                                              {{2 * d + 0.01, 2 * d}, core::KnotMode::C1}};
  for (std::size_t i = 0; i < knots.size(); ++i) {
    core::Knot k;
    k.id = static_cast<std::int64_t>(10 + i);
    k.p = k.in = k.out = knots[i].first;
    k.t = static_cast<double>(i);
    k.mode = knots[i].second;
    c.knots.push_back(k);
  }
  const core::Document doc = documentOf({c});
  app::SceneOptions o;
  o.knots = true;
  // 100 px per unit, the knots near the middle of a 200 px canvas, off the pixel grid's cell corners.
  o.view = app::SceneView{render::View(ScreenRect{0, 0, 200, 200}, Vec2{0.0013, 0.0017}, 100.0), 1.0};
  const render::Scene scene = app::buildScene(doc, o);
  std::map<render::GlyphShape, int> shapes;
  for (const auto& g : scene.glyphs) ++shapes[g.shape];
  EXPECT_EQ(shapes[render::GlyphShape::Square], 2) << "two C⁰ knots 7.5 px apart";
  EXPECT_EQ(shapes[render::GlyphShape::Diamond], 1) << "the G¹ knot between them";
  EXPECT_EQ(shapes[render::GlyphShape::Circle], 1) << "of two C¹ knots at one place";
}

TEST(SceneThroughAView, LeavesOutWhatIsOffTheCanvas) {
  // Two circles far apart; the view shows the first.
  const core::Document doc = documentOf({circle(12, {0, 0}, 1.0, 1), circle(12, {100, 0}, 1.0, 100)});
  app::SceneOptions o;
  o.knots = o.polygon = o.comb = true;
  const render::View view = viewOf(box({-1.5, -1.5}, {1.5, 1.5}), {0, 0, 300, 300});
  o.view = app::SceneView{view, 1.0};
  const render::Scene scene = app::buildScene(doc, o);
  const render::Scene whole = app::buildScene(doc, {.knots = true, .polygon = true, .comb = true});
  ASSERT_EQ(whole.curves.size(), 2u);
  ASSERT_EQ(scene.curves.size(), 1u);
  EXPECT_EQ(scene.curves[0].bezier.front(), doc.curves[0].knots[0].p);
  const auto near = [](Vec2 p) { return std::abs(p.x) < 10.0 && std::abs(p.y) < 10.0; };
  for (const auto& g : scene.glyphs) EXPECT_TRUE(near(g.position)) << g.position.x;
  for (const auto& l : scene.polylines)
    for (const auto& p : l.points) EXPECT_TRUE(near(p)) << p.x;
  for (const auto* sets : {&scene.combTeeth, &scene.ticks})
    for (const auto& s : *sets)
      for (const auto& p : s.b) EXPECT_TRUE(near(p)) << p.x;
  // Everything of the first circle is there: 12 knots, 24 handle dots, 12 handle lines, and 12 x 17 teeth
  // but for the second of the two at each of the 11 joints passed in order (the same tooth twice, drawn once,
  // as the renderer would).
  EXPECT_EQ(scene.glyphs.size(), 36u);
  EXPECT_EQ(teethOf(scene), 12u * 17u - 11u);
  EXPECT_EQ(teethOf(whole), 2u * 12u * 17u);
  EXPECT_EQ(ticksOf(scene), 12u);
}

// ---- Finer than a pixel: merged ----

struct DenseCircle {
  static constexpr int kSegments = 100000;
  static constexpr double kCanvas = 200.0;  // Pixels, square.
  core::Document doc;
  render::View view;
  double radiusPx = 0.0;
  double lengthPx = 0.0;  // Of the circle on screen.
};

DenseCircle denseCircle(double wobble = 0.0, double period = 0.0) {
  DenseCircle c;
  c.doc = documentOf({circle(DenseCircle::kSegments, {0, 0}, 1.0, 1, wobble, period)});
  c.view = viewOf(box({-1.1, -1.1}, {1.1, 1.1}), {0, 0, DenseCircle::kCanvas, DenseCircle::kCanvas});
  c.radiusPx = c.view.scale();
  c.lengthPx = 2.0 * std::numbers::pi * c.radiusPx;
  return c;
}

TEST(SceneThroughAView, ADenseCombCostsPixelsNotSegments) {
  const DenseCircle c = denseCircle();
  app::SceneOptions o;
  o.knots = o.polygon = o.comb = true;
  const render::Scene whole = app::buildScene(c.doc, o);
  o.view = app::SceneView{c.view, 1.0};
  const render::Scene scene = app::buildScene(c.doc, o);
  ASSERT_EQ(teethOf(whole), 17u * DenseCircle::kSegments);

  // About one tooth and tick per kSegmentSpacingPx (3 px) of the circle (~690 px), an envelope point per
  // pixel, and a glyph of each kind per cell of 0.35 its size (3.85 px for a knot, 2.1 px for a handle dot),
  // not 1.7 million teeth and 100,000 knots.
  const double L = c.lengthPx, spacing = render::kSegmentSpacingPx;
  SCOPED_TRACE("circle of " + std::to_string(L) + " px");
  EXPECT_GE(static_cast<double>(teethOf(scene)), 0.5 * L / spacing);
  EXPECT_LE(static_cast<double>(teethOf(scene)), 2.0 * (L / spacing + 1.0));
  EXPECT_LE(static_cast<double>(ticksOf(scene)), L / spacing + 1.0);
  EXPECT_LE(static_cast<double>(polylinePointsOf(scene)), 3.0 * (L + 1.0) + 3.0 * L);  // Envelope, handle lines.
  std::size_t knots = 0, dots = 0;
  for (const auto& g : scene.glyphs) (g.shape == render::GlyphShape::HandleDot ? dots : knots)++;
  // A curve of length L passes through at most about 2 L / c cells of side c (each step to the next cell moves
  // one column or row of them) and at least L / (c √2).
  const double knotCell = app::kGlyphCellFraction * app::kKnotGlyphSizePx, dotCell = app::kGlyphCellFraction * 6.0;
  EXPECT_GE(static_cast<double>(knots), L / (knotCell * std::sqrt(2.0)));
  EXPECT_LE(static_cast<double>(knots), 2.0 * L / knotCell + 4.0);
  EXPECT_LE(static_cast<double>(dots), 2.0 * L / dotCell + 4.0);

  // The teeth kept are teeth of the comb: on the circle, pointing out, as long as the auto scale makes them
  // (15 % of the control extent, curvature 1 / radius).
  const double scale = 0.15 * std::sqrt(8.0) / 1.0;  // Extent: the diagonal of [-1, 1]^2 (within 1e-9).
  for (const auto& set : scene.combTeeth) {
    for (std::size_t i = 0; i < set.a.size(); ++i) {
      EXPECT_NEAR(glm::length(set.a[i]), 1.0, 1e-6);
      EXPECT_NEAR(glm::length(set.b[i]), 1.0 + scale, 1e-4);
    }
  }
  // Drawn, the two scenes cover the same region.
  const auto extent = [&](const render::Scene& s) {
    const render::SceneGeometry g = geometryOf(s, c.view, 1.0);
    core::Box<2> b;
    for (const auto& v : g.strokes.vertices) b.add(Vec2{v.x, v.y});
    return b;
  };
  const core::Box<2> merged = extent(scene), all = extent(whole);
  EXPECT_NEAR(merged.lo.x, all.lo.x, 1.0);
  EXPECT_NEAR(merged.lo.y, all.lo.y, 1.0);
  EXPECT_NEAR(merged.hi.x, all.hi.x, 1.0);
  EXPECT_NEAR(merged.hi.y, all.hi.y, 1.0);
}

TEST(SceneThroughAView, ACurveOfSubPixelSegmentsKeepsOnlyThePointsThePixelsNeed) {
  const DenseCircle c = denseCircle();
  // Flattened as the renderer flattens it, every point lies within kFlattenTolerancePx of the circle and so
  // does every chord (checked at its middle, the farthest point of a chord from a circle).
  const auto expectWithinTolerance = [](const render::CurveStroke& stroke, const render::View& view) {
    const render::PixelMap map(view, 1.0);
    const Vec2 centre = map.toPixels({0.0, 0.0});
    const double radius = map.pixelsPerUnit();
    render::FlatPath path;
    const render::FlattenOptions options{render::kFlattenTolerancePx, map.canvas(),
                                         render::strokeReach(stroke.widthPx) + render::kFlattenTolerancePx};
    flattenCubics(stroke.bezier, stroke.closed, map, options, path);
    std::size_t points = 0;
    for (const auto& run : path.runs) {
      for (std::uint32_t k = 0; k < run.count; ++k) {
        const Vec2 p = path.points[run.first + k];
        EXPECT_NEAR(glm::length(p - centre), radius, render::kFlattenTolerancePx + 1e-6);
        if (k + 1 < run.count || run.closed) {
          const Vec2 q = path.points[run.first + (k + 1) % run.count];
          EXPECT_GE(glm::length(0.5 * (p + q) - centre), radius - render::kFlattenTolerancePx - 1e-6);
        }
        ++points;
      }
    }
    return points;
  };
  app::SceneOptions o;
  o.view = app::SceneView{c.view, 1.0};
  const render::Scene scene = app::buildScene(c.doc, o);
  ASSERT_EQ(scene.curves.size(), 1u);
  EXPECT_TRUE(scene.curves[0].closed) << "nothing was cut: one closed stroke";
  // 100,000 segments as straight pieces no longer than a fraction of the circle's ~690 pixels.
  EXPECT_LT(scene.curves[0].bezier.size(), 3u * 2000u);
  EXPECT_GT(expectWithinTolerance(scene.curves[0], c.view), 100u);
  EXPECT_EQ(scene.curves[0].bezier.front(), c.doc.curves[0].knots[0].p);
  EXPECT_EQ(scene.curves[0].bezier.back(), c.doc.curves[0].knots[0].p);

  // Zoomed in on the right side (1000 px per unit; the segments are still a sixteenth of a pixel): what
  // leaves the canvas ends a stroke, and the strokes kept are within the tolerance too.
  app::SceneOptions zoomed;
  const render::View near = viewOf(box({0.9, -0.05}, {1.1, 0.05}), {0, 0, DenseCircle::kCanvas, 100});
  zoomed.view = app::SceneView{near, 1.0};
  const render::Scene part = app::buildScene(c.doc, zoomed);
  ASSERT_FALSE(part.curves.empty());
  std::size_t points = 0;
  for (const auto& stroke : part.curves) {
    EXPECT_FALSE(stroke.closed);
    points += expectWithinTolerance(stroke, near);
  }
  EXPECT_GE(points, 3u);  // 100 px of an arc of radius 1000 px: chords of about 40 px.
}

TEST(SceneThroughAView, MergedTeethKeepTheLongestOnBothSides) {
  // The radius wobbles every 40 segments: the curvature changes sign many times within a pixel.
  const DenseCircle c = denseCircle(2e-5, 2.0 * std::numbers::pi / 40.0);
  app::SceneOptions o;
  o.comb = true;
  const render::Scene whole = app::buildScene(c.doc, o);
  o.view = app::SceneView{c.view, 1.0};
  const render::Scene scene = app::buildScene(c.doc, o);
  EXPECT_LE(static_cast<double>(teethOf(scene)), 2.0 * (c.lengthPx + 1.0));
  // Teeth point outward where the curve bends towards the centre and inward where it bends away.
  const auto longest = [](const render::Scene& s, int side) {
    double best = 0.0;
    for (const auto& set : s.combTeeth)
      for (std::size_t i = 0; i < set.a.size(); ++i) {
        const Vec2 d = set.b[i] - set.a[i];
        if ((glm::dot(d, set.a[i]) > 0.0) == (side > 0)) best = std::max(best, glm::length(d));
      }
    return best;
  };
  for (int side : {-1, 1}) {
    const double all = longest(whole, side), kept = longest(scene, side);
    EXPECT_GT(all, 0.0);
    EXPECT_GE(kept, 0.99 * all) << "side " << side;
  }
}

TEST(SceneThroughAView, OneKnotGlyphPerPixelButSelectedAndHoveredOnesStay) {
  // 1000 knots on a circle 0.2 px across, ids 2 ... 1001.
  const core::Document doc = documentOf({circle(1000, {0, 0}, 0.001, 1)});
  app::SceneOptions o;
  o.knots = true;
  o.selected = {500};
  o.hovered = 700;
  const render::View view = viewOf(box({-1, -1}, {1, 1}), {0, 0, 200, 200});
  o.view = app::SceneView{view, 1.0};
  const render::Scene scene = app::buildScene(doc, o);
  std::size_t selected = 0, hovered = 0;
  for (const auto& g : scene.glyphs) {
    selected += g.selected;
    hovered += g.hovered;
  }
  EXPECT_EQ(selected, 1u);
  EXPECT_EQ(hovered, 1u);
  // The circle lies in at most 4 pixels: at most one ordinary glyph in each, and the two marked ones.
  EXPECT_LE(scene.glyphs.size(), 6u);
  EXPECT_GE(scene.glyphs.size(), 2u);
}

// ---- Bounds ----

TEST(SceneBuilderBounds, AreTheBoundsOfTheWholeScene) {
  core::Document wide = documentOf({circle(300, {0, 0}, 1.0, 1, 0.01, 0.7), circle(5, {3, 1}, 0.5, 1000)});
  wide.curves[1].comb.on = true;
  wide.curves[1].comb.scale = 0.3;  // Teeth reaching well beyond the curve.
  wide.curves[1].closed = false;
  struct Case {
    const char* name;
    core::Document doc;
    app::SceneOptions options;
  };
  app::SceneOptions editor;
  editor.editorStyle = true;
  app::SceneOptions layers;
  layers.comb = layers.polygon = layers.knots = true;
  app::SceneOptions curves;
  const std::vector<Case> cases = {{"lecture, editor style", lecture(), editor},
                                   {"lecture, comb, polygon and knots", lecture(), layers},
                                   {"lecture, curves", lecture(), curves},
                                   {"circles, editor style", wide, editor},
                                   {"circles, comb, polygon and knots", wide, layers},
                                   {"circles, curves", wide, curves}};
  for (const Case& c : cases) {
    const app::SceneBuilder builder(c.doc, c.options);
    const core::Box<2> fast = builder.bounds(), slow = app::sceneBounds(builder.build(std::nullopt));
    EXPECT_EQ(fast.lo, slow.lo) << c.name;
    EXPECT_EQ(fast.hi, slow.hi) << c.name;
  }
}

}  // namespace
}  // namespace continuum
