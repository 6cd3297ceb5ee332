// The scene cache (app/scene_cache.hpp): after random sequences of range updates (knots of an interpolate
// curve dragged through the controller, knots of a closed curve moved directly with the ranges passed) its
// scene is, element by element, the scene a fresh SceneBuilder builds of the same document with the same comb
// scale, at densities where nothing merges; where teeth merge the two differ by bounded counts only; a view
// change emits again, chunks off the canvas are left out, and a move on a long curve does work in proportion
// to what is visible. The expectations are whole builds (buildScene) and the renderer's exact clipping
// (render::clipSegment), never the cache's own output.
#include "app/scene_cache.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/controller.hpp"
#include "app/scene_builder.hpp"
#include "core/edit.hpp"
#include "render/flatten.hpp"

namespace continuum::app {
namespace {

using core::Vec2;
using render::ScreenRect;

constexpr std::size_t K = SceneCache::kChunkSegments;

/// An open `interpolate` curve through n points of a wave, x one unit apart from 0 (derived).
core::Curve waveCurve(int n, double amplitude, double period) {
  core::Curve c;
  c.id = 1;
  c.kind = core::CurveKind::Interpolate;
  for (int i = 0; i < n; ++i) {
    core::Knot k;
    k.id = 100 + i;
    k.p = {static_cast<double>(i), amplitude * std::sin(2.0 * std::numbers::pi * i / period)};
    k.in = k.out = k.p;
    k.t = i;
    k.mode = core::KnotMode::C2;
    c.knots.push_back(k);
  }
  EXPECT_TRUE(core::deriveInterpolation(c).ok());
  return c;
}

/// A closed `handles` curve of n C¹ knots on a circle of `radius` about the origin, the radius wobbling.
core::Curve ringCurve(int n, double radius) {
  core::Curve c;
  c.id = 2;
  c.closed = true;
  const double h = 4.0 / 3.0 * std::tan(std::numbers::pi / (2.0 * n));
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    const double r = radius * (1.0 + 0.01 * std::sin(7.0 * a));
    const Vec2 radial{std::cos(a), std::sin(a)}, tangent{-radial.y, radial.x};
    core::Knot k;
    k.id = 1000 + i;
    k.p = r * radial;
    k.in = k.p - h * r * tangent;
    k.out = k.p + h * r * tangent;
    k.t = i;
    k.mode = core::KnotMode::C1;
    c.knots.push_back(k);
  }
  c.tClose = n;
  return c;
}

core::Document documentOf(core::Curve c) {
  core::Document d;
  d.curves.push_back(std::move(c));
  return d;
}

SceneOptions editorOptions(const render::View& view) {
  SceneOptions o;
  o.editorStyle = true;
  o.comb = true;
  o.view = SceneView{view, 1.0};
  return o;
}

/// The whole build the cache's scene should equal: the same options with the cache's comb scale.
render::Scene wholeBuild(const core::Document& doc, SceneOptions options, const SceneCache& cache) {
  if (cache.combScale(0) > 0.0) options.combScale = cache.combScale(0);
  return buildScene(doc, options);
}

bool samePolyline(const render::Polyline& a, const render::Polyline& b) {
  return a.points == b.points && a.widthPx == b.widthPx && a.colour == b.colour && a.closed == b.closed;
}
bool sameGlyph(const render::Glyph& a, const render::Glyph& b) {
  return a.position == b.position && a.shape == b.shape && a.sizePx == b.sizePx && a.fill == b.fill &&
         a.outline == b.outline && a.selected == b.selected && a.hovered == b.hovered;
}
bool sameSet(const render::SegmentSet& a, const render::SegmentSet& b) {
  return a.a == b.a && a.b == b.b && a.widthPx == b.widthPx && a.colour == b.colour;
}

/// Whether the renderer draws nothing of a polyline: every piece clipped away (render::clipSegment) from the
/// canvas grown by the stroke's reach.
bool drawsNothing(const render::Polyline& line, const SceneView& v) {
  const render::PixelMap map(v.view, v.pixelRatio);
  const double reach = render::strokeReach(line.widthPx * v.pixelRatio);
  const ScreenRect& c = map.canvas();
  const ScreenRect grown{c.x - reach, c.y - reach, c.width + 2 * reach, c.height + 2 * reach};
  for (std::size_t i = 0; i + 1 < line.points.size(); ++i) {
    double t0 = 0.0, t1 = 1.0;
    if (render::clipSegment(map.toPixels(line.points[i]), map.toPixels(line.points[i + 1]), grown, t0, t1))
      return false;
  }
  return true;
}

/// Whether segment s of a stroke (points 3s ... 3s + 3) can reach the canvas (its control points' box, in
/// pixels, meets it grown by the stroke's reach and the flattening tolerance).
bool segmentReaches(const render::CurveStroke& stroke, std::size_t s, const SceneView& v) {
  const render::PixelMap map(v.view, v.pixelRatio);
  core::Box<2> box;
  for (int k = 0; k < 4; ++k) box.add(map.toPixels(stroke.bezier[3 * s + k]));
  const double m = render::strokeReach(stroke.widthPx * v.pixelRatio) + render::kFlattenTolerancePx;
  const ScreenRect& c = map.canvas();
  return !(box.hi.x < c.x - m || box.lo.x > c.x + c.width + m || box.hi.y < c.y - m || box.lo.y > c.y + c.height + m);
}

/// The cache's strokes are pieces of the whole build's ones: each a run of consecutive segments of one (through
/// its end on a closed curve), a whole closed curve only whole; together they hold every segment that reaches
/// the canvas.
void expectStrokesArePieces(const render::Scene& got, const render::Scene& want, const SceneView& v) {
  std::vector<std::vector<bool>> covered(want.curves.size());
  for (std::size_t w = 0; w < want.curves.size(); ++w) covered[w].assign((want.curves[w].bezier.size() - 1) / 3, false);
  for (const render::CurveStroke& g : got.curves) {
    bool found = false;
    for (std::size_t w = 0; w < want.curves.size() && !found; ++w) {
      const render::CurveStroke& s = want.curves[w];
      const std::size_t m = (s.bezier.size() - 1) / 3;
      if (g.widthPx != s.widthPx || !(g.colour == s.colour) || (g.closed && !s.closed)) continue;
      if (g.closed) {
        found = g.bezier == s.bezier;
        if (found) covered[w].assign(m, true);
        continue;
      }
      for (std::size_t o = 0; o < m && !found; ++o) {
        const std::size_t count = (g.bezier.size() - 1) / 3;
        if (count > m || (!s.closed && o + count > m)) continue;
        bool same = true;
        for (std::size_t k = 0; k < g.bezier.size() && same; ++k) same = g.bezier[k] == s.bezier[(3 * o + k) % (3 * m)];
        if (!same) continue;
        found = true;
        for (std::size_t j = 0; j < count; ++j) covered[w][(o + j) % m] = true;
      }
    }
    EXPECT_TRUE(found) << "a stroke of " << g.bezier.size() << " points that is no piece of the whole build's";
  }
  for (std::size_t w = 0; w < want.curves.size(); ++w)
    for (std::size_t s = 0; s < covered[w].size(); ++s)
      if (!covered[w][s]) {
        EXPECT_FALSE(segmentReaches(want.curves[w], s, v)) << "segment " << s << " is missing";
      }
}

/// The cache's scene is the whole build's, element by element, but for its strokes (pieces) and for tip
/// envelopes of which the renderer draws nothing, which it may leave out.
void expectSameScene(const render::Scene& got, const render::Scene& want, const SceneView& v) {
  EXPECT_TRUE(got.background == want.background);
  EXPECT_EQ(got.grid.on, want.grid.on);
  ASSERT_EQ(got.combTeeth.size(), want.combTeeth.size());
  for (std::size_t i = 0; i < got.combTeeth.size(); ++i)
    EXPECT_TRUE(sameSet(got.combTeeth[i], want.combTeeth[i]))
        << "teeth " << got.combTeeth[i].a.size() << " vs " << want.combTeeth[i].a.size();
  ASSERT_EQ(got.ticks.size(), want.ticks.size());
  for (std::size_t i = 0; i < got.ticks.size(); ++i)
    EXPECT_TRUE(sameSet(got.ticks[i], want.ticks[i]))
        << "ticks " << got.ticks[i].a.size() << " vs " << want.ticks[i].a.size();
  std::size_t k = 0;
  for (const render::Polyline& w : want.polylines) {
    if (k < got.polylines.size() && samePolyline(got.polylines[k], w)) {
      ++k;
      continue;
    }
    EXPECT_TRUE(drawsNothing(w, v)) << "polyline " << k << " of " << got.polylines.size() << " differs";
  }
  EXPECT_EQ(k, got.polylines.size()) << "polylines the whole build does not have";
  ASSERT_EQ(got.glyphs.size(), want.glyphs.size());
  for (std::size_t i = 0; i < got.glyphs.size(); ++i)
    EXPECT_TRUE(sameGlyph(got.glyphs[i], want.glyphs[i])) << "glyph " << i;
  expectStrokesArePieces(got, want, v);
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

// ---- Range updates ----

// 60 px per unit: a segment is ~60 px long, its 17 teeth 3.75 px apart (more than render::kSegmentSpacingPx),
// so nothing merges or thins. The canvas shows about 100 of the 400 segments, so some chunks are culled and
// the stroke is cut.
render::View waveView() {
  static_assert(render::kSegmentSpacingPx < 60.0 / 16);
  return render::View(ScreenRect{0, 0, 6000, 600}, Vec2{210.0, 0.0}, 60.0);
}

TEST(SceneCache, KnotsDraggedThroughTheControllerGiveTheSceneOfAWholeBuild) {
  const render::View view = waveView();
  Controller controller;
  controller.setDocument(documentOf(waveCurve(400, 3.0, 37.0)));
  SceneOptions options = editorOptions(view);
  SceneCache cache;
  cache.update(controller.document(), options, controller.takeSceneChanges());
  EXPECT_TRUE(cache.stats().rebuilt);
  expectSameScene(cache.scene(), wholeBuild(controller.document(), options, cache), *options.view);
  EXPECT_LT(cache.stats().visibleChunks, (400 + K - 1) / K);  // Some chunks are off the canvas.

  std::mt19937 random(7);
  // Knots at and beside chunk ends (63 | 64), and random ones; each dragged by a few random moves.
  std::vector<int> knots = {K - 1, K, 2 * K, 3 * K + 1};
  for (int i = 0; i < 4; ++i) knots.push_back(std::uniform_int_distribution<int>(170, 250)(random));
  for (const int j : knots) {
    SCOPED_TRACE("knot " + std::to_string(j));
    const Vec2 at = view.toScreen(controller.document().curves[0].knots[j].p);
    controller.pointerDown(view, at, Button::Left, {}, 10.0 * j);
    options.selected = controller.selection();
    ASSERT_EQ(options.selected.count(controller.document().curves[0].knots[j].id), 1u);
    const double scale = cache.combScale(0);
    for (int move = 0; move < 4; ++move) {
      const Vec2 to = at + Vec2{std::uniform_real_distribution<double>(-60.0, 60.0)(random),
                                std::uniform_real_distribution<double>(-60.0, 60.0)(random)};
      controller.pointerMove(view, to, {});
      options.hovered = controller.hoveredKnot();
      const SceneChanges changes = controller.takeSceneChanges();
      ASSERT_FALSE(changes.all);
      ASSERT_FALSE(changes.ranges.empty());
      cache.update(controller.document(), options, changes);
      EXPECT_FALSE(cache.stats().rebuilt);
      EXPECT_EQ(cache.combScale(0), scale);  // The auto scale holds still during the drag.
      if (move > 0) {
        EXPECT_LE(cache.stats().emittedSegments, 3 * K);  // The chunks the move changed.
      }
      expectSameScene(cache.scene(), wholeBuild(controller.document(), options, cache), *options.view);
    }
    controller.pointerUp(view, at, Button::Left, {});
    cache.update(controller.document(), options, controller.takeSceneChanges());
    EXPECT_TRUE(cache.stats().rebuilt);  // The drag's edit: everything again, with a new auto scale.
    expectSameScene(cache.scene(), wholeBuild(controller.document(), options, cache), *options.view);
  }
}

TEST(SceneCache, AClosedCurveChangedDirectlyWithItsRangesGivesTheSceneOfAWholeBuild) {
  // 300 segments on a circle of radius 100 units at 2 px per unit: ~4 px a segment. The view shows the part
  // about knot 0, so the cut stroke runs through the end of the curve and the ranges wrap.
  core::Document doc = documentOf(ringCurve(300, 100.0));
  const render::View view(ScreenRect{0, 0, 1200, 800}, Vec2{100.0, 0.0}, 40.0);
  SceneOptions options = editorOptions(view);
  options.comb = false;
  doc.curves[0].comb.on = true;  // The curve's own comb, its own scale.
  doc.curves[0].comb.scale = 50.0;
  SceneCache cache;
  cache.update(doc, options, {true, {}});
  expectSameScene(cache.scene(), wholeBuild(doc, options, cache), *options.view);

  std::mt19937 random(11);
  const int n = 300;
  for (int round = 0; round < 30; ++round) {
    SceneChanges changes;
    const int moved =
        round < 3 ? std::vector<int>{0, n - 1, 1}[round] : std::uniform_int_distribution<int>(-12, 12)(random);
    const int i = (moved + n) % n;
    core::Knot& k = doc.curves[0].knots[i];
    const Vec2 d{std::uniform_real_distribution<double>(-0.3, 0.3)(random),
                 std::uniform_real_distribution<double>(-0.3, 0.3)(random)};
    k.p += d, k.in += 0.5 * d, k.out += 2.0 * d;
    changes.ranges.push_back({0, (i + n - 1) % n, 2});  // The segments into and out of the knot.
    cache.update(doc, options, changes);
    SCOPED_TRACE("knot " + std::to_string(i));
    EXPECT_FALSE(cache.stats().rebuilt);
    EXPECT_LE(cache.stats().emittedSegments, 2 * K);
    expectSameScene(cache.scene(), wholeBuild(doc, options, cache), *options.view);
  }
}

TEST(SceneCache, ChangesOfShapeOrOfEverythingRebuild) {
  core::Document doc = documentOf(ringCurve(100, 10.0));
  const render::View view(ScreenRect{0, 0, 800, 600}, Vec2{0.0}, 20.0);
  const SceneOptions options = editorOptions(view);
  SceneCache cache;
  cache.update(doc, options, {});  // The first call builds everything.
  EXPECT_TRUE(cache.stats().rebuilt);
  cache.update(doc, options, {});
  EXPECT_FALSE(cache.stats().rebuilt);
  EXPECT_EQ(cache.stats().emittedSegments, 0u);  // Nothing changed: nothing emitted, nothing tested.
  EXPECT_EQ(cache.stats().testedChunks, 0u);
  core::Knot extra = doc.curves[0].knots.back();
  extra.id = 5000;
  doc.curves[0].knots.push_back(extra);  // A knot more, though no change says so.
  cache.update(doc, options, {});
  EXPECT_TRUE(cache.stats().rebuilt);
  cache.update(doc, options, {true, {}});
  EXPECT_TRUE(cache.stats().rebuilt);
  cache.update(doc, options, {false, {{0, 500, 1}}});  // A range beyond the curve.
  EXPECT_TRUE(cache.stats().rebuilt);
  expectSameScene(cache.scene(), wholeBuild(doc, options, cache), *options.view);
}

TEST(SceneCache, TheRendererDrawsWhatItDrawsOfAWholeBuild) {
  // Where nothing merges, the geometry the renderer makes of the cache's scene (its strokes cut, its hidden
  // envelopes left out) is the very geometry it makes of the whole build, vertex for vertex: for an open curve
  // and for a closed one, both cut on both sides. (Where the run of a closed curve goes through knot 0 the
  // renderer may merge away the vertex at knot 0, where of the whole stroke it joins two runs.)
  struct Case {
    core::Document doc;
    render::View view;
  };
  core::Document ring = documentOf(ringCurve(300, 100.0));
  ring.curves[0].comb.on = true;
  ring.curves[0].comb.scale = 50.0;
  const Case cases[] = {{documentOf(waveCurve(400, 3.0, 37.0)), waveView()},
                        {ring, render::View(ScreenRect{0, 0, 1200, 800}, Vec2{0.0, 100.0}, 40.0)}};
  for (const Case& c : cases) {
    const SceneOptions options = editorOptions(c.view);
    SceneCache cache;
    cache.update(c.doc, options, {true, {}});
    const ScreenRect& canvas = c.view.canvas();
    const int w = static_cast<int>(canvas.x + canvas.width), h = static_cast<int>(canvas.y + canvas.height);
    render::SceneGeometry got, want;
    render::buildSceneGeometry(cache.scene(), c.view, w, h, 1.0, got);
    render::buildSceneGeometry(wholeBuild(c.doc, options, cache), c.view, w, h, 1.0, want);
    ASSERT_EQ(got.strokes.vertices.size(), want.strokes.vertices.size());
    for (std::size_t i = 0; i < got.strokes.vertices.size(); ++i) {
      const render::StrokeVertex &u = got.strokes.vertices[i], &v = want.strokes.vertices[i];
      ASSERT_TRUE(u.x == v.x && u.y == v.y && u.along == v.along && u.across == v.across && u.length == v.length &&
                  u.halfWidth == v.halfWidth && u.colour == v.colour)
          << "vertex " << i;
    }
    EXPECT_EQ(got.strokes.indices, want.strokes.indices);
    EXPECT_EQ(got.glyphs.size(), want.glyphs.size());
  }
}

// ---- Views ----

TEST(SceneCache, AViewChangeEmitsTheVisibleChunksAgain) {
  const core::Document doc = documentOf(waveCurve(400, 3.0, 37.0));
  render::View view = waveView();
  SceneOptions options = editorOptions(view);
  SceneCache cache;
  cache.update(doc, options, {true, {}});
  const std::size_t chunks = (399 + K - 1) / K;
  view.panBy({-1500.0, 0.0});
  options.view = SceneView{view, 1.0};
  cache.update(doc, options, {});
  EXPECT_FALSE(cache.stats().rebuilt);
  EXPECT_EQ(cache.stats().testedChunks, chunks);
  EXPECT_EQ(cache.stats().emittedSegments, cache.stats().visibleSegments);
  expectSameScene(cache.scene(), wholeBuild(doc, options, cache), *options.view);
  // A pixel ratio of 2 is another view too; a selection and a hover emit again as well.
  options.view = SceneView{view, 2.0};
  cache.update(doc, options, {});
  EXPECT_EQ(cache.stats().emittedSegments, cache.stats().visibleSegments);
  expectSameScene(cache.scene(), wholeBuild(doc, options, cache), *options.view);
  options.selected = {100 + 250};
  options.hovered = 100 + 251;
  cache.update(doc, options, {});
  EXPECT_EQ(cache.stats().emittedSegments, cache.stats().visibleSegments);
  EXPECT_FALSE(cache.stats().rebuilt);
  expectSameScene(cache.scene(), wholeBuild(doc, options, cache), *options.view);
  // The grid alone changes nothing but the grid.
  options.editorGrid = false;
  cache.update(doc, options, {});
  EXPECT_EQ(cache.stats().emittedSegments, 0u);
  EXPECT_FALSE(cache.scene().grid.on);
}

TEST(SceneCache, ChunksOffTheCanvasAreLeftOut) {
  // Without a comb a chunk reaches the canvas by its stroke, handles and glyphs alone.
  const core::Document doc = documentOf(waveCurve(1000, 3.0, 37.0));
  const render::View view(ScreenRect{0, 0, 800, 600}, Vec2{500.0, 0.0}, 40.0);  // x in [490, 510].
  SceneOptions options = editorOptions(view);
  options.comb = false;
  SceneCache cache;
  cache.update(doc, options, {true, {}});
  // The canvas shows 20 segments; their chunks (one or two), and none beyond the neighbours.
  EXPECT_LE(cache.stats().visibleChunks, 2u);
  EXPECT_GE(cache.stats().visibleChunks, 1u);
  EXPECT_EQ(cache.stats().testedChunks, (999 + K - 1) / K);
  const render::Scene& scene = cache.scene();
  const render::PixelMap map(view, 1.0);
  for (const render::Glyph& g : scene.glyphs) {
    const Vec2 p = map.toPixels(g.position);
    EXPECT_TRUE(p.x > -20 && p.x < 820 && p.y > -20 && p.y < 620) << p.x << ", " << p.y;
  }
  expectSameScene(scene, wholeBuild(doc, options, cache), *options.view);
  // Far from the canvas nothing is drawn at all.
  const render::View away(ScreenRect{0, 0, 800, 600}, Vec2{500.0, 1000.0}, 40.0);
  options.view = SceneView{away, 1.0};
  cache.update(doc, options, {});
  EXPECT_EQ(cache.stats().visibleChunks, 0u);
  EXPECT_TRUE(cache.scene().curves.empty() && cache.scene().glyphs.empty() && cache.scene().polylines.empty());
}

TEST(SceneCache, WithoutAViewItIsTheWholeBuild) {
  const core::Document doc = documentOf(ringCurve(150, 10.0));
  SceneOptions options;
  options.knots = options.polygon = options.comb = true;
  SceneCache cache;
  const render::Scene& got = cache.update(doc, options, {});
  const render::Scene want = buildScene(doc, options);
  ASSERT_EQ(got.polylines.size(), want.polylines.size());
  for (std::size_t i = 0; i < got.polylines.size(); ++i) EXPECT_TRUE(samePolyline(got.polylines[i], want.polylines[i]));
  ASSERT_EQ(got.curves.size(), 1u);
  EXPECT_EQ(got.curves[0].bezier, want.curves[0].bezier);
  EXPECT_EQ(teethOf(got), teethOf(want));
  EXPECT_EQ(got.glyphs.size(), want.glyphs.size());
}

// ---- Where teeth merge ----

TEST(SceneCache, WhereTeethMergeOnlyChunkEndsDiffer) {
  // 10^5 segments on a circle 200 px across: ~145 segments a pixel, every tooth merged (as
  // SceneThroughAView.ADenseCombCostsPixelsNotSegments).
  core::Document doc = documentOf(ringCurve(100000, 1.0));
  const core::Box<2> world{Vec2{-1.1, -1.1}, Vec2{1.1, 1.1}};
  const render::View view = render::View::fitting(world, ScreenRect{0, 0, 200, 200});
  const SceneOptions options = editorOptions(view);
  SceneCache cache;
  cache.update(doc, options, {true, {}});
  std::mt19937 random(3);
  for (int round = 0; round < 3; ++round) {
    const render::Scene want = wholeBuild(doc, options, cache);
    const render::Scene& got = cache.scene();
    const std::size_t ends = cache.stats().visibleChunks;  // Chunk ends at most this many.
    SCOPED_TRACE("round " + std::to_string(round) + ", " + std::to_string(ends) + " chunks");
    // Glyphs and handle lines merge over the whole scene as a whole build merges them: the same ones.
    ASSERT_EQ(got.glyphs.size(), want.glyphs.size());
    for (std::size_t i = 0; i < got.glyphs.size(); ++i) EXPECT_TRUE(sameGlyph(got.glyphs[i], want.glyphs[i]));
    const auto handleLines = [](const render::Scene& s) {
      std::vector<render::Polyline> lines;
      for (const auto& l : s.polylines)
        if (l.widthPx == 1.0f) lines.push_back(l);  // Handle lines (envelopes are 1.5 px wide).
      return lines;
    };
    const auto a = handleLines(got), b = handleLines(want);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(samePolyline(a[i], b[i]));
    // The cache keeps the curve's own Bezier points (a drag patches them chunk by chunk); a whole build
    // through a view flattens runs of sub-pixel segments into far fewer straight pieces (render's memory).
    ASSERT_EQ(got.curves.size(), 1u);
    EXPECT_EQ(got.curves[0].bezier.size(), 3u * 100000u + 1u);
    std::size_t wholePoints = 0;
    for (const auto& c : want.curves) wholePoints += c.bezier.size();
    EXPECT_LT(wholePoints, got.curves[0].bezier.size() / 10);
    // Teeth and ticks: a place split at a chunk end keeps at most kTeethPerPixel on either side where the
    // whole build keeps two, and the thinner starting afresh there draws one more or one fewer; here the
    // chunks are finer than a pixel (~0.44 px), so each keeps its own extremes: about 2 teeth and a tick each.
    const std::size_t slack = (2 * kTeethPerPixel + 1) * ends;
    EXPECT_LE(teethOf(got), teethOf(want) + slack);
    EXPECT_GE(teethOf(got) + ends, teethOf(want));
    EXPECT_LE(ticksOf(got), ticksOf(want) + slack);
    EXPECT_GE(ticksOf(got) + ends, ticksOf(want));
    EXPECT_LE(teethOf(got), 2 * ends + 2 * 700);  // Two a chunk or two a pixel of the ~690 px circle.

    // Knots moved directly, their ranges passed.
    SceneChanges changes;
    for (int m = 0; m < 5; ++m) {
      const int i = std::uniform_int_distribution<int>(0, 99999)(random);
      doc.curves[0].knots[i].p *= 1.001;
      changes.ranges.push_back({0, (i + 99999) % 100000, 2});
    }
    cache.update(doc, options, changes);
    EXPECT_FALSE(cache.stats().rebuilt);
  }
}

// ---- Work ----

TEST(SceneCache, AMoveOnALongCurveCostsWhatIsVisible) {
  // 10^5 segments; the canvas shows about 50 of them about knot 50,000.
  Controller controller;
  controller.setDocument(documentOf(waveCurve(100001, 3.0, 37.0)));
  const core::Curve& curve = controller.document().curves[0];
  const render::View view(ScreenRect{0, 0, 1200, 800}, curve.knots[50000].p, 24.0);
  SceneOptions options = editorOptions(view);
  options.combScale = 2.0;  // Teeth of a few pixels (the wave's curvature is at most ~0.09 per unit).
  SceneCache cache;
  cache.update(controller.document(), options, controller.takeSceneChanges());
  EXPECT_EQ(cache.stats().recomputedSegments, 100000u);
  EXPECT_LE(cache.stats().visibleSegments, 3 * K);

  const Vec2 at = view.toScreen(curve.knots[50000].p);
  controller.pointerDown(view, at, Button::Left, {}, 0.0);
  options.selected = controller.selection();
  cache.update(controller.document(), options, controller.takeSceneChanges());  // The selection: all tested.
  EXPECT_EQ(cache.stats().testedChunks, (100000 + K - 1) / K);
  for (int move = 1; move <= 6; ++move) {
    controller.pointerMove(view, at + Vec2{0.0, 10.0 * move}, {});
    cache.update(controller.document(), options, controller.takeSceneChanges());
    const SceneCache::Stats& s = cache.stats();
    SCOPED_TRACE("move " + std::to_string(move));
    EXPECT_FALSE(s.rebuilt);
    EXPECT_LE(s.recomputedSegments, 2 * K);  // What the solver changed (a few dozen segments).
    EXPECT_LE(s.testedChunks, 3u);
    EXPECT_LE(s.emittedSegments, 3 * K);
    EXPECT_LE(s.visibleSegments, 3 * K);
  }
  expectSameScene(cache.scene(), wholeBuild(controller.document(), options, cache), *options.view);
}

}  // namespace
}  // namespace continuum::app
