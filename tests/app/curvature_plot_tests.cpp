// The curve plots (app/curvature_plot.hpp) against values known without them: a circle's cubic arcs
// (κ ≈ 1/r, length ≈ 2πr), a parabola's closed forms (κ and arc length), a straight segment's length, the
// end-curvature formula of MATH.md §2 at a joint with a jump, the knots' own t; the speed ‖x′(t)‖ of a line
// (chord / Δ), of (u, u³) (its closed form), at C¹, G¹ and retracted joints (MATH.md §2-3 by hand), and the
// joints' (C, G) worked out by hand; then the incremental update against a fresh build, the picture's bounds,
// and the widget drawn in a headless ImGui context for each quantity.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>
#include <imgui.h>

#include "app/curvature_plot.hpp"
#include "core/continuity.hpp"
#include "core/curvature.hpp"
#include "plot_curves.hpp"

namespace continuum::app {
namespace {

using core::SplineParam;
using core::Vec2;

core::Knot knot(Vec2 in, Vec2 p, Vec2 out, double t) {
  core::Knot k;
  k.p = p;
  k.in = in;
  k.out = out;
  k.t = t;
  return k;
}

/// The curve whose segments are the given cubics (each starting where the last ended), knots at `t`.
core::Curve curveOf(const std::vector<core::CubicBezier2>& segments, const std::vector<double>& t,
                    bool closed = false) {
  core::Curve c;
  c.id = 7;
  c.closed = closed;
  const std::size_t n = segments.size(), knots = closed ? n : n + 1;
  for (std::size_t j = 0; j < knots; ++j) {
    const Vec2 p = j < n ? segments[j].p[0] : segments[n - 1].p[3];
    const Vec2 out = j < n ? segments[j].p[1] : p;
    const Vec2 in = j > 0 ? segments[j - 1].p[2] : closed ? segments[n - 1].p[2] : p;
    c.knots.push_back(knot(in, p, out, t[j]));
  }
  if (closed) c.tClose = t[n];
  return c;
}

core::CubicBezier2 cubic(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  return core::CubicBezier2{{a, b, c, d}};
}

/// y = a x^2 on [x0, x1] as a quadratic (x linear in u) raised to a cubic.
core::CubicBezier2 parabola(double a, double x0, double x1) {
  const Vec2 q0{x0, a * x0 * x0}, q1{0.5 * (x0 + x1), a * x0 * x1}, q2{x1, a * x1 * x1};
  return {{q0, q0 / 3.0 + 2.0 * q1 / 3.0, 2.0 * q1 / 3.0 + q2 / 3.0, q2}};
}

void expectFinite(const PlotPicture& p, const PlotFrame& f) {
  for (const PlotPoint& q : p.points) {
    ASSERT_TRUE(std::isfinite(q.x) && std::isfinite(q.y));
    EXPECT_GE(q.x, f.x0);
    EXPECT_LE(q.x, f.x1);
    EXPECT_GE(q.y, f.y0 - f.height());
    EXPECT_LE(q.y, f.y1 + f.height());
  }
  for (const PlotJointMark& m : p.joints)
    ASSERT_TRUE(std::isfinite(m.x) && std::isfinite(m.yBefore) && std::isfinite(m.yAfter));
}

TEST(CurvaturePlot, CircleArcsHaveCurvatureOneOverR) {
  // Eight 45° arcs of radius r, each the standard cubic: handles 4/3 tan(θ/4) r along the end tangents.
  // Computed independently (numpy, 2000 points an arc), such a cubic's curvature stays within 1.45e-3 / r
  // of 1/r and its length within 2.2e-6 of rθ; the tolerances are 2e-3 / r and 3e-6 relative.
  const double r = 2.5, theta = std::numbers::pi / 4, h = 4.0 / 3.0 * std::tan(theta / 4) * r;
  std::vector<core::CubicBezier2> arcs;
  std::vector<double> t;
  for (int i = 0; i < 8; ++i) {
    const double a0 = i * theta, a1 = a0 + theta;
    const Vec2 p0{r * std::cos(a0), r * std::sin(a0)}, p3{r * std::cos(a1), r * std::sin(a1)};
    arcs.push_back({{p0, p0 + h * Vec2{-std::sin(a0), std::cos(a0)}, p3 - h * Vec2{-std::sin(a1), std::cos(a1)}, p3}});
    t.push_back(i);
  }
  t.push_back(8);
  const core::Curve c = curveOf(arcs, t, true);
  PlotSeries series;
  const auto update = series.update(c, 500);
  EXPECT_TRUE(update.rebuilt);
  ASSERT_EQ(series.segmentCount(), 8);
  for (const PlotSample& s : series.samples()) {
    ASSERT_TRUE(s.kappa);
    EXPECT_NEAR(*s.kappa, 1.0 / r, 2e-3 / r) << "segment " << s.segment << " u " << s.u;
  }
  EXPECT_NEAR(series.length(), 2 * std::numbers::pi * r, 3e-6 * 2 * std::numbers::pi * r);
  ASSERT_EQ(series.joints().size(), 8u);  // 7 interior joints and the closing one, last.
  EXPECT_TRUE(series.joints().back().closing);
  EXPECT_EQ(series.joints().back().t, 8.0);
  for (const PlotJoint& j : series.joints()) {
    EXPECT_FALSE(j.jump) << "knot " << j.knot;
    EXPECT_NEAR(*j.before, 1.0 / r, 2e-3 / r);
  }
  const KappaRange range = series.kappaRange();
  EXPECT_LT(range.lo, 0.0);  // The range includes 0.
  EXPECT_GT(range.hi, 1.0 / r);
  std::printf("circle: %zu samples on 500 px, kappa range [%g, %g]\n", series.samples().size(), range.lo, range.hi);
}

TEST(CurvaturePlot, ParabolaMatchesItsClosedForms) {
  // y = a x^2, x from -1 to 2, split at the vertex x = 0: there κ = 2a on both sides; elsewhere
  // κ(x) = 2a / (1 + 4a²x²)^(3/2) and the arc length from -1 is F(x) - F(-1), F(x) = x/2 sqrt(1 + 4a²x²) +
  // asinh(2ax) / (4a).
  const double a = 0.75;
  const core::Curve c = curveOf({parabola(a, -1.0, 0.0), parabola(a, 0.0, 2.0)}, {0.0, 1.0, 3.0});
  PlotSeries series;
  series.update(c, 300);
  auto F = [a](double x) { return 0.5 * x * std::sqrt(1 + 4 * a * a * x * x) + std::asinh(2 * a * x) / (4 * a); };
  auto kappaAt = [a](double x) { return 2 * a / std::pow(1 + 4 * a * a * x * x, 1.5); };
  ASSERT_EQ(series.joints().size(), 1u);
  const PlotJoint& vertex = series.joints()[0];
  EXPECT_NEAR(*vertex.before, 2 * a, 1e-13);
  EXPECT_NEAR(*vertex.after, 2 * a, 1e-13);
  EXPECT_FALSE(vertex.jump);
  EXPECT_EQ(vertex.t, 1.0);
  EXPECT_NEAR(vertex.s, F(0.0) - F(-1.0), 1e-12);
  EXPECT_NEAR(series.length(), F(2.0) - F(-1.0), 1e-12);
  std::size_t checked = 0;
  for (const PlotSample& s : series.samples()) {
    const double x = series.point({s.segment, s.u}).x;
    ASSERT_TRUE(s.kappa);
    EXPECT_NEAR(*s.kappa, kappaAt(x), 1e-12) << "x " << x;
    EXPECT_NEAR(s.s, F(x) - F(-1.0), 1e-12) << "x " << x;
    ++checked;
  }
  EXPECT_GT(checked, 50u);  // 300 px wide: a sample every 2 px or so.
  std::printf("parabola: %zu samples checked to 1e-12\n", checked);
}

TEST(CurvaturePlot, StraightSegmentLengthIsItsChord) {
  // Collinear control points with uneven spacing (the speed varies); κ = 0 everywhere.
  const core::Curve c = curveOf({cubic({0, 0}, {0.3, 0.4}, {2.1, 2.8}, {3, 4})}, {0.0, 2.0});
  PlotSeries series;
  series.update(c, 200);
  EXPECT_NEAR(series.length(), 5.0, 1e-12);
  for (const PlotSample& s : series.samples()) EXPECT_NEAR(*s.kappa, 0.0, 1e-12);
  // Nothing but rounding: the range is that of a circle as large as the curve (extent 5).
  EXPECT_EQ(series.kappaRange(), (KappaRange{-0.2, 0.2}));
  EXPECT_EQ(series.domain(PlotAxis::T), std::make_pair(0.0, 2.0));
}

TEST(CurvaturePlot, JointWithACurvatureJumpHasTheHandValues) {
  // A straight segment, then one leaving along +x with handle length h = 1 and b2 at distance e = 1 above
  // the tangent: κ⁻ = 0, κ⁺ = (2/3) e / h² = 2/3 (MATH.md §2), turning left (positive).
  const core::Curve c =
      curveOf({cubic({0, 0}, {1, 0}, {2, 0}, {3, 0}), cubic({3, 0}, {4, 0}, {5, 1}, {6, 1})}, {0, 1, 2});
  PlotSeries series;
  series.update(c, 400);
  ASSERT_EQ(series.joints().size(), 1u);
  const PlotJoint& j = series.joints()[0];
  EXPECT_EQ(j.knot, 1);
  EXPECT_NEAR(*j.before, 0.0, 1e-15);
  EXPECT_NEAR(*j.after, 2.0 / 3.0, 1e-14);
  EXPECT_TRUE(j.jump);
  // Drawn as a vertical step: both sides at the joint's x, at the ys of κ⁻ and κ⁺.
  const PlotFrame frame{10, 20, 410, 220};
  for (PlotAxis axis : {PlotAxis::T, PlotAxis::ArcLength}) {
    const PlotMapping m = plotMapping(series, axis, series.kappaRange(), frame);
    const PlotPicture picture = layoutPlot(series, m);
    expectFinite(picture, frame);
    ASSERT_EQ(picture.joints.size(), 1u);
    const PlotJointMark& mark = picture.joints[0];
    EXPECT_TRUE(mark.jump);
    EXPECT_TRUE(mark.line);  // Alone on the plot: a line across it.
    const double x = axis == PlotAxis::T ? 10 + 400 * 0.5 : 10 + 400 * 3.0 / series.length();
    EXPECT_NEAR(mark.x, x, 1e-3);
    EXPECT_NEAR(mark.yBefore, m.y(0.0), 1e-3);
    EXPECT_NEAR(mark.yAfter, m.y(2.0 / 3.0), 1e-3);
    int atJoint = 0;  // Polyline points on the joint's column at either value.
    for (const PlotPoint& p : picture.points)
      if (std::abs(p.x - mark.x) < 1e-3 && (std::abs(p.y - mark.yBefore) < 1e-3 || std::abs(p.y - mark.yAfter) < 1e-3))
        ++atJoint;
    EXPECT_GE(atJoint, 2) << "axis " << static_cast<int>(axis);
  }
}

TEST(CurvaturePlot, GlobalTUsesTheKnotsT) {
  // Knots at t = 0, 1, 3: t = 2 is the middle of segment 1.
  const core::Curve c = curveOf({parabola(1.0, -1.0, 0.0), parabola(1.0, 0.0, 2.0)}, {0.0, 1.0, 3.0});
  PlotSeries series;
  series.update(c, 300);
  const SplineParam p = series.locate(PlotAxis::T, 2.0);
  EXPECT_EQ(p.segment, 1);
  EXPECT_EQ(p.u, 0.5);
  EXPECT_EQ(series.abscissa(PlotAxis::T, {1, 0.5}), 2.0);
  EXPECT_EQ(series.locate(PlotAxis::T, 1.0).segment, 1);  // A joint belongs to the segment starting there.
  EXPECT_EQ(series.locate(PlotAxis::T, 3.0).segment, 1);  // The last segment is closed at t_n.
  EXPECT_EQ(series.locate(PlotAxis::T, 3.0).u, 1.0);
  EXPECT_EQ(series.locate(PlotAxis::T, -5.0).u, 0.0);  // Clamped to the domain.
  // Samples carry the knots' t exactly at the segment ends.
  EXPECT_EQ(series.samples()[series.firstSample(1)].t, 1.0);
  EXPECT_EQ(series.samples().back().t, 3.0);
}

TEST(CurvaturePlot, AbscissaAndPlaceRoundTrip) {
  const double a = 0.75;
  const core::Curve c = curveOf(
      {parabola(a, -1.0, 0.0), parabola(a, 0.0, 2.0), cubic({2, 3}, {2.5, 4}, {3, 2}, {4, 2.5})}, {0.0, 0.5, 2.0, 2.2});
  PlotSeries series;
  series.update(c, 300);
  const double tolerance = 1e-9;
  for (PlotAxis axis : {PlotAxis::T, PlotAxis::ArcLength}) {
    for (int segment = 0; segment < 3; ++segment) {
      for (double u : {0.01, 0.25, 0.5, 0.9, 0.999}) {
        const SplineParam back = series.locate(axis, series.abscissa(axis, {segment, u}));
        EXPECT_EQ(back.segment, segment);
        EXPECT_NEAR(back.u, u, tolerance) << "axis " << static_cast<int>(axis) << " segment " << segment;
      }
    }
    const auto [a0, a1] = series.domain(axis);
    for (int k = 0; k <= 20; ++k) {
      const double x = a0 + (a1 - a0) * k / 20.0;
      EXPECT_NEAR(series.abscissa(axis, series.locate(axis, x)), x, tolerance * (a1 - a0));
    }
  }
  // Along the arc length, against the closed form: s = F(0) - F(-1) + (F(x) - F(0)) at x in segment 1.
  auto F = [a](double x) { return 0.5 * x * std::sqrt(1 + 4 * a * a * x * x) + std::asinh(2 * a * x) / (4 * a); };
  const SplineParam p = series.locate(PlotAxis::ArcLength, F(1.0) - F(-1.0));
  EXPECT_EQ(p.segment, 1);
  EXPECT_NEAR(series.point(p).x, 1.0, 1e-10);
  std::printf("round trips to %g\n", tolerance);
}

TEST(CurvaturePlot, RetractedHandleDrawsNoNaN) {
  // Knot 1's out handle sits on the knot: κ⁺ is undefined there; the plot stops kRetractedEndInset inside
  // segment 1, whose κ there is large and left out of the range.
  const core::Curve c =
      curveOf({cubic({0, 0}, {1, 1}, {2, 1}, {3, 0}), cubic({3, 0}, {3, 0}, {4, 2}, {5, 0})}, {0, 1, 2});
  PlotSeries series;
  series.update(c, 300);
  ASSERT_EQ(series.joints().size(), 1u);
  EXPECT_TRUE(series.joints()[0].before);
  EXPECT_FALSE(series.joints()[0].after);
  EXPECT_TRUE(series.joints()[0].jump);
  const PlotSample& inset = series.samples()[series.firstSample(1)];
  EXPECT_TRUE(inset.inset);
  EXPECT_EQ(inset.u, core::kRetractedEndInset);
  ASSERT_TRUE(inset.kappa);
  EXPECT_TRUE(std::isfinite(*inset.kappa));
  EXPECT_GT(std::abs(*inset.kappa), std::max(std::abs(series.kappaRange().lo), series.kappaRange().hi));
  EXPECT_FALSE(series.kappa({1, 0.0}));
  const PlotFrame frame{0, 0, 300, 100};
  for (PlotAxis axis : {PlotAxis::T, PlotAxis::ArcLength}) {
    const PlotPicture picture = layoutPlot(series, plotMapping(series, axis, series.kappaRange(), frame));
    expectFinite(picture, frame);
    ASSERT_EQ(picture.runs.size(), 2u);  // One run: κ is defined at every sample kept.
    EXPECT_TRUE(picture.joints.at(0).undefined);
  }
  // A segment whose control points all coincide has no κ at all: the polyline breaks there.
  const core::Curve d = curveOf({cubic({0, 0}, {1, 1}, {2, 1}, {3, 0}), cubic({3, 0}, {3, 0}, {3, 0}, {3, 0}),
                                 cubic({3, 0}, {4, 1}, {5, 1}, {6, 0})},
                                {0, 1, 2, 3});
  series.update(d, 300);
  const PlotPicture picture = layoutPlot(series, plotMapping(series, PlotAxis::T, series.kappaRange(), frame));
  expectFinite(picture, frame);
  EXPECT_EQ(picture.runs.size(), 3u);  // Two runs.
  const PlotPicture alongS = layoutPlot(series, plotMapping(series, PlotAxis::ArcLength, series.kappaRange(), frame));
  expectFinite(alongS, frame);
}

TEST(CurvaturePlot, IncrementalUpdateMatchesAFreshBuild) {
  core::Curve c = plot_curves::interpolatedCurve(plot_curves::spiralPoints(400));
  PlotSeries series;
  series.update(c, 600);
  EXPECT_EQ(series.update(c, 600).segmentsResampled, 0);  // Nothing changed.
  EXPECT_FALSE(series.update(c, 520).rebuilt);            // The same power of two: the samples stay.
  // Move knot 200 with its handles (what a drag of a C¹ knot does): its two segments are resampled.
  const Vec2 move{0.01, -0.02};
  for (Vec2* p : {&c.knots[200].p, &c.knots[200].in, &c.knots[200].out}) *p += move;
  const PlotSeries::Update u = series.update(c, 600);
  EXPECT_FALSE(u.rebuilt);
  EXPECT_EQ(u.segmentsResampled, 2);
  PlotSeries fresh;
  fresh.update(c, 600);
  EXPECT_NEAR(series.length(), fresh.length(), 1e-12 * fresh.length());
  ASSERT_EQ(series.joints().size(), fresh.joints().size());
  for (std::size_t i = 0; i < fresh.joints().size(); ++i) {
    EXPECT_EQ(series.joints()[i].before, fresh.joints()[i].before);
    EXPECT_EQ(series.joints()[i].after, fresh.joints()[i].after);
    EXPECT_NEAR(series.joints()[i].s, fresh.joints()[i].s, 1e-12 * fresh.length());
  }
  ASSERT_EQ(series.samples().size(), fresh.samples().size());
  for (std::size_t k = 0; k < fresh.samples().size(); ++k) {
    EXPECT_EQ(series.samples()[k].u, fresh.samples()[k].u);
    EXPECT_EQ(series.samples()[k].kappa, fresh.samples()[k].kappa);
    EXPECT_EQ(series.samples()[k].speed, fresh.samples()[k].speed);
  }
  for (std::size_t i = 0; i < fresh.joints().size(); ++i) {
    const PlotJoint &a = series.joints()[i], &b = fresh.joints()[i];
    EXPECT_EQ(a.speedBefore, b.speedBefore);
    EXPECT_EQ(a.speedAfter, b.speedAfter);
    EXPECT_EQ(a.speedJump, b.speedJump);
    EXPECT_EQ(a.C, b.C);
    EXPECT_EQ(a.G, b.G);
  }
  EXPECT_EQ(series.speedRange(), fresh.speedRange());
  EXPECT_EQ(series.kappaRange(), fresh.kappaRange());
  // Stretch one segment a lot: it wants more samples, and the others move along.
  c.knots[10].out += Vec2{3.0, 3.0};
  const PlotSeries::Update stretched = series.update(c, 600);
  EXPECT_EQ(stretched.segmentsResampled, 1);
  fresh.update(c, 600);
  EXPECT_GT(series.firstSample(11) - series.firstSample(10), 2);
  EXPECT_NEAR(series.length(), fresh.length(), 1e-12 * fresh.length());
  EXPECT_EQ(series.samples().back().kappa, fresh.samples().back().kappa);
  // Another curve, or another width class: everything again.
  EXPECT_TRUE(series.update(c, 1200).rebuilt);
  c.id = 99;
  EXPECT_TRUE(series.update(c, 1200).rebuilt);
}

TEST(CurvaturePlot, AHugeCurveDrawsWithinItsPixels) {
  // 10^4 knots on 300 px: at most four polyline points per pixel column, and joints thinned to the spacing.
  const core::Curve c = plot_curves::interpolatedCurve(plot_curves::spiralPoints(10000));
  PlotSeries series;
  series.update(c, 300);
  EXPECT_EQ(series.segmentCount(), 9999);
  EXPECT_LE(series.samples().size(), 2u * 9999u + 512u);  // 2n + the width rounded up to a power of 2.
  const PlotFrame frame{0, 0, 300, 120};
  for (PlotAxis axis : {PlotAxis::T, PlotAxis::ArcLength}) {
    const PlotPicture picture = layoutPlot(series, plotMapping(series, axis, series.kappaRange(), frame));
    expectFinite(picture, frame);
    EXPECT_LE(picture.points.size(), 4u * 301u);
    EXPECT_LE(picture.joints.size(), static_cast<std::size_t>(300 / PlotLayoutOptions{}.jointSpacingPx) + 1u);
    // Crowded: markers only, no lines across the plot.
    EXPECT_TRUE(std::none_of(picture.joints.begin(), picture.joints.end(), [](const auto& m) { return m.line; }));
    std::printf("10^4 knots: %zu samples, %zu polyline points, %zu joints drawn\n", series.samples().size(),
                picture.points.size(), picture.joints.size());
  }
}

// ---- The speed ‖x′(t)‖ = ‖y′(u)‖ / Δ (MATH.md §2) and the joints' (C, G). ----

TEST(SpeedPlot, StraightSegmentWithUniformHandlesHasChordOverDelta) {
  // Control points a third of the chord (2.25, 3) apart: y′(u) = 3 (0.75, 1) = (2.25, 3) at every u, of length
  // 3.75; over Δ = 0.5 the speed is 7.5. The ends are exact (de Casteljau at u = 0 and 1 returns an end point
  // as it is); inside, (1 − u) a + u a may round by an ulp: 2e-15 relative.
  const core::Curve c = curveOf({cubic({0, 0}, {0.75, 1}, {1.5, 2}, {2.25, 3})}, {1.0, 1.5});
  PlotSeries series;
  series.update(c, 300);
  ASSERT_GT(series.samples().size(), 10u);
  for (const PlotSample& s : series.samples()) {
    ASSERT_TRUE(s.speed);
    if (s.u == 0.0 || s.u == 1.0) {
      EXPECT_EQ(*s.speed, 7.5);
    } else {
      EXPECT_NEAR(*s.speed, 7.5, 2e-15 * 7.5) << "u " << s.u;
    }
  }
  EXPECT_EQ(series.speed({0, 0.0}), 7.5);
  EXPECT_EQ(series.speed({0, 1.0}), 7.5);
  // The range starts at 0 and holds the speed with 5 % above it.
  EXPECT_EQ(series.speedRange().lo, 0.0);
  EXPECT_NEAR(series.speedRange().hi, 1.05 * 7.5, 1e-13);
  EXPECT_EQ(series.range(PlotQuantity::Speed), series.speedRange());
  EXPECT_EQ(series.range(PlotQuantity::Curvature), series.kappaRange());
}

TEST(SpeedPlot, CubicMatchesItsClosedFormDerivative) {
  // y(u) = (u, u³) is the cubic with control points (0, 0), (1/3, 0), (2/3, 0), (1, 1); y′(u) = (1, 3u²), so
  // over Δ = 2 the speed is sqrt(1 + 9u⁴) / 2.
  const core::Curve c = curveOf({cubic({0, 0}, {1.0 / 3, 0}, {2.0 / 3, 0}, {1, 1})}, {0.0, 2.0});
  PlotSeries series;
  series.update(c, 300);
  auto speedAt = [](double u) { return std::sqrt(1 + 9 * u * u * u * u) / 2; };
  for (double u : {0.0, 0.1, 0.37, 0.5, 0.9, 1.0}) {
    const auto v = series.speed({0, u});
    ASSERT_TRUE(v);
    EXPECT_NEAR(*v, speedAt(u), 1e-15 * speedAt(u) + 1e-15) << "u " << u;
  }
  for (const PlotSample& s : series.samples()) {
    ASSERT_TRUE(s.speed);
    EXPECT_NEAR(*s.speed, speedAt(s.u), 2e-15) << "u " << s.u;
  }
  // The greatest speed is at u = 1: sqrt(10) / 2.
  EXPECT_NEAR(series.speedRange().hi, 1.05 * std::sqrt(10.0) / 2, 1e-14);
  std::printf("(u, u^3): %zu samples checked to 2e-15\n", series.samples().size());
}

TEST(SpeedPlot, C1JointWithUnequalIntervalsKeepsItsSpeed) {
  // Δ⁻ = 1, Δ⁺ = 2, handles along +x of lengths 1 and 2 (in the ratio of the intervals, MATH.md §3): ‖x′⁻‖ =
  // 3·1/1 = 3 = 3·2/2 = ‖x′⁺‖. Accelerations 6 (0, 1) / 1 and 6 (−1, 1) / 4 differ: not C². κ⁻ = (2/3)·1/1²,
  // κ⁺ = (2/3)·1/2² (e = 1 above the tangent on both sides): not G². So (C, G) = (1, 1).
  const core::Curve c =
      curveOf({cubic({0, 0}, {1, 1}, {2, 0}, {3, 0}), cubic({3, 0}, {5, 0}, {6, 1}, {7, 1})}, {0, 1, 3});
  PlotSeries series;
  series.update(c, 400);
  ASSERT_EQ(series.joints().size(), 1u);
  const PlotJoint& j = series.joints()[0];
  EXPECT_EQ(j.speedBefore, 3.0);
  EXPECT_EQ(j.speedAfter, 3.0);
  EXPECT_FALSE(j.speedJump);
  EXPECT_TRUE(j.jump);  // κ does jump.
  EXPECT_EQ(j.C, 1);
  EXPECT_EQ(j.G, 1);
  EXPECT_EQ(continuityLabel(j), "C\u00b9G\u00b9");
  // No step on the speed plot: the two samples at the joint are one point.
  const PlotFrame frame{0, 0, 400, 200};
  const PlotMapping m = plotMapping(series, PlotAxis::T, series.speedRange(), frame, PlotQuantity::Speed);
  const PlotPicture picture = layoutPlot(series, m);
  expectFinite(picture, frame);
  ASSERT_EQ(picture.joints.size(), 1u);
  EXPECT_FALSE(picture.joints[0].jump);
  EXPECT_EQ(picture.joints[0].yBefore, picture.joints[0].yAfter);
  EXPECT_NEAR(picture.joints[0].yBefore, m.y(3.0), 1e-3);
  EXPECT_TRUE(picture.joints[0].label);
}

TEST(SpeedPlot, G1JointJumpsInSpeedByTheHandRatio) {
  // As above with the right handle of length 1 over Δ⁺ = 2: ‖x′⁺‖ = 3·1/2 = 1.5 against ‖x′⁻‖ = 3, ratio 1/2;
  // velocities differ (C⁰), tangents agree, and κ⁺ = (2/3)·1/1² = κ⁻: G² without C¹.
  const core::Curve c =
      curveOf({cubic({0, 0}, {1, 1}, {2, 0}, {3, 0}), cubic({3, 0}, {4, 0}, {5, 1}, {6, 1})}, {0, 1, 3});
  PlotSeries series;
  series.update(c, 400);
  ASSERT_EQ(series.joints().size(), 1u);
  const PlotJoint& j = series.joints()[0];
  EXPECT_EQ(j.speedBefore, 3.0);
  EXPECT_EQ(j.speedAfter, 1.5);
  EXPECT_TRUE(j.speedJump);
  EXPECT_FALSE(j.jump);
  EXPECT_EQ(j.C, 0);
  EXPECT_EQ(j.G, 2);
  EXPECT_EQ(continuityLabel(j), "C\u2070G\u00b2");
  EXPECT_NE(plotReadout(series, {1, 0.0}, &j, PlotQuantity::Speed).find("ratio = 0.5   C\u2070G\u00b2"),
            std::string::npos);
  // A vertical step from 3 to 1.5 at the joint, in the jump colour, on either axis.
  const PlotFrame frame{10, 20, 410, 220};
  for (PlotAxis axis : {PlotAxis::T, PlotAxis::ArcLength}) {
    const PlotMapping m = plotMapping(series, axis, series.speedRange(), frame, PlotQuantity::Speed);
    EXPECT_EQ(m.kappa.lo, 0.0);
    const PlotPicture picture = layoutPlot(series, m);
    expectFinite(picture, frame);
    ASSERT_EQ(picture.joints.size(), 1u);
    const PlotJointMark& mark = picture.joints[0];
    EXPECT_TRUE(mark.jump);
    EXPECT_FALSE(mark.undefined);
    EXPECT_NEAR(mark.yBefore, m.y(3.0), 1e-3);
    EXPECT_NEAR(mark.yAfter, m.y(1.5), 1e-3);
    ASSERT_TRUE(picture.zeroY);
    EXPECT_EQ(*picture.zeroY, frame.y1);  // The range starts at 0: its line is the bottom edge.
  }
}

TEST(SpeedPlot, RetractedHandleHasSpeedZeroAtItsEnd) {
  // Knot 1's out handle on the knot: y′₊(0) = 3 (b₁ − b₀) = 0, so ‖x′⁺‖ = 0 exactly (defined, unlike κ⁺);
  // ‖x′⁻‖ = 3 ‖(3, 0) − (2, 1)‖ = 3√2. The tangents (1, −1)/√2 and (1, 2)/√5 differ: (C, G) = (0, 0).
  const core::Curve c =
      curveOf({cubic({0, 0}, {1, 1}, {2, 1}, {3, 0}), cubic({3, 0}, {3, 0}, {4, 2}, {5, 0})}, {0, 1, 2});
  PlotSeries series;
  series.update(c, 300);
  const PlotJoint& j = series.joints()[0];
  ASSERT_TRUE(j.speedAfter);
  EXPECT_EQ(*j.speedAfter, 0.0);
  EXPECT_NEAR(*j.speedBefore, 3 * std::sqrt(2.0), 1e-14);
  EXPECT_TRUE(j.speedJump);
  EXPECT_FALSE(j.after);  // κ⁺ undefined.
  EXPECT_EQ(series.speed({1, 0.0}), 0.0);
  EXPECT_EQ(j.C, 0);
  EXPECT_EQ(j.G, 0);
  // The inset sample's speed is the speed at its u: y′(u) = 6u(1 − u)(1, 2) + 3u²(1, −2) there.
  const PlotSample& inset = series.samples()[series.firstSample(1)];
  ASSERT_TRUE(inset.inset && inset.speed);
  const double u = inset.u;
  EXPECT_NEAR(*inset.speed, std::hypot(6 * u * (1 - u) + 3 * u * u, 12 * u * (1 - u) - 6 * u * u), 1e-15);
  // A retracted handle at the end of a segment too: b₂ = b₃.
  const core::Curve d =
      curveOf({cubic({0, 0}, {1, 1}, {3, 0}, {3, 0}), cubic({3, 0}, {4, 0}, {5, 1}, {6, 0})}, {0, 1, 2});
  series.update(d, 300);
  EXPECT_EQ(series.joints()[0].speedBefore, 0.0);
  EXPECT_EQ(series.joints()[0].speedAfter, 3.0);
  EXPECT_EQ(series.samples()[series.firstSample(1) - 1].u, 1.0 - core::kRetractedEndInset);
  const PlotFrame frame{0, 0, 300, 100};
  for (PlotAxis axis : {PlotAxis::T, PlotAxis::ArcLength}) {
    const PlotPicture picture =
        layoutPlot(series, plotMapping(series, axis, series.speedRange(), frame, PlotQuantity::Speed));
    expectFinite(picture, frame);
    ASSERT_EQ(picture.runs.size(), 2u);  // One run: the speed is defined everywhere.
    EXPECT_FALSE(picture.joints.at(0).undefined);
    EXPECT_TRUE(picture.joints.at(0).jump);
  }
}

TEST(SpeedPlot, JointLabelsMatchTheClassifier) {
  // Hand-built joints, (C, G) by hand from the derivatives (MATH.md §1-3), then against core::classifyJoint of
  // the same segments. Knot 1, a corner: velocities (3, 0) and (0, 3), C⁰G⁰. Knot 2, straight on: velocities
  // (0, 3) on both sides, accelerations 0 on both: C²G². Knot 3: velocities (0, 3) on both, accelerations 0
  // and 6 (1, 0), κ⁻ = 0 and κ⁺ ≠ 0: C¹G¹. Knot 4: x′⁻ = (0, 3) / 1 and x′⁺ = (0, 1.5) / 2, tangents (0, 1) on
  // both sides, κ⁻ = (4/3)·0.5 / 1³ = 2/3 and κ⁺ = (4/3)·0.0625 / 0.5³ = 2/3 (signed areas of the end
  // triangles, MATH.md §2): C⁰G².
  const std::vector<core::CubicBezier2> segments = {
      cubic({0, 0}, {1, 0}, {2, 0}, {3, 0}), cubic({3, 0}, {3, 1}, {3, 2}, {3, 3}),
      cubic({3, 3}, {3, 4}, {3, 5}, {3, 6}), cubic({3, 6}, {3, 7}, {4, 8}, {4, 9}),
      cubic({4, 9}, {4, 9.5}, {3.75, 10}, {5, 11})};
  const std::vector<double> t = {0, 1, 2, 3, 4, 6};
  const core::Curve c = curveOf(segments, t);
  PlotSeries series;
  series.update(c, 800);
  ASSERT_EQ(series.joints().size(), 4u);
  const std::vector<std::pair<int, int>> byHand = {{0, 0}, {2, 2}, {1, 1}, {0, 2}};
  for (std::size_t k = 0; k < byHand.size(); ++k) {
    const PlotJoint& j = series.joints()[k];
    EXPECT_EQ(j.C, byHand[k].first) << "knot " << j.knot;
    EXPECT_EQ(j.G, byHand[k].second) << "knot " << j.knot;
  }
  for (std::size_t k = 0; k < series.joints().size(); ++k) {
    const PlotJoint& j = series.joints()[k];
    auto bezier = [](const core::CubicBezier2& b) { return core::Bezier2{{b.p[0], b.p[1], b.p[2], b.p[3]}}; };
    const core::JointReport r =
        core::classifyJoint(bezier(segments[k]), t[k + 1] - t[k], bezier(segments[k + 1]), t[k + 2] - t[k + 1]);
    EXPECT_EQ(j.C, r.C) << "knot " << j.knot;
    EXPECT_EQ(j.G, r.G) << "knot " << j.knot;
  }
  EXPECT_EQ(continuityLabel(series.joints()[0]), "C\u2070G\u2070");
  EXPECT_EQ(continuityLabel(series.joints()[1]), "C\u00b2G\u00b2");
  EXPECT_EQ(continuityLabel(series.joints()[3]), "C\u2070G\u00b2");
  // Room for every label on 800 px (joints 133 px apart); none where the room asked for is wider.
  const PlotFrame frame{0, 0, 800, 200};
  const PlotPicture roomy = layoutPlot(series, plotMapping(series, PlotAxis::T, series.kappaRange(), frame));
  ASSERT_EQ(roomy.joints.size(), 4u);
  for (const PlotJointMark& m : roomy.joints) EXPECT_TRUE(m.label) << "joint " << m.joint;
  PlotLayoutOptions wide;
  wide.jointLabelSpacingPx = 1000.0f;
  const PlotPicture crowded = layoutPlot(series, plotMapping(series, PlotAxis::T, series.kappaRange(), frame), wide);
  for (const PlotJointMark& m : crowded.joints) EXPECT_FALSE(m.label) << "joint " << m.joint;
  // A series told not to classify has none, and no labels.
  PlotSeries bare(false);
  bare.update(c, 800);
  EXPECT_FALSE(bare.joints()[0].C);
  EXPECT_EQ(continuityLabel(bare.joints()[0]), "");
  const PlotPicture unlabelled = layoutPlot(bare, plotMapping(bare, PlotAxis::T, bare.kappaRange(), frame));
  for (const PlotJointMark& m : unlabelled.joints) EXPECT_FALSE(m.label);
}

TEST(CurvaturePlot, NiceTicks) {
  EXPECT_EQ(niceTicks(0.0, 10.0, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(niceTicks(-0.13, 0.42, 3), (std::vector<double>{0, 0.2, 0.4}));
  EXPECT_EQ(niceTicks(1.0, 1.0, 3), std::vector<double>{});
  EXPECT_EQ(niceTicks(3.0, 7.0, 1), (std::vector<double>{5}));
}

// ---- The widget in a headless ImGui context: no GL, only the draw data. ----

class HeadlessImGui {
 public:
  HeadlessImGui() {
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;  // As the OpenGL 3 backend says.
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    io.DisplaySize = ImVec2(1200, 800);
    io.DeltaTime = 1.0f / 60.0f;
  }
  ~HeadlessImGui() { ImGui::DestroyContext(context_); }
  HeadlessImGui(const HeadlessImGui&) = delete;
  HeadlessImGui& operator=(const HeadlessImGui&) = delete;

  /// One frame with the widget at (10, 10) of a window, the pointer at `mouse`; returns what it reported and
  /// sets `vertices` to the frame's vertex count.
  PlotResult frame(const PlotSeries& series, PlotState& state, const PlotInput& input, float w, float h, ImVec2 mouse,
                   bool down, int& vertices) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = mouse;
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(1200, 800));
    ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoDecoration);
    ImGui::SetCursorScreenPos(ImVec2(10, 10));
    const PlotResult r = drawCurvaturePlot("plot", series, state, input, w, h);
    ImGui::End();
    ImGui::Render();
    vertices = ImGui::GetDrawData()->TotalVtxCount;
    return r;
  }

