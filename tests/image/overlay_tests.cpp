// The continuity overlays drawn by `render --editor-style` (docs/cli.md `overlays`), checked against closed
// forms through FORMAT.md's pixel mapping: the particle's centre at x(t), the velocity arrow's tip at
// x + s x′(t), the osculating circle's radius 1/κ at the end of a cubic quarter circle (MATH.md §2's end
// curvature) and at the vertex of y = x², the A-frame apexes d⁻, d⁺ of a C² joint (one cubic split in
// two) and of a C¹-only joint, and the G² triangles: their areas measured from the lines drawn, against the
// areas by hand, core::jointConstruction's numbers and the classifier's verdict (G² or not). The documents are written
// here from the test's own numbers; the colours are those app/overlay_scene.hpp promises. The renderer draws a glyph
// about the pixel centre nearest to its position (render::buildSceneGeometry), so a glyph's centre is checked to 0.5 px
// along each axis. Every check prints the bound it used and what it measured.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/bezier.hpp"
#include "core/continuity.hpp"
#include "core/document.hpp"
#include "core/kinematics.hpp"
#include "image_support.hpp"

namespace continuum::imagetest {
namespace {

struct Colour {
  int r, g, b;
};
// app/overlay_scene.hpp's colours in 8-bit sRGB (channel × 255, rounded).
constexpr Colour kParticle{217, 26, 26};
constexpr Colour kVelocityBefore{26, 82, 217};
constexpr Colour kCircleBefore{115, 71, 173};
constexpr Colour kDBefore{217, 26, 115};
constexpr Colour kDAfter{26, 82, 217};
constexpr Colour kTriangles{140, 51, 179};
constexpr Colour kC1Handles{38, 158, 51};
constexpr Colour kAFrame{217, 107, 0};

/// Within `tol` levels of the colour in every channel: the core of a mark, not its anti-aliased fringe.
bool near(Rgb p, Colour c, int tol) {
  return std::abs(p[0] - c.r) <= tol && std::abs(p[1] - c.g) <= tol && std::abs(p[2] - c.b) <= tol;
}

/// The pixel centres (continuous pixel coordinates) of every pixel near the colour.
std::vector<Vec2> pixelsOf(const Image& image, Colour c, int tol) {
  std::vector<Vec2> out;
  for (int r = 0; r < image.height; ++r)
    for (int col = 0; col < image.width; ++col)
      if (near(image.at(col, r), c, tol)) out.emplace_back(col + 0.5, r + 0.5);
  return out;
}

/// The larger of the per-axis distances, pixels: what a glyph's centre is held to (0.5 px along each axis).
double axisDistance(Vec2 a, Vec2 b) {
  return std::max(std::abs(a.x - b.x), std::abs(a.y - b.y));
}

Vec2 centroid(const std::vector<Vec2>& points) {
  Vec2 sum(0.0);
  for (const Vec2& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

std::string num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}
std::string point(Vec2 p) {
  std::string s(1, '[');  // Built with +=: GCC 12 reports a false -Wrestrict on "[" + std::string.
  s += num(p.x);
  s += ", ";
  s += num(p.y);
  s += ']';
  return s;
}

/// A one-curve document of cubic segments given by their knots (p, in, out, t) and the overlays object.
struct TestKnot {
  Vec2 p, in, out;
  double t;
};
std::string document(const std::vector<TestKnot>& knots, const std::string& overlays) {
  std::string s = R"({"format": "continuum-document", "version": 1, "overlays": )" + overlays +
                  R"(, "curves": [{"id": 1, "kind": "handles", "knots": [)";
  for (std::size_t i = 0; i < knots.size(); ++i) {
    const TestKnot& k = knots[i];
    if (i > 0) s += ", ";
    s += R"({"id": )" + std::to_string(i + 2) + R"(, "p": )" + point(k.p) + R"(, "in": )" + point(k.in) +
         R"(, "out": )" + point(k.out) + R"(, "t": )" + num(k.t) + R"(, "mode": "c0"})";
  }
  return s + R"(], "style": {"width": 2, "color": "#1f3a93"}}]})";
}

// y = x² as one cubic over t in [-1, 1]: x(t) = (t, t²), x′ = (1, 2t).
std::vector<TestKnot> parabola() {
  return {{Vec2(-1, 1), Vec2(-1, 1), Vec2(-1.0 / 3, -1.0 / 3), -1.0},
          {Vec2(1, 1), Vec2(1.0 / 3, -1.0 / 3), Vec2(1, 1), 1.0}};
}

const std::vector<std::string> kParabolaView{"--editor-style", "--view", "-1.25,-0.75,1.25,1.75", "--size", "400x400"};

TEST(RenderOverlay, ParticleCentreAndVelocityTip) {
  const double t = 0.37, scale = 0.25;
  const std::string doc = writeOutputFile(
      "overlay_particle.continuum.json",
      document(parabola(),
               R"({"curve": 1, "t": 0.37, "particle": true, "velocity_scale": 0.25, "acceleration_scale": 0.01})"));
  const RenderRun run = runRender("overlay_particle", doc, kParabolaView);
  ASSERT_TRUE(run.image) << describe(run);
  const PixelMapping m(-1.25, -0.75, 1.25, 1.75, 400, 400);

  const std::vector<Vec2> fill = pixelsOf(*run.image, kParticle, 30);
  ASSERT_GT(fill.size(), 20u) << "no particle drawn; " << describe(run);
  const Vec2 expected = m.toPixel(Vec2(t, t * t)), got = centroid(fill);
  std::cout << "[overlay] particle at t = 0.37: centre of " << fill.size() << " fill pixels at (" << got.x << ", "
            << got.y << "), x(t) at (" << expected.x << ", " << expected.y << "): " << axisDistance(got, expected)
            << " px along the farther axis (bound 0.5)\n";
  EXPECT_LE(axisDistance(got, expected), 0.5);

  // The tip at x + s x′ = (0.5, 0.25) + 0.25 (1, 1). Pixel centres in the arrow's colour lie within w/2 + 1 px
  // beyond it along the arrow (the 2 px shaft's cap, a pixel's reach), and the farthest is within 1.5 px of it.
  const Vec2 tip = m.toPixel(Vec2(t, t * t) + scale * Vec2(1.0, 2 * t));
  const Vec2 from = expected, dir = (tip - from) / glm::length(tip - from);
  double farthest = -1e9;
  for (const Vec2& p : pixelsOf(*run.image, kVelocityBefore, 40))
    farthest = std::max(farthest, glm::dot(p - from, dir));
  const double length = glm::length(tip - from);
  std::cout << "[overlay] velocity arrow: farthest arrow pixel " << farthest << " px along it, tip at " << length
            << " px (bound 1.5)\n";
  EXPECT_NEAR(farthest, length, 1.5);
}

/// The mean and the spread of the distances (pixels) from `centre` of the pixels of the circle's colour that
/// lie within `band` px of `radius`.
struct Ring {
  int count = 0;
  double mean = 0.0, worst = 0.0;
};
Ring ringAround(const Image& image, Vec2 centre, double radius, double band) {
  Ring r;
  for (const Vec2& p : pixelsOf(image, kCircleBefore, 30)) {
    const double d = glm::length(p - centre);
    if (std::abs(d - radius) > band) continue;
    ++r.count;
    r.mean += d;
    r.worst = std::max(r.worst, std::abs(d - radius));
  }
  if (r.count > 0) r.mean /= r.count;
  return r;
}

TEST(RenderOverlay, OsculatingCircleAtTheParabolasVertex) {
  const std::string doc =
      writeOutputFile("overlay_vertex.continuum.json",
                      document(parabola(), R"({"curve": 1, "t": 0, "particle": true, "velocity_scale": 0.1})"));
  const RenderRun run = runRender("overlay_vertex", doc, kParabolaView);
  ASSERT_TRUE(run.image) << describe(run);
  const PixelMapping m(-1.25, -0.75, 1.25, 1.75, 400, 400);
  // κ = 2 at the vertex: the centre (0, 1/2), radius 1/2 = 80 px.
  const double radius = 0.5 * m.pixelsPerUnit();
  const Ring ring = ringAround(*run.image, m.toPixel(Vec2(0, 0.5)), radius, 10.0);
  std::cout << "[overlay] vertex circle: " << ring.count << " px at mean distance " << ring.mean
            << " px from (0, 1/2), 1/κ = " << radius << " px (bound 1); farthest off " << ring.worst
            << " px (bound 2)\n";
  ASSERT_GT(ring.count, 200);
  EXPECT_NEAR(ring.mean, radius, 1.0);
  EXPECT_LE(ring.worst, 2.0);
}

TEST(RenderOverlay, OsculatingCircleAtTheEndOfACubicQuarterCircle) {
  // The quarter circle of radius 1 with handles k = 4(√2 − 1)/3: at u = 0 MATH.md §2 gives
  // κ = (4/3) area(b₀, b₁, b₂)/k³ = (2/3)(1 − k)/k² = 0.9786, centre (1 − 1/κ, 0): 1/κ = 1.0219, 4.4 px more
  // than the nominal radius at 200 px per unit, which the 1 px bound tells apart.
  const double k = 4.0 * (std::sqrt(2.0) - 1.0) / 3.0, kappa = 2.0 / 3.0 * (1 - k) / (k * k);
  const std::vector<TestKnot> arc{{Vec2(1, 0), Vec2(1, 0), Vec2(1, k), 0.0},
                                  {Vec2(0, 1), Vec2(k, 1), Vec2(0, 1), std::numbers::pi / 2}};
  const std::string doc = writeOutputFile(
      "overlay_arc.continuum.json", document(arc, R"({"curve": 1, "t": 0, "particle": true, "velocity_scale": 0.1})"));
  const RenderRun run =
      runRender("overlay_arc", doc, {"--editor-style", "--view", "-1.5,-1.5,1.5,1.5", "--size", "600x600"});
  ASSERT_TRUE(run.image) << describe(run);
  const PixelMapping m(-1.5, -1.5, 1.5, 1.5, 600, 600);
  const double radius = m.pixelsPerUnit() / kappa;
  const Ring ring = ringAround(*run.image, m.toPixel(Vec2(1 - 1 / kappa, 0)), radius, 10.0);
  std::cout << "[overlay] quarter-circle end: " << ring.count << " px at mean distance " << ring.mean
            << " px, 1/κ = " << radius << " px (bound 1; the nominal radius is " << m.pixelsPerUnit()
            << " px); farthest off " << ring.worst << " px (bound 2)\n";
  ASSERT_GT(ring.count, 500);
  EXPECT_NEAR(ring.mean, radius, 1.0);
  EXPECT_LE(ring.worst, 2.0);
}

// One cubic b split at u = 0.3 (the test's own de Casteljau): C² at the joint, where d⁻ = d⁺ = the apex
// 0.7 b₁ + 0.3 b₂. Moving b⁺₂ by v keeps C¹ and moves d⁺ by −(0.3/0.7) v.
struct Apexes {
  Vec2 before, after;  ///< Centroids of the d⁻ disc and the d⁺ ring, pixels.
  std::size_t discPixels = 0, ringPixels = 0;
};
Apexes renderAFrame(const std::string& name, Vec2 shift, const PixelMapping& m) {
  const Vec2 b[4] = {Vec2(0, 0), Vec2(1, 2), Vec2(3, 2.5), Vec2(4, 0)};
  const double s = 0.3;
  const auto lerp = [&](Vec2 a, Vec2 c) { return (1 - s) * a + s * c; };
  const Vec2 b01 = lerp(b[0], b[1]), b12 = lerp(b[1], b[2]), b23 = lerp(b[2], b[3]);
  const Vec2 l2 = lerp(b01, b12), r1 = lerp(b12, b23), mid = lerp(l2, r1);
  const std::vector<TestKnot> knots{{b[0], b[0], b01, 0.0}, {mid, l2, r1, s}, {b[3], b23 + shift, b[3], 1.0}};
  const std::string doc = writeOutputFile(name + ".continuum.json", document(knots, R"({"construction": 3})"));
  const RenderRun run =
      runRender(name, doc, {"--editor-style", "--view", "-0.487,-0.737,4.513,2.763", "--size", "500x350"});
  Apexes a;
  EXPECT_TRUE(run.image) << describe(run);
  if (!run.image) return a;
  const std::vector<Vec2> disc = pixelsOf(*run.image, kDBefore, 30), ring = pixelsOf(*run.image, kDAfter, 30);
  a.discPixels = disc.size();
  a.ringPixels = ring.size();
  if (!disc.empty()) a.before = centroid(disc);
  if (!ring.empty()) a.after = centroid(ring);
  (void)m;
  return a;
}

TEST(RenderOverlay, AFrameApexesCoincideAtAC2JointAndNotAtAC1OnlyJoint) {
  // A view off the round numbers, so that the apex does not fall on a pixel corner (where a snapped glyph is
  // exactly 0.5 px off along both axes).
  const PixelMapping m(-0.487, -0.737, 4.513, 2.763, 500, 350);
  const Vec2 apex = m.toPixel(0.7 * Vec2(1, 2) + 0.3 * Vec2(3, 2.5));
  const Apexes c2 = renderAFrame("overlay_aframe_c2", Vec2(0.0), m);
  ASSERT_GT(c2.discPixels, 10u);
  ASSERT_GT(c2.ringPixels, 10u);
  std::cout << "[overlay] C2 joint: d- at " << axisDistance(c2.before, apex) << " px, d+ at "
            << axisDistance(c2.after, apex) << " px from the apex along the farther axis (bound 0.5 each); "
            << glm::length(c2.after - c2.before) << " px apart (bound 0.01)\n";
  EXPECT_LE(axisDistance(c2.before, apex), 0.5);
  EXPECT_LE(axisDistance(c2.after, apex), 0.5);
  EXPECT_LE(glm::length(c2.after - c2.before), 0.01);  // the same pixel centre

  const Vec2 v(0.5, -0.25);
  const Apexes c1 = renderAFrame("overlay_aframe_c1", v, m);
  ASSERT_GT(c1.discPixels, 10u);
  ASSERT_GT(c1.ringPixels, 10u);
  const Vec2 expectedAfter = m.toPixel(0.7 * Vec2(1, 2) + 0.3 * Vec2(3, 2.5) - (0.3 / 0.7) * v);
  const double gap = glm::length(c1.after - c1.before), expectedGap = glm::length(expectedAfter - apex);
  std::cout << "[overlay] C1-only joint: d- at " << axisDistance(c1.before, apex) << " px from the apex, d+ at "
            << axisDistance(c1.after, expectedAfter) << " px from -(0.3/0.7) v off it; the two " << gap
            << " px apart (expected " << expectedGap << ", bound 1)\n";
  EXPECT_LE(axisDistance(c1.before, apex), 0.5);
  EXPECT_LE(axisDistance(c1.after, expectedAfter), 0.5);
  EXPECT_NEAR(gap, expectedGap, 1.0);  // two snapped centres: up to √2/2 px each
  EXPECT_GT(gap, 10.0);
}

// The G² triangles at a joint K whose handles lie on the x axis through it: a = |K − b⁻₂| = 1, b = |b⁺₁ − K| =
// 1.5, b⁻₁ at height h⁻ = 0.4 above that line and b⁺₂ at h⁺, both intervals 1 (so C⁰ only: a ≠ b). By hand
// the triangles' areas are a h⁻ / 2 = 0.2 and b h⁺ / 2, and the joint is G² exactly when their ratio is
// a³ / b³ = 1 / 3.375 (MATH.md §3), that is h⁺ = h⁻ b² / a² = 0.9. Each triangle is measured from the lines
// drawn: each edge is fitted (total least squares) through the pixels of the colour on top of it there (the
// triangle's own on its long side; the C¹ handles' green over its base; the A-frame's orange over b⁻₁ b⁻₂ and
// b⁺₁ b⁺₂), its middle 70 % only, and the corners are where the fitted lines meet.
struct Line {
  Vec2 point, direction;
};
std::optional<Line> fitEdge(const Image& image, const PixelMapping& m, Vec2 from, Vec2 to, Colour c) {
  const Vec2 a = m.toPixel(from), b = m.toPixel(to);
  const Vec2 d = glm::normalize(b - a);
  const double length = glm::length(b - a);
  std::vector<Vec2> on;
  for (const Vec2& p : pixelsOf(image, c, 40)) {
    const double along = glm::dot(p - a, d), across = d.x * (p.y - a.y) - d.y * (p.x - a.x);
    if (along > 0.15 * length && along < 0.85 * length && std::abs(across) < 3.0) on.push_back(p);
  }
  if (on.size() < 20) return std::nullopt;
  const Vec2 mean = centroid(on);
  double sxx = 0, sxy = 0, syy = 0;
  for (const Vec2& p : on) {
    sxx += (p.x - mean.x) * (p.x - mean.x), sxy += (p.x - mean.x) * (p.y - mean.y),
        syy += (p.y - mean.y) * (p.y - mean.y);
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);  // The principal axis.
  return Line{mean, Vec2(std::cos(angle), std::sin(angle))};
}
Vec2 meet(const Line& u, const Line& v) {
  const double det = u.direction.x * v.direction.y - u.direction.y * v.direction.x;
  const Vec2 w = v.point - u.point;
  return u.point + ((w.x * v.direction.y - w.y * v.direction.x) / det) * u.direction;
}
double area(Vec2 p, Vec2 q, Vec2 r) {
  return 0.5 * std::abs((q.x - p.x) * (r.y - p.y) - (r.x - p.x) * (q.y - p.y));
}

struct G2Figure {
  double before = 0.0, after = 0.0;  ///< Measured areas, world units².
  core::JointReport report;
  std::optional<core::JointConstruction> construction;
};
G2Figure renderG2Triangles(const std::string& name, double hAfter, const PixelMapping& m) {
  const Vec2 k(2, 1), b1(0, 1.4), b2(1, 1), c1(3.5, 1), c2(4.5, 1 + hAfter);
  const std::vector<TestKnot> knots{
      {Vec2(-0.5, 2.4), Vec2(-0.5, 2.4), b1, 0.0}, {k, b2, c1, 1.0}, {Vec2(5, 3), c2, Vec2(5, 3), 2.0}};
  G2Figure f;
  f.report =
      core::classifyJoint(core::Bezier2{{knots[0].p, b1, b2, k}}, 1.0, core::Bezier2{{k, c1, c2, knots[2].p}}, 1.0);
  core::Curve curve;
  for (const TestKnot& t : knots) {
    core::Knot knot;
    knot.p = t.p, knot.in = t.in, knot.out = t.out, knot.t = t.t;
    curve.knots.push_back(knot);
  }
  f.construction = core::jointConstruction(curve, 1);
  const std::string doc = writeOutputFile(name + ".continuum.json", document(knots, R"({"construction": 3})"));
  const RenderRun run = runRender(name, doc, {"--editor-style", "--view", "-1,-2,5.5,3.5", "--size", "650x550"});
  EXPECT_TRUE(run.image) << describe(run);
  if (!run.image) return f;
  const Image& image = *run.image;
  const auto edge = [&](Vec2 p, Vec2 q, Colour c) {
    const std::optional<Line> line = fitEdge(image, m, p, q, c);
    EXPECT_TRUE(line) << name << ": too few pixels of the edge from " << point(p) << " to " << point(q);
    return line.value_or(Line{m.toPixel(p), Vec2(1, 0)});
  };
  const Line leg = edge(b1, b2, kAFrame), base = edge(b2, k, kC1Handles), longSide = edge(k, b1, kTriangles);
  const Line base2 = edge(k, c1, kC1Handles), leg2 = edge(c1, c2, kAFrame), longSide2 = edge(c2, k, kTriangles);
  const double unit2 = m.pixelsPerUnit() * m.pixelsPerUnit();
  f.before = area(meet(leg, base), meet(base, longSide), meet(longSide, leg)) / unit2;
  f.after = area(meet(base2, leg2), meet(leg2, longSide2), meet(longSide2, base2)) / unit2;
  return f;
}

TEST(RenderOverlay, TheG2TrianglesAreasAreTheClassifiersNumbers) {
  const PixelMapping m(-1, -2, 5.5, 3.5, 650, 550);
  const double cube = 1.0 / (1.5 * 1.5 * 1.5);
  for (const double hAfter : {0.9, 0.4}) {
    const bool g2 = hAfter == 0.9;
    SCOPED_TRACE(g2 ? "a G² joint" : "a G¹-only joint");
    const G2Figure f = renderG2Triangles(g2 ? "overlay_g2_triangles" : "overlay_g1_triangles", hAfter, m);
    ASSERT_TRUE(f.construction);
    const double before = 0.5 * 1.0 * 0.4, after = 0.5 * 1.5 * hAfter;  // By hand.
    std::cout << "[overlay] " << (g2 ? "G2" : "G1-only") << " joint: triangles measured " << f.before << " and "
              << f.after << " (by hand " << before << ", " << after << "; jointConstruction "
              << f.construction->areaBefore << ", " << f.construction->areaAfter << "; bound 1 %); ratio "
              << f.before / f.after << " against a^3/b^3 = " << cube << "; the classifier says C" << f.report.C << " G"
              << f.report.G << "\n";
    EXPECT_NEAR(f.before, before, 0.01 * before);
    EXPECT_NEAR(f.after, after, 0.01 * after);
    EXPECT_NEAR(std::abs(f.construction->areaBefore), before, 1e-12);
    EXPECT_NEAR(std::abs(f.construction->areaAfter), after, 1e-12);
    ASSERT_TRUE(f.construction->cubeRatio);
    EXPECT_NEAR(*f.construction->cubeRatio, cube, 1e-12);
    EXPECT_EQ(f.report.C, 0);
    // The classifier's G² is the measured ratio at a³ / b³ (within the measurement, 2 %); G¹ is far from it.
    EXPECT_EQ(f.report.G, g2 ? 2 : 1);
    if (g2) {
      EXPECT_NEAR(f.before / f.after, cube, 0.02 * cube);
    } else {
      EXPECT_GT(f.before / f.after, 2.0 * cube);
    }
  }
}

}  // namespace
}  // namespace continuum::imagetest
