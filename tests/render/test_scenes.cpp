#include "test_scenes.hpp"

#include <cmath>
#include <limits>

#include "core/bezier.hpp"
#include "core/curvature.hpp"

namespace continuum::render::testing {

using core::Vec2;

core::BezierSpline2 waveSpline(int segments) {
  const auto point = [](double x) { return Vec2{x, 2.5 * std::sin(0.9 * x) + std::sin(2.3 * x + 1.0)}; };
  const auto slope = [](double x) { return Vec2{1.0, 2.25 * std::cos(0.9 * x) + 2.3 * std::cos(2.3 * x + 1.0)}; };
  core::BezierSpline2 s;
  const double x0 = -7.5, x1 = 7.5;
  const double h = (x1 - x0) / segments;
  for (int i = 0; i <= segments; ++i) s.knots.push_back(x0 + i * h);
  for (int i = 0; i < segments; ++i) {
    const double a = s.knots[i], b = s.knots[i + 1];
    s.segments.push_back(
        core::Bezier2{{point(a), point(a) + (h / 3.0) * slope(a), point(b) - (h / 3.0) * slope(b), point(b)}});
  }
  return s;
}

std::vector<Vec2> flatBezier(const core::BezierSpline2& spline) {
  std::vector<Vec2> points;
  points.reserve(3 * spline.segments.size() + 1);
  for (const core::Bezier2& b : spline.segments) {
    for (int j = 0; j < 3; ++j) points.push_back(b.p[j]);
  }
  points.push_back(spline.segments.back().p[3]);
  return points;
}

std::vector<Vec2> circleBezier(Vec2 c, double r) {
  const double k = 0.5522847498307936 * r;
  return {c + Vec2{r, 0},  c + Vec2{r, k},  c + Vec2{k, r},   c + Vec2{0, r},   c + Vec2{-k, r},
          c + Vec2{-r, k}, c + Vec2{-r, 0}, c + Vec2{-r, -k}, c + Vec2{-k, -r}, c + Vec2{0, -r},
          c + Vec2{k, -r}, c + Vec2{r, -k}, c + Vec2{r, 0}};
}

std::vector<Vec2> lineBezier(Vec2 a, Vec2 b) {
  return {a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b};
}

Scene combScene(const core::BezierSpline2& spline, const CombSceneOptions& options) {
  Scene scene;
  CurveStroke curve;
  curve.bezier = flatBezier(spline);
  curve.widthPx = 2.0f;
  scene.curves.push_back(std::move(curve));
  if (options.comb) {
    const double scale = core::autoCombScale(spline, options.density);
    const core::Comb<2> comb = core::curvatureComb(spline, scale, options.density);
    SegmentSet teeth;
    teeth.a = comb.base;
    teeth.b = comb.tip;
    teeth.widthPx = 1.0f;
    teeth.colour = {200 / 255.0f, 70 / 255.0f, 70 / 255.0f, 0.75f};
    scene.combTeeth.push_back(std::move(teeth));
    SegmentSet ticks;
    for (std::size_t s = 0; s + 1 < comb.segmentStart.size(); ++s) {
      Polyline envelope;
      envelope.points.assign(comb.tip.begin() + comb.segmentStart[s], comb.tip.begin() + comb.segmentStart[s + 1]);
      envelope.widthPx = 1.5f;
      envelope.colour = {190 / 255.0f, 40 / 255.0f, 40 / 255.0f, 1.0f};
      scene.polylines.push_back(std::move(envelope));
      if (s > 0) {
        ticks.a.push_back(comb.tip[comb.segmentStart[s] - 1]);
        ticks.b.push_back(comb.tip[comb.segmentStart[s]]);
      }
    }
    ticks.widthPx = 1.5f;
    ticks.colour = {120 / 255.0f, 20 / 255.0f, 20 / 255.0f, 1.0f};
    scene.ticks.push_back(std::move(ticks));
  }
  if (options.knotGlyphs) {
    for (std::size_t i = 0; i <= spline.segments.size(); ++i) {
      Glyph g;
      g.position = i < spline.segments.size() ? spline.segments[i].p[0] : spline.segments.back().p[3];
      g.shape = GlyphShape::Circle;
      g.fill = {0.0f, 114 / 255.0f, 178 / 255.0f, 1.0f};
      scene.glyphs.push_back(g);
    }
  }
  return scene;
}

std::vector<Vec2> samplesOfCubics(std::span<const Vec2> bezier, int perSegment) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i + 3 < bezier.size(); i += 3) {
    const core::Bezier2 b{{bezier[i], bezier[i + 1], bezier[i + 2], bezier[i + 3]}};
    for (int k = 0; k <= perSegment; ++k) out.push_back(core::evaluate(b, static_cast<double>(k) / perSegment));
  }
  return out;
}

double distanceToCubics(std::span<const Vec2> bezier, Vec2 q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 3 < bezier.size(); i += 3) {
    const core::Bezier2 b{{bezier[i], bezier[i + 1], bezier[i + 2], bezier[i + 3]}};
    best = std::min(best, core::nearestPoint(b, q).distance);
  }
  return best;
}

View makeView(Size size, Vec2 centre, double scale) {
  return View(ScreenRect{0.0, 0.0, static_cast<double>(size.width), static_cast<double>(size.height)}, centre, scale);
}

}  // namespace continuum::render::testing