  /// One frame with three plots of `series` stacked in one window, each `h` high at (10, 10 + i h), the
  /// pointer at `mouse`.
  std::vector<PlotResult> stacked(const PlotSeries& series, std::vector<PlotState>& states, const PlotInput& input,
                                  float w, float h, ImVec2 mouse, bool down) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = mouse;
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(1200, 800));
    ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoDecoration);
    std::vector<PlotResult> results;
    const char* ids[] = {"speed plot", "curvature plot", "curvature along s"};
    for (std::size_t i = 0; i < states.size(); ++i) {
      ImGui::SetCursorScreenPos(ImVec2(10, 10 + static_cast<float>(i) * h));
      results.push_back(drawCurvaturePlot(ids[i % 3], series, states[i], input, w, h));
    }
    ImGui::End();
    ImGui::Render();
    return results;
  }

  /// Every vertex of the last frame's draw data is at a finite position.
  static bool finiteDrawData() {
    const ImDrawData* data = ImGui::GetDrawData();
    for (int l = 0; l < data->CmdListsCount; ++l)
      for (const ImDrawVert& v : data->CmdLists[l]->VtxBuffer)
        if (!std::isfinite(v.pos.x) || !std::isfinite(v.pos.y)) return false;
    return true;
  }

 private:
  ImGuiContext* context_ = nullptr;
};

