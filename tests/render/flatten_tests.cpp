// CPU tests of the renderer's geometry (render/flatten.hpp): flattening lies on the curve and within the
// tolerance both ways (checked against exact nearest points and dense sampling), culling drops what is off
// screen and keeps what is on it, closed curves close, a 10^4-segment spline flattens to a bounded number
// of points, and the stroke tessellation's per-vertex distances give the coverage the stroke contract asks
// for (checked by interpolating them on the CPU as the GPU does).
#include <cmath>
#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/bezier.hpp"
#include "render/flatten.hpp"
#include "test_scenes.hpp"

namespace continuum::render {
namespace {

using core::Vec2;
using testing::circleBezier;
using testing::makeView;

// Points of a flattened curve are computed by the same Bernstein formula the oracle minimizes; they lie on
// the curve up to rounding of pixel coordinates (|p| < 1e4 px -> 1e-12 px), far below this.
constexpr double kOnCurvePx = 1e-6;
// Dense sampling of a curve finds its distance to a polyline up to the sample spacing's sagitta; with 400
// samples per segment of at most a few thousand pixels that is < 1e-3 px.
constexpr double kSamplingSlackPx = 1e-3;

double distanceToSegment(Vec2 q, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = glm::dot(ab, ab);
  const double t = l2 > 0.0 ? std::clamp(glm::dot(q - a, ab) / l2, 0.0, 1.0) : 0.0;
  return glm::length(q - (a + t * ab));
}

// Distance from q to all runs of a path (closed runs include their closing chord).
double distanceToPath(const FlatPath& path, Vec2 q) {
  double best = 1e300;
  for (const FlatPath::Run& r : path.runs) {
    if (r.count == 1) best = std::min(best, glm::length(q - path.points[r.first]));
    const std::uint32_t chords = r.closed ? r.count : r.count - 1;
    for (std::uint32_t i = 0; i < chords; ++i) {
      const Vec2 a = path.points[r.first + i];
      const Vec2 b = path.points[r.first + (i + 1) % r.count];
      best = std::min(best, distanceToSegment(q, a, b));
    }
  }
  return best;
}

std::vector<Vec2> toPixels(std::span<const Vec2> bezier, const PixelMap& map) {
  std::vector<Vec2> out;
  for (const Vec2& p : bezier) out.push_back(map.toPixels(p));
  return out;
}

core::Bezier2 cubicAt(std::span<const Vec2> b, std::size_t s) {
  return core::Bezier2{{b[3 * s], b[3 * s + 1], b[3 * s + 2], b[3 * s + 3]}};
}

struct Deviation {
  double curveToPolyline = 0.0;  // Largest distance of a curve sample to the polyline.
  double polylineToCurve = 0.0;  // Largest distance of a polyline sample to the curve.
  double vertexToCurve = 0.0;    // Largest distance of a flattened vertex to the curve.
};

// Both one-sided distances between the curve (pixels) and the flattened path, restricted to the curve
// samples inside `within` (everything when it is empty).
Deviation measure(std::span<const Vec2> bezierPx, const FlatPath& path, const ScreenRect* within = nullptr,
                  int samplesPerSegment = 400) {
  Deviation d;
  const std::size_t segments = (bezierPx.size() - 1) / 3;
  for (std::size_t s = 0; s < segments; ++s) {
    const core::Bezier2 b = cubicAt(bezierPx, s);
    for (int i = 0; i <= samplesPerSegment; ++i) {
      const Vec2 p = core::evaluate(b, static_cast<double>(i) / samplesPerSegment);
      if (within != nullptr && !within->contains(p)) continue;
      d.curveToPolyline = std::max(d.curveToPolyline, distanceToPath(path, p));
    }
  }
  for (const FlatPath::Run& r : path.runs) {
    const std::uint32_t chords = r.closed ? r.count : (r.count > 0 ? r.count - 1 : 0);
    for (std::uint32_t i = 0; i < r.count; ++i) {
      d.vertexToCurve = std::max(d.vertexToCurve, testing::distanceToCubics(bezierPx, path.points[r.first + i]));
    }
    for (std::uint32_t i = 0; i < chords; ++i) {
      const Vec2 a = path.points[r.first + i];
      const Vec2 b = path.points[r.first + (i + 1) % r.count];
      for (int k = 1; k < 8; ++k) {
        d.polylineToCurve = std::max(d.polylineToCurve, testing::distanceToCubics(bezierPx, a + (k / 8.0) * (b - a)));
      }
    }
  }
  return d;
}

ScreenRect rectOf(Size s) {
  return {0.0, 0.0, static_cast<double>(s.width), static_cast<double>(s.height)};
}

struct NamedCurve {
  const char* name;
  std::vector<Vec2> bezier;
  bool closed;
};

std::vector<NamedCurve> shapeLibrary() {
  return {
      {"S curve", {{-3, -1}, {-1, 3}, {1, -3}, {3, 1}}, false},
      {"loop", {{-2, -1}, {4, 2}, {-4, 2}, {2, -1}}, false},
      {"cusp", {{-2, -1}, {2, 2}, {-2, 2}, {2, -1}}, false},
      {"backtracking line", {{-2, 0}, {3, 0}, {-3, 0}, {2, 0}}, false},
      {"tiny", {{0, 0}, {0.001, 0.002}, {0.002, -0.001}, {0.003, 0}}, false},
      {"circle", circleBezier({0, 0}, 2.5), true},
      {"two segments with a corner", {{-3, -2}, {-2, 1}, {-1, 2}, {0, 0}, {1, 2}, {2, 1}, {3, -2}}, false},
  };
}

TEST(Flatten, VerticesLieOnTheCurveAndChordsStayWithinTolerance) {
  const Size size{800, 600};
  std::printf("tolerance %.3f px, on-curve threshold %.0e px, sampling slack %.0e px\n", kFlattenTolerancePx,
              kOnCurvePx, kSamplingSlackPx);
  for (double scale : {10.0, 100.0, 1000.0}) {
    const View view = makeView(size, {0.0, 0.0}, scale);
    const PixelMap map(view, 1.0);
    for (const NamedCurve& c : shapeLibrary()) {
      FlatPath path;
      flattenCubics(c.bezier, c.closed, map, {kFlattenTolerancePx, rectOf(size), 2.0}, path);
      const std::vector<Vec2> px = toPixels(c.bezier, map);
      const ScreenRect visible = rectOf(size);
      if (path.runs.empty()) {  // Then no part of the curve may be visible.
        for (const Vec2& q : testing::samplesOfCubics(px, 400)) EXPECT_FALSE(visible.contains(q)) << c.name;
        continue;
      }
      const Deviation d = measure(px, path, &visible);
      SCOPED_TRACE(std::string(c.name) + " at scale " + std::to_string(scale));
      EXPECT_LE(d.vertexToCurve, kOnCurvePx);
      EXPECT_LE(d.curveToPolyline, kFlattenTolerancePx + kSamplingSlackPx);
      EXPECT_LE(d.polylineToCurve, kFlattenTolerancePx + kSamplingSlackPx);
    }
  }
}

TEST(Flatten, SeededRandomSplinesStayWithinTolerance) {
  std::mt19937_64 rng(20240607);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  const Size size{700, 700};
  const View view = makeView(size, {0.0, 0.0}, 100.0);
  const PixelMap map(view, 1.0);
  Deviation worst;
  for (int trial = 0; trial < 25; ++trial) {
    std::vector<Vec2> bezier;
    for (int i = 0; i < 10; ++i) bezier.push_back({coordinate(rng), coordinate(rng)});  // Three segments.
    FlatPath path;
    flattenCubics(bezier, false, map, {kFlattenTolerancePx, rectOf(size), 2.0}, path);
    const ScreenRect visible = rectOf(size);
    const Deviation d = measure(toPixels(bezier, map), path, &visible, 200);
    worst.vertexToCurve = std::max(worst.vertexToCurve, d.vertexToCurve);
    worst.curveToPolyline = std::max(worst.curveToPolyline, d.curveToPolyline);
    worst.polylineToCurve = std::max(worst.polylineToCurve, d.polylineToCurve);
  }
  std::printf("worst over 25 random splines: vertex %.2e px, curve->polyline %.4f px, polyline->curve %.4f px\n",
              worst.vertexToCurve, worst.curveToPolyline, worst.polylineToCurve);
  EXPECT_LE(worst.vertexToCurve, kOnCurvePx);
  EXPECT_LE(worst.curveToPolyline, kFlattenTolerancePx + kSamplingSlackPx);
  EXPECT_LE(worst.polylineToCurve, kFlattenTolerancePx + kSamplingSlackPx);
}

TEST(Flatten, CullingDropsOffscreenSegmentsAndKeepsVisibleOnes) {
  // 40 segments along x in [-20, 20]; a 400 x 300 view at 100 px/unit shows x in [-2, 2].
  std::vector<Vec2> bezier;
  for (int i = -20; i < 20; ++i) {
    const double x = i;
    bezier.push_back({x, 0.5 * std::sin(x)});
    bezier.push_back({x + 0.33, 1.0});
    bezier.push_back({x + 0.66, -1.0});
  }
  bezier.push_back({20.0, 0.5 * std::sin(20.0)});
  const Size size{400, 300};
  const View view = makeView(size, {0.0, 0.0}, 100.0);
  const PixelMap map(view, 1.0);
  const double margin = 3.0;
  FlatPath culled;
  flattenCubics(bezier, false, map, {kFlattenTolerancePx, rectOf(size), margin}, culled);
  FlatPath everything;
  flattenCubics(bezier, false, map, {kFlattenTolerancePx, {-1e6, -1e6, 2e6, 2e6}, margin}, everything);
  std::printf("visible part: %zu points in %zu run(s); whole curve: %zu points\n", culled.points.size(),
              culled.runs.size(), everything.points.size());
  ASSERT_EQ(culled.runs.size(), 1u);
  EXPECT_LT(culled.points.size() * 5, everything.points.size());
  // Kept points come from segments touching the grown clip: within one segment's extent (100 px) of it.
  for (const Vec2& p : culled.points) {
    EXPECT_GE(p.x, -margin - 100.0);
    EXPECT_LE(p.x, size.width + margin + 100.0);
  }
  // Everything visible is kept, within the tolerance.
  const ScreenRect visible = rectOf(size);
  const Deviation d = measure(toPixels(bezier, map), culled, &visible, 200);
  EXPECT_LE(d.curveToPolyline, kFlattenTolerancePx + kSamplingSlackPx);
  // A view that shows none of the curve keeps nothing.
  FlatPath none;
  flattenCubics(bezier, false, PixelMap(makeView(size, {0.0, 50.0}, 100.0), 1.0),
                {kFlattenTolerancePx, rectOf(size), margin}, none);
  EXPECT_TRUE(none.points.empty());
  EXPECT_TRUE(none.runs.empty());
}

TEST(Flatten, ClosedCurvesCloseAndJoinThroughTheirStartWhenCulled) {
  const std::vector<Vec2> circle = circleBezier({0.0, 0.0}, 1.0);
  const Size size{400, 300};
  {
    FlatPath path;
    flattenCubics(circle, true, PixelMap(makeView(size, {0.0, 0.0}, 100.0), 1.0),
                  {kFlattenTolerancePx, rectOf(size), 2.0}, path);
    ASSERT_EQ(path.runs.size(), 1u);
    EXPECT_TRUE(path.runs[0].closed);
    EXPECT_GT(glm::length(path.points.front() - path.points.back()), 1.0) << "the start point is not repeated";
  }
  {
    // Zoomed onto b_0 = (1, 0): the arcs far from it are culled; the two pieces through b_0 form one run
    // whose ends both lie outside the grown clip.
    const double margin = 2.0;
    FlatPath path;
    flattenCubics(circle, true, PixelMap(makeView(size, {1.0, 0.0}, 2000.0), 1.0),
                  {kFlattenTolerancePx, rectOf(size), margin}, path);
    ASSERT_EQ(path.runs.size(), 1u);
    const FlatPath::Run& r = path.runs[0];
    EXPECT_FALSE(r.closed);
    ScreenRect grown{-margin, -margin, size.width + 2 * margin, size.height + 2 * margin};
    EXPECT_FALSE(grown.contains(path.points[r.first]));
    EXPECT_FALSE(grown.contains(path.points[r.first + r.count - 1]));
  }
}

TEST(Flatten, TenThousandSegmentsSpanningTheScreenGiveBoundedPoints) {
  const core::BezierSpline2 spline = testing::waveSpline(10000);
  const std::vector<Vec2> bezier = testing::flatBezier(spline);
  const Size size{1600, 1000};
  const View view = makeView(size, {0.0, 0.0}, 100.0);
  const PixelMap map(view, 1.0);
  FlatPath path;
  flattenCubics(bezier, false, map, {kFlattenTolerancePx, rectOf(size), 2.0}, path);
  double lengthPx = 0.0;
  for (const core::Bezier2& b : spline.segments) lengthPx += core::arcLength(b, 1e-9) * 100.0;
  std::printf("10^4 segments, %.0f px of curve: %zu points in %zu run(s) (bounds: <= length / 2 px = %.0f, <= %d)\n",
              lengthPx, path.points.size(), path.runs.size(), lengthPx / 2.0, 10000 / 4);
  ASSERT_EQ(path.runs.size(), 1u);
  EXPECT_LE(static_cast<double>(path.points.size()), lengthPx / 2.0);
  EXPECT_LE(path.points.size(), 10000u / 4);
  // And still within the tolerance: every 50th segment sampled densely.
  const std::vector<Vec2> px = toPixels(bezier, map);
  double worst = 0.0;
  for (std::size_t s = 0; s < spline.segments.size(); s += 50) {
    const core::Bezier2 b = cubicAt(px, s);
    for (int i = 0; i <= 20; ++i) worst = std::max(worst, distanceToPath(path, core::evaluate(b, i / 20.0)));
  }
  EXPECT_LE(worst, kFlattenTolerancePx + kSamplingSlackPx);
}

TEST(Flatten, ExtremeZoomKeepsPointsNearTheViewAndOnTheCurve) {
  // A unit circle at 10^7 px per unit, looking at its top: the visible arc is nearly straight and the rest
  // of the circle is 10^7 px away.
  const std::vector<Vec2> circle = circleBezier({0.0, 0.0}, 1.0);
  const Size size{800, 600};
  const PixelMap map(makeView(size, {0.0, 1.0}, 1e7), 1.0);
  FlatPath path;
  flattenCubics(circle, true, map, {kFlattenTolerancePx, rectOf(size), 2.0}, path);
  std::printf("extreme zoom: %zu points in %zu run(s)\n", path.points.size(), path.runs.size());
  ASSERT_EQ(path.runs.size(), 1u);
  EXPECT_LE(path.points.size(), 64u);
  for (const Vec2& p : path.points) {
    EXPECT_LT(std::abs(p.x - 400.0), 2.0 * kMaxPieceSpanPx);
    EXPECT_LT(std::abs(p.y - 300.0), 2.0 * kMaxPieceSpanPx);
  }
  const std::vector<Vec2> px = toPixels(circle, map);
  const ScreenRect visible = rectOf(size);
  // Segment 0 and 1 meet at the top (0, 1); sample those two only (the others are culled far away).
  const std::vector<Vec2> top(px.begin(), px.begin() + 7);
  const Deviation d = measure(top, path, &visible, 4000);
  EXPECT_LE(d.curveToPolyline, kFlattenTolerancePx + kSamplingSlackPx);
  for (const Vec2& p : path.points) EXPECT_LE(testing::distanceToCubics(px, p), 1e-5);
}

TEST(Flatten, PolylinesMergeSubPixelPiecesAndKeepCorners) {
  const Size size{200, 200};
  const PixelMap map(makeView(size, {0.0, 0.0}, 100.0), 1.0);
  // 1000 points zigzagging by 0.01 px along 0.5 px: one or two points remain.
  std::vector<Vec2> zigzag;
  for (int i = 0; i < 1000; ++i) zigzag.push_back({0.005 * i / 1000.0, (i % 2 == 0 ? 1e-4 : -1e-4)});
  FlatPath merged;
  flattenPolyline(zigzag, false, map, {kFlattenTolerancePx, rectOf(size), 2.0}, merged);
  ASSERT_EQ(merged.runs.size(), 1u);
  EXPECT_LE(merged.points.size(), 2u);
  // A right angle keeps its corner exactly.
  const std::vector<Vec2> corner{{-0.5, 0.0}, {-0.25, 0.0}, {0.0, 0.0}, {0.0, 0.25}, {0.0, 0.5}};
  FlatPath kept;
  flattenPolyline(corner, false, map, {kFlattenTolerancePx, rectOf(size), 2.0}, kept);
  ASSERT_EQ(kept.points.size(), 3u);
  EXPECT_EQ(kept.points[1], map.toPixels({0.0, 0.0}));
  // Segments are clipped exactly: a long line through the view keeps its direction.
  FlatPath clipped;
  flattenPolyline(std::vector<Vec2>{{-100.0, -50.0}, {100.0, 50.0}}, false, map,
                  {kFlattenTolerancePx, rectOf(size), 2.0}, clipped);
  ASSERT_EQ(clipped.points.size(), 2u);
  for (const Vec2& p : clipped.points) {
    EXPECT_NEAR(p.y - 100.0, -0.5 * (p.x - 100.0), 1e-9);
    EXPECT_LE(std::abs(p.x - 100.0), 102.0 + 1e-9);
  }
}

TEST(Flatten, PolylinesThatMeetContinueOneRun) {
  const Size size{200, 200};
  const PixelMap map(makeView(size, {0.0, 0.0}, 100.0), 1.0);
  const FlattenOptions options{kPolylineMergePx, rectOf(size), 2.0};
  FlatPath path;
  flattenPolyline(std::vector<Vec2>{{-0.5, 0.0}, {0.0, 0.0}}, false, map, options, path);
  flattenPolyline(std::vector<Vec2>{{0.0, 0.0}, {0.0, 0.5}}, false, map, options, path, true);
  ASSERT_EQ(path.runs.size(), 1u);
  EXPECT_EQ(path.points.size(), 3u) << "the shared point is merged, the corner kept";
  // Without continuation, two runs.
  flattenPolyline(std::vector<Vec2>{{0.0, 0.5}, {0.5, 0.5}}, false, map, options, path);
  EXPECT_EQ(path.runs.size(), 2u);
  // A comb's 10^4 per-segment envelopes meeting end to end become a few runs in the scene geometry.
  const core::BezierSpline2 spline = testing::waveSpline(10000);
  Scene scene = testing::combScene(spline);
  scene.combTeeth.clear();
  scene.ticks.clear();
  scene.curves.clear();
  SceneGeometry g;
  buildSceneGeometry(scene, makeView({1600, 1000}, {0.0, 0.0}, 100.0), 1600, 1000, 1.0, g);
  std::printf("%zu envelopes -> %zu points, %zu triangles\n", scene.polylines.size(), g.counts.polylinePoints,
              g.strokes.triangleCount());
  EXPECT_LT(g.strokes.triangleCount(), scene.polylines.size() / 4);
}

TEST(Flatten, ClipSegment) {
  const ScreenRect r{0.0, 0.0, 10.0, 10.0};
  double t0 = 0.0, t1 = 0.0;
  ASSERT_TRUE(clipSegment({-5.0, 5.0}, {15.0, 5.0}, r, t0, t1));
  EXPECT_DOUBLE_EQ(t0, 0.25);
  EXPECT_DOUBLE_EQ(t1, 0.75);
  EXPECT_FALSE(clipSegment({-5.0, -1.0}, {15.0, -1.0}, r, t0, t1));
  EXPECT_FALSE(clipSegment({5.0, 20.0}, {20.0, 5.0}, r, t0, t1));  // Passes the corner outside.
  ASSERT_TRUE(clipSegment({2.0, 2.0}, {3.0, 3.0}, r, t0, t1));
  EXPECT_EQ(t0, 0.0);
  EXPECT_EQ(t1, 1.0);
}

// ---- Stroke tessellation, checked by interpolating the vertex attributes as the GPU does ----

struct Coverage {
  double value = 0.0;  // Largest coverage any triangle gives the point.
  bool covered = false;
};

// The fragment shader's formula (assets/shaders/stroke.frag.glsl).
double shade(const StrokeVertex& a, const StrokeVertex& b, const StrokeVertex& c, double wa, double wb, double wc) {
  const double along = wa * a.along + wb * b.along + wc * c.along;
  const double across = wa * a.across + wb * b.across + wc * c.across;
  const double ex = std::max(std::max(-along, along - c.length), 0.0);
  const double d = std::sqrt(ex * ex + across * across);
  const double h = std::max(static_cast<double>(c.halfWidth), 0.5);
  return std::clamp(h + 0.5 - d, 0.0, 1.0) * std::min(2.0 * c.halfWidth, 1.0);
}

Coverage coverageAt(const StrokeMesh& mesh, Vec2 q) {
  Coverage out;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const StrokeVertex& a = mesh.vertices[mesh.indices[t]];
    const StrokeVertex& b = mesh.vertices[mesh.indices[t + 1]];
    const StrokeVertex& c = mesh.vertices[mesh.indices[t + 2]];
    const Vec2 pa{a.x, a.y}, pb{b.x, b.y}, pc{c.x, c.y};
    const double area = (pb.x - pa.x) * (pc.y - pa.y) - (pc.x - pa.x) * (pb.y - pa.y);
    if (std::abs(area) < 1e-12) continue;
    const double wb = ((q.x - pa.x) * (pc.y - pa.y) - (pc.x - pa.x) * (q.y - pa.y)) / area;
    const double wc = ((pb.x - pa.x) * (q.y - pa.y) - (q.x - pa.x) * (pb.y - pa.y)) / area;
    const double wa = 1.0 - wb - wc;
    if (wa < -1e-9 || wb < -1e-9 || wc < -1e-9) continue;
    out.covered = true;
    out.value = std::max(out.value, shade(a, b, c, wa, wb, wc));
  }
  return out;
}

double distanceToPolyline(const std::vector<Vec2>& p, bool closed, Vec2 q) {
  double best = glm::length(q - p[0]);
  const std::size_t n = closed ? p.size() : p.size() - 1;
  for (std::size_t i = 0; i < n; ++i) best = std::min(best, distanceToSegment(q, p[i], p[(i + 1) % p.size()]));
  return best;
}

// Vertices are floats: positions round by ~1e-5 px here, so full coverage may come out that much below 1.
constexpr double kFloatCoverage = 1e-4;

TEST(StrokeTessellation, InterpolatedDistancesGiveTheContractedCoverage) {
  // Polylines in pixels: a gentle arc (all miters), a zigzag (round joins), a tight spiral (joins that
  // would fold), a single segment; widths from hairline to thick.
  std::vector<std::pair<const char*, std::vector<Vec2>>> shapes;
  std::vector<Vec2> arc, zigzag, spiral;
  for (int i = 0; i <= 40; ++i) arc.push_back({50.0 + 40.0 * std::cos(0.05 * i), 50.0 + 40.0 * std::sin(0.05 * i)});
  for (int i = 0; i <= 6; ++i) zigzag.push_back({10.0 + 12.0 * i, (i % 2 == 0) ? 20.0 : 60.0});
  for (int i = 0; i <= 60; ++i) {
    const double a = 0.3 * i, r = 2.0 + 0.4 * i;
    spiral.push_back({50.0 + r * std::cos(a), 50.0 + r * std::sin(a)});
  }
  shapes.push_back({"arc", arc});
  shapes.push_back({"zigzag", zigzag});
  shapes.push_back({"spiral", spiral});
  shapes.push_back({"segment", {{20.0, 30.0}, {70.0, 55.0}}});
  shapes.push_back({"closed pentagon", {{50.0, 5.0}, {95.0, 40.0}, {75.0, 95.0}, {25.0, 95.0}, {5.0, 40.0}}});
  for (double width : {0.5, 1.0, 2.0, 5.5, 12.0}) {
    for (const auto& [name, points] : shapes) {
      const bool closed = std::string(name).starts_with("closed");
      FlatPath path;
      path.points = points;
      path.runs.push_back({0, static_cast<std::uint32_t>(points.size()), closed});
      StrokeMesh mesh;
      strokePath(path, {width, Rgba{}}, mesh);
      const double h = 0.5 * std::max(width, kMinDrawnWidthPx);
      double worstInked = 0.0;  // Largest true distance of a point with coverage > 0, minus h.
      int gaps = 0;
      for (double y = -10.0; y < 110.0; y += 0.37) {
        for (double x = -10.0; x < 110.0; x += 0.37) {
          const Vec2 q{x, y};
          const double d = distanceToPolyline(points, closed, q);
          const Coverage c = coverageAt(mesh, q);
          if (c.value > 0.0) worstInked = std::max(worstInked, d - h);
          // Strokes thinner than kMinDrawnWidthPx are drawn at proportionally lower coverage.
          const double full = std::min(width / kMinDrawnWidthPx, 1.0);
          if (d <= h - 0.5 && c.value < full - kFloatCoverage) ++gaps;
        }
      }
      SCOPED_TRACE(std::string(name) + ", width " + std::to_string(width));
      // Coverage reaches 0.5 px past the edge, miter corners kMiterExcessPx more.
      EXPECT_LE(worstInked, 0.5 + kMiterExcessPx + kFloatCoverage);
      EXPECT_EQ(gaps, 0) << "points within h - 0.5 of the polyline without full coverage";
    }
  }
}

TEST(StrokeTessellation, GentleCurvesUseMitersAndSharpCornersRoundJoins) {
  // A closed 100-gon of radius 100 px: 3.6 degrees per vertex, every join a miter: two vertices a point.
  FlatPath circle;
  for (int i = 0; i < 100; ++i) {
    const double a = 2.0 * M_PI * i / 100.0;
    circle.points.push_back({100.0 + 100.0 * std::cos(a), 100.0 + 100.0 * std::sin(a)});
  }
  circle.runs.push_back({0, 100, true});
  StrokeMesh mesh;
  strokePath(circle, {2.0, Rgba{}}, mesh);
  EXPECT_EQ(mesh.vertices.size(), 200u);
  EXPECT_EQ(mesh.triangleCount(), 200u);
  // A right angle: two capped pieces of four vertices each, and a disc for the round join.
  FlatPath corner;
  corner.points = {{0.0, 0.0}, {50.0, 0.0}, {50.0, 50.0}};
  corner.runs.push_back({0, 3, false});
  mesh.clear();
  strokePath(corner, {2.0, Rgba{}}, mesh);
  EXPECT_EQ(mesh.vertices.size(), 12u);
  EXPECT_EQ(mesh.triangleCount(), 6u);
  // An open gentle arc: two triangles per piece, caps included.
  FlatPath arc = circle;
  arc.runs[0] = {0, 50, false};
  mesh.clear();
  strokePath(arc, {2.0, Rgba{}}, mesh);
  EXPECT_EQ(mesh.triangleCount(), 2u * 49);
  for (std::uint32_t i : mesh.indices) EXPECT_LT(i, mesh.vertices.size());
  // A single point is a dot; a segment one quad.
  FlatPath dot;
  dot.points = {{5.0, 5.0}};
  dot.runs.push_back({0, 1, false});
  mesh.clear();
  strokePath(dot, {3.0, Rgba{}}, mesh);
  EXPECT_EQ(mesh.triangleCount(), 2u);
  mesh.clear();
  strokeSegment({0.0, 0.0}, {10.0, 0.0}, {1.0, Rgba{}}, mesh);
  EXPECT_EQ(mesh.vertices.size(), 4u);
}

TEST(StrokeTessellation, DenseSegmentsAreThinnedAndCulled) {
  const Size size{200, 100};
  const PixelMap map(makeView(size, {0.0, 0.0}, 100.0), 1.0);
  // 1000 teeth 0.1 px apart, then 10 teeth 5 px apart, then 10 teeth far off screen.
  std::vector<Vec2> a, b;
  for (int i = 0; i < 1000; ++i) {
    a.push_back({-0.5 + 0.001 * i, 0.0});
    b.push_back({-0.5 + 0.001 * i, 0.3});
  }
  for (int i = 0; i < 10; ++i) {
    a.push_back({0.6 + 0.05 * i, 0.0});
    b.push_back({0.6 + 0.05 * i, 0.3});
  }
  for (int i = 0; i < 10; ++i) {
    a.push_back({50.0 + i, 0.0});
    b.push_back({50.0 + i, 0.3});
  }
  StrokeMesh mesh;
  const std::size_t drawn = strokeSegments(a, b, map, {1.0, Rgba{}}, rectOf(size), mesh);
  std::printf("drawn %zu of %zu segments (spacing %.2f px)\n", drawn, a.size(), kSegmentSpacingPx);
  EXPECT_LE(drawn, static_cast<std::size_t>(100.0 / kSegmentSpacingPx) + 1 + 10);
  // About one per kSegmentSpacingPx of the dense run (whose teeth are 0.1 px apart), and all sparse ones.
  EXPECT_GE(drawn, static_cast<std::size_t>(100.0 / (kSegmentSpacingPx + 0.1)) + 10);
  EXPECT_EQ(mesh.vertices.size(), 4 * drawn);
}

TEST(Grid, SpacingIsNearTheTargetAtPowersOfTen) {
  const GridSpacing at100 = gridSpacing(100.0, 25.0);
  EXPECT_DOUBLE_EQ(at100.minor, 0.2);
  EXPECT_DOUBLE_EQ(at100.major, 1.0);
  for (double scale = 1e-3; scale < 1e6; scale *= 1.37) {
    const GridSpacing g = gridSpacing(scale, 25.0);
    const double px = g.minor * scale;
    EXPECT_GE(px, 25.0 / std::sqrt(5.0) - 1e-9) << scale;
    EXPECT_LE(px, 25.0 * std::sqrt(5.0) + 1e-9) << scale;
    const double ratio = g.major / g.minor;
    EXPECT_TRUE(std::abs(ratio - 10.0) < 1e-9 || std::abs(ratio - 5.0) < 1e-9) << scale;
    const double exponent = std::log10(g.major);
    EXPECT_NEAR(exponent, std::round(exponent), 1e-9) << "major lines at a power of ten";
  }
}

TEST(Grid, MeshHasOneQuadPerVisibleLine) {
  Grid grid;
  grid.on = true;
  const Size size{400, 300};
  const PixelMap map(makeView(size, {0.0, 0.0}, 100.0), 1.0);
  StrokeMesh mesh;
  gridMesh(grid, map, rectOf(size), mesh);
  // Minor step 0.2: x in [-2, 2] -> 21 lines, y in [-1.5, 1.5] -> 15 lines; the axes are the lines at 0.
  EXPECT_EQ(mesh.vertices.size(), 4u * (21 + 15));
  grid.on = false;
  mesh.clear();
  gridMesh(grid, map, rectOf(size), mesh);
  EXPECT_TRUE(mesh.vertices.empty());
}

TEST(SceneGeometry, TenThousandSegmentsWithCombAndGlyphs) {
  const core::BezierSpline2 spline = testing::waveSpline(10000);
  const Scene scene = testing::combScene(spline, {true, true, 16});
  SceneGeometry g;
  buildSceneGeometry(scene, makeView({1600, 1000}, {0.0, 0.0}, 100.0), 1600, 1000, 1.0, g);
  std::printf(
      "curve points %zu, polyline points %zu, teeth+ticks drawn %zu of %zu, glyphs %zu, vertices %zu, "
      "triangles %zu\n",
      g.counts.curvePoints, g.counts.polylinePoints, g.counts.segments,
      scene.combTeeth[0].a.size() + scene.ticks[0].a.size(), g.counts.glyphs, g.strokes.vertices.size(),
      g.strokes.triangleCount());
  EXPECT_EQ(g.counts.glyphs, 10001u);
  EXPECT_LT(g.counts.segments, scene.combTeeth[0].a.size() / 2);
  for (std::uint32_t i : g.strokes.indices) ASSERT_LT(i, g.strokes.vertices.size());
}

TEST(Scene, ParseHexColour) {
  EXPECT_EQ(parseHexColour("#ff8000"), (Rgba{1.0f, 128 / 255.0f, 0.0f, 1.0f}));
  EXPECT_EQ(parseHexColour("#1F3A93"), (Rgba{0x1f / 255.0f, 0x3a / 255.0f, 0x93 / 255.0f, 1.0f}));
  EXPECT_EQ(parseHexColour("#00000080"), (Rgba{0.0f, 0.0f, 0.0f, 128 / 255.0f}));
  const Rgba black{0.0f, 0.0f, 0.0f, 1.0f};
  EXPECT_EQ(parseHexColour("ff8000"), black);
  EXPECT_EQ(parseHexColour("#ff80"), black);
  EXPECT_EQ(parseHexColour("#gg8000"), black);
  EXPECT_EQ(parseHexColour(nullptr), black);
  EXPECT_EQ(packColour({1.0f, 0.0f, 128 / 255.0f, 1.0f}), 0xff800000u | 0x000000ffu);
}

}  // namespace
}  // namespace continuum::render