TEST(CurvaturePlotWidget, DrawsAtAnySizeAndReportsThePointer) {
  const core::Curve c =
      curveOf({cubic({0, 0}, {1, 0}, {2, 0}, {3, 0}), cubic({3, 0}, {3, 0}, {5, 1}, {6, 1})}, {0, 1, 2});
  PlotSeries series;
  series.update(c, 400);
  HeadlessImGui imgui;
  PlotState state;
  PlotInput input;
  input.marker = SplineParam{1, 0.5};
  int vertices = 0;
  const ImVec2 away(1100, 700);
  for (const auto& [w, h] : {std::pair{60.0f, 40.0f}, std::pair{700.0f, 300.0f}, std::pair{1.0f, 1.0f}}) {
    for (PlotQuantity q : {PlotQuantity::Curvature, PlotQuantity::Speed}) {
      for (PlotAxis axis : {PlotAxis::T, PlotAxis::ArcLength}) {
        state.axis = axis;
        state.quantity = q;
        imgui.frame(series, state, input, w, h, away, false, vertices);
        EXPECT_GT(vertices, 0) << w << "x" << h;
        EXPECT_TRUE(HeadlessImGui::finiteDrawData()) << w << "x" << h;
        EXPECT_EQ(*state.lastRange, series.range(q));
      }
    }
  }
  state.quantity = PlotQuantity::Curvature;
  // Big: the frame's width is what the series should sample for next.
  imgui.frame(series, state, input, 700, 300, away, false, vertices);
  EXPECT_GT(state.widthPx, 500);
  EXPECT_LT(state.widthPx, 700);
  // The pointer over the middle of the plot, then a press there.
  PlotResult r = imgui.frame(series, state, input, 700, 300, ImVec2(360, 160), false, vertices);
  r = imgui.frame(series, state, input, 700, 300, ImVec2(360, 160), false, vertices);
  ASSERT_TRUE(r.hovered);
  EXPECT_FALSE(r.clicked);
  const double x = series.abscissa(state.axis, *r.hovered);
  const auto [a0, a1] = series.domain(state.axis);
  EXPECT_GT(x, a0 + 0.2 * (a1 - a0));
  EXPECT_LT(x, a0 + 0.8 * (a1 - a0));
  r = imgui.frame(series, state, input, 700, 300, ImVec2(360, 160), true, vertices);
  EXPECT_TRUE(r.clicked);
  ASSERT_TRUE(r.hovered);
  r = imgui.frame(series, state, input, 700, 300, ImVec2(360, 160), false, vertices);
  EXPECT_FALSE(r.clicked);
  // An empty series (no curve) draws its frame and a line of text.
  PlotSeries none;
  imgui.frame(none, state, input, 300, 200, ImVec2(100, 100), false, vertices);
  EXPECT_GT(vertices, 0);
  // A huge curve, drawn at the big size.
  PlotSeries huge;
  huge.update(plot_curves::interpolatedCurve(plot_curves::spiralPoints(10000)), state.widthPx);
  for (PlotQuantity q : {PlotQuantity::Curvature, PlotQuantity::Speed}) {
    state.quantity = q;
    imgui.frame(huge, state, input, 700, 300, ImVec2(360, 160), false, vertices);
    EXPECT_GT(vertices, 0);
    EXPECT_LT(vertices, 65536);
    EXPECT_TRUE(HeadlessImGui::finiteDrawData());
    std::printf("10^4 knots drawn with %d vertices (%s)\n", vertices, q == PlotQuantity::Speed ? "speed" : "kappa");
  }
}

TEST(CurvaturePlotWidget, ThreeStackedPlotsShareTheCursor) {
  // Speed against t, κ against t, κ against s: one series, three states, one window. The pointer over the
  // middle plot: only it reports a place; a press there clicks it alone.
  const core::Curve c =
      curveOf({cubic({0, 0}, {1, 1}, {2, 0}, {3, 0}), cubic({3, 0}, {4, 0}, {5, 1}, {6, 1})}, {0, 1, 3});
  PlotSeries series;
  series.update(c, 600);
  HeadlessImGui imgui;
  std::vector<PlotState> states(3);
  states[0].quantity = PlotQuantity::Speed;
  states[2].axis = PlotAxis::ArcLength;
  PlotInput input;
  input.marker = SplineParam{0, 0.25};
  const ImVec2 middle(360, 10 + 200 + 100);
  std::vector<PlotResult> r = imgui.stacked(series, states, input, 700, 200, middle, false);
  r = imgui.stacked(series, states, input, 700, 200, middle, false);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_FALSE(r[0].hovered);
  ASSERT_TRUE(r[1].hovered);
  EXPECT_FALSE(r[2].hovered);
  EXPECT_TRUE(HeadlessImGui::finiteDrawData());
  r = imgui.stacked(series, states, input, 700, 200, middle, true);
  EXPECT_FALSE(r[0].clicked);
  EXPECT_TRUE(r[1].clicked);
  EXPECT_FALSE(r[2].clicked);
  // Each held its own range: the speed's starts at 0.
  EXPECT_EQ(*states[0].lastRange, series.speedRange());
  EXPECT_EQ(*states[1].lastRange, series.kappaRange());
  EXPECT_EQ(states[0].lastRange->lo, 0.0);
  // Away from all three: none reports a place; they share a width, the one to sample for.
  r = imgui.stacked(series, states, input, 700, 200, ImVec2(-1, -1), false);
  for (const PlotResult& each : r) EXPECT_FALSE(each.hovered);
  EXPECT_EQ(states[0].widthPx, states[1].widthPx);
  EXPECT_GT(states[0].widthPx, 500);
}

TEST(CurvaturePlotWidget, HoldsTheRangeWhileAsked) {
  core::Curve c = curveOf({cubic({0, 0}, {1, 0}, {2, 0}, {3, 0}), cubic({3, 0}, {4, 0}, {5, 1}, {6, 1})}, {0, 1, 2});
  PlotSeries series;
  series.update(c, 400);
  HeadlessImGui imgui;
  PlotState state;
  PlotInput input;
  int vertices = 0;
  imgui.frame(series, state, input, 500, 300, ImVec2(-1, -1), false, vertices);
  ASSERT_TRUE(state.lastRange);
  const KappaRange before = *state.lastRange;
  EXPECT_EQ(before, series.kappaRange());
  // A drag makes the curve bend harder; while the range is held the plot keeps the old one.
  c.knots[2].in = {5, 2};
  series.update(c, state.widthPx);
  ASSERT_NE(series.kappaRange(), before);
  input.holdRange = true;
  imgui.frame(series, state, input, 500, 300, ImVec2(-1, -1), false, vertices);
  EXPECT_EQ(*state.lastRange, before);
  input.holdRange = false;
  imgui.frame(series, state, input, 500, 300, ImVec2(-1, -1), false, vertices);
  EXPECT_EQ(*state.lastRange, series.kappaRange());
}

TEST(CurvaturePlotWidget, ReadoutNamesTheValues) {
  const core::Curve c =
      curveOf({cubic({0, 0}, {1, 0}, {2, 0}, {3, 0}), cubic({3, 0}, {4, 0}, {5, 1}, {6, 1})}, {0, 1, 2});
  PlotSeries series;
  series.update(c, 400);
  EXPECT_EQ(plotReadout(series, {0, 0.5}, nullptr), "t = 0.5   s = 1.5   \u03ba = 0");
  // The joint: velocities 3 (1, 0) on both sides (Δ = 1), accelerations 0 and 6 (0, 1), κ 0 and 2/3: C¹G¹.
  EXPECT_EQ(plotReadout(series, {1, 0.0}, &series.joints()[0]),
            "t = 1   s = 3   \u03ba\u207b = 0   \u03ba\u207a = 0.66667   C\u00b9G\u00b9");
  // Speed: 3 at u = 0.5 of the straight segment, 3 on both sides of the joint, ratio 1.
  EXPECT_EQ(plotReadout(series, {0, 0.5}, nullptr, PlotQuantity::Speed), "t = 0.5   s = 1.5   |x\u2032| = 3");
  EXPECT_EQ(plotReadout(series, {1, 0.0}, &series.joints()[0], PlotQuantity::Speed),
            "t = 1   s = 3   |x\u2032\u207b| = 3   |x\u2032\u207a| = 3   ratio = 1   C\u00b9G\u00b9");
  const core::Curve r =
      curveOf({cubic({0, 0}, {1, 1}, {2, 1}, {3, 0}), cubic({3, 0}, {3, 0}, {4, 2}, {5, 0})}, {0, 1, 2});
  series.update(r, 400);
  EXPECT_NE(plotReadout(series, {1, 0.0}, nullptr).find("\u03ba = undefined"), std::string::npos);
}

}  // namespace
}  // namespace continuum::app
