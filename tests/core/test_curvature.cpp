// Curvature: closed forms (parabola, MATH.md §2 end formula, a circle's cubic approximation), sign
// conventions, 3D, comb teeth per MATH.md §7, inflections, extrema and sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <glm/geometric.hpp>

#include "core/curvature.hpp"
#include "core/tolerances.hpp"

namespace continuum::core {
namespace {

/// y = x^2 on x in [x0, x1] as a quadratic Bezier with x linear in u: x = x0 + (x1 - x0) u.
Bezier2 parabola(double x0, double x1) {
  const double xm = 0.5 * (x0 + x1);
  // Control points: ends on the parabola, middle at the intersection of the end tangents.
  return Bezier2{{{x0, x0 * x0}, {xm, x0 * x1}, {x1, x1 * x1}}};
}

double parabolaCurvature(double x) {
  return 2.0 / std::pow(1 + 4 * x * x, 1.5);
}

TEST(Curvature, ParabolaMatchesClosedForm) {
  const auto b = parabola(-1.0, 2.0);
  for (double u = 0; u <= 1.0; u += 0.1) {
    const double x = -1.0 + 3.0 * u;
    ASSERT_TRUE(curvature(b, u));
    EXPECT_NEAR(*curvature(b, u), parabolaCurvature(x), 1e-13) << "x " << x;  // Turning left: positive.
  }
  // Reversed direction turns right: negative.
  Bezier2 reversed{{b.p[2], b.p[1], b.p[0]}};
  EXPECT_NEAR(*curvature(reversed, 0.5), -parabolaCurvature(0.5), 1e-13);
}

TEST(Curvature, EndCurvatureMatchesAreaFormula) {
  // MATH.md §2: kappa(0) = 2(d-1)/d * area(b0, b1, b2) / |b1 - b0|^3 (signed area in 2D).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> c(-1, 1);
  for (int d = 2; d <= 6; ++d) {
    for (int trial = 0; trial < 5; ++trial) {
      Bezier2 b;
      for (int j = 0; j <= d; ++j) b.p.push_back({c(rng), c(rng)});
      const Vec2 e1 = b.p[1] - b.p[0], e2 = b.p[2] - b.p[0];
      const double area = 0.5 * (e1.x * e2.y - e1.y * e2.x);
      const double expected = 2.0 * (d - 1) / d * area / std::pow(glm::length(e1), 3);
      EXPECT_NEAR(*curvature(b, 0.0), expected, 1e-10 * (1 + std::abs(expected))) << "degree " << d;
    }
  }
  // Cubic form (2/3) e / h^2: handle length h = 0.5 along x, next point at distance e = 0.3 above.
  const Bezier2 cubic{{{0, 0}, {0.5, 0}, {1.2, 0.3}, {2, 0}}};
  EXPECT_NEAR(*curvature(cubic, 0.0), 2.0 / 3.0 * 0.3 / 0.25, 1e-14);
}

TEST(Curvature, CircleArcApproximation) {
  // The standard cubic for a circular arc of angle theta, radius R: handles of length k = 4/3 tan(theta/4) R
  // along the end tangents. At the ends the curvature is exactly (2/3) e / h^2 (MATH.md §2) with h = k and
  // e = R - b2.x the distance of b2 from the tangent line x = R. Inside, the cubic only approximates the
  // circle: its curvature stays within 1e-3 of 1/R at 30 degrees (the deviation measured is 3e-4).
  const double r = 2.5, theta = std::numbers::pi / 6;
  const double k = 4.0 / 3.0 * std::tan(theta / 4) * r;
  const Vec2 p0{r, 0}, p3{r * std::cos(theta), r * std::sin(theta)};
  const Bezier2 arc{{p0, p0 + Vec2(0, k), p3 + k * Vec2(std::sin(theta), -std::cos(theta)), p3}};
  EXPECT_NEAR(*curvature(arc, 0.0), 2.0 / 3.0 * (r - arc.p[2].x) / (k * k), 1e-14);
  EXPECT_NEAR(*curvature(arc, 1.0), *curvature(arc, 0.0), 1e-14);  // Symmetric.
  for (double u = 0; u <= 1.0; u += 0.05) EXPECT_NEAR(*curvature(arc, u), 1.0 / r, 1e-3 / r) << "u " << u;
}

TEST(Curvature, ThreeDimensionalIsUnsignedAndRotationInvariant) {
  const auto b2 = parabola(-1.0, 1.0);
  // Embed the reversed (right-turning) parabola in a tilted plane.
  const Vec3 ex = glm::normalize(Vec3(1, 1, 0)), ey = glm::normalize(Vec3(-1, 1, 1));
  Bezier3 b3;
  for (int j = 2; j >= 0; --j) b3.p.push_back(b2.p[j].x * ex + b2.p[j].y * ey + Vec3(3, -1, 2));
  for (double u : {0.0, 0.3, 0.5, 1.0}) {
    EXPECT_NEAR(*curvature(b3, u), parabolaCurvature(1 - 2 * u), 1e-13);
    // The curvature vector points to the centre of curvature: towards +ey at the vertex.
  }
  const Vec3 k = *curvatureVector(b3, 0.5);
  EXPECT_NEAR(glm::length(k), 2.0, 1e-13);
  EXPECT_NEAR(glm::dot(glm::normalize(k), ey), 1.0, 1e-13);
}

TEST(Curvature, CombTeethPointAwayFromTheCentre) {
  const auto b = parabola(-1.0, 1.0);
  BezierSpline2 s{{b}, {0.0, 1.0}, false};
  const double scale = 0.1;
  const Comb<2> comb = curvatureComb(s, scale, 4);
  ASSERT_EQ(comb.base.size(), 5u);
  ASSERT_EQ(comb.segmentStart, (std::vector<int>{0, 5}));
  EXPECT_TRUE(comb.jointTicks.empty());
  for (size_t i = 0; i < comb.base.size(); ++i) {
    const double x = -1.0 + 2.0 * i / 4.0;
    EXPECT_NEAR(glm::length(comb.tip[i] - comb.base[i]), scale * parabolaCurvature(x), 1e-14);
  }
  // At the vertex (0, 0) the centre of curvature is above (0, 0.5): the tooth points down, length 0.2.
  EXPECT_NEAR(comb.tip[2].x, 0.0, 1e-15);
  EXPECT_NEAR(comb.tip[2].y, -0.2, 1e-14);
}

/// MATH.md §2 from derivative() alone, with curvature()'s floor: no speed, no curvature.
template <int D>
bool plainDefined(const Bezier<D>& b, double u) {
  const double speed = glm::length(derivative(b, u, 1));
  return !(speed <= kCoincidentRelative * controlBounds(b).extent() || speed == 0.0);
}
template <int D>
Vec<D> plainCurvatureVector(const Bezier<D>& b, double u) {
  const Vec<D> v = derivative(b, u, 1), a = derivative(b, u, 2);
  const double vv = glm::dot(v, v);
  return (a - (glm::dot(a, v) / vv) * v) / vv;
}
template <int D>
double plainCurvatureMagnitude(const Bezier<D>& b, double u) {
  const Vec<D> v = derivative(b, u, 1), a = derivative(b, u, 2);
  const double speed = glm::length(v);
  if constexpr (D == 2) {
    return std::abs(v.x * a.y - v.y * a.x) / (speed * speed * speed);
  } else {
    return glm::length(glm::cross(v, a)) / (speed * speed * speed);
  }
}
/// The parameter of tooth j: curvatureComb's retracted-end rule (kRetractedEndInset = 1e-3).
template <int D>
double plainToothParameter(const Bezier<D>& b, int j, int density) {
  const double u = static_cast<double>(j) / density;
  if (plainDefined(b, u)) return u;
  return u < 0.5 ? 1e-3 : 1.0 - 1e-3;
}

/// The comb of MATH.md §7 computed the plain way, one evaluate() and two derivative() per tooth.
template <int D>
Comb<D> plainComb(const BezierSpline<D>& s, double scale, int density) {
  Comb<D> comb;
  for (const auto& seg : s.segments) {
    comb.segmentStart.push_back(static_cast<int>(comb.base.size()));
    for (int j = 0; j <= density; ++j) {
      const double u = plainToothParameter(seg, j, density);
      const Vec<D> x = evaluate(seg, u);
      comb.base.push_back(x);
      comb.tip.push_back(plainDefined(seg, u) ? x - scale * plainCurvatureVector(seg, u) : x);
    }
  }
  comb.segmentStart.push_back(static_cast<int>(comb.base.size()));
  return comb;
}

template <int D>
void expectCombMatchesThePlainOne(std::mt19937& rng) {
  // Degrees 1 to 6 and 17 (beyond the in-place evaluation), retracted handles among them.
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  BezierSpline<D> s;
  s.knots = {0.0};
  for (int degree : {1, 2, 3, 4, 5, 6, 17, 3, 3}) {
    Bezier<D> b;
    for (int i = 0; i <= degree; ++i) {
      Vec<D> p;
      for (int k = 0; k < D; ++k) p[k] = coordinate(rng);
      b.p.push_back(p);
    }
    if (s.segments.size() == 7) b.p[1] = b.p[0];                // Retracted at the start.
    if (s.segments.size() == 8) b.p[degree - 1] = b.p[degree];  // Retracted at the end.
    s.segments.push_back(b);
    s.knots.push_back(s.knots.back() + 1.0);
  }
  const double scale = 0.37;
  const Comb<D> fast = curvatureComb(s, scale, 7), plain = plainComb(s, scale, 7);
  ASSERT_EQ(fast.segmentStart, plain.segmentStart);
  ASSERT_EQ(fast.base.size(), plain.base.size());
  for (std::size_t i = 0; i < fast.base.size(); ++i) {
    EXPECT_EQ(fast.base[i], plain.base[i]) << "tooth " << i;  // Bit for bit: the same operations.
    EXPECT_EQ(fast.tip[i], plain.tip[i]) << "tooth " << i;
  }
  // The auto scale: the longest tooth is `fraction` of the extent, from the same teeth.
  double maxKappa = 0.0;
  for (const auto& seg : s.segments) {
    for (int j = 0; j <= 7; ++j) {
      const double u = plainToothParameter(seg, j, 7);
      if (plainDefined(seg, u)) maxKappa = std::max(maxKappa, plainCurvatureMagnitude(seg, u));
    }
  }
  EXPECT_EQ(autoCombScale(s, 7, 0.15), 0.15 * controlBounds(s).extent() / maxKappa);
  EXPECT_EQ(autoCombScaleOf(controlBounds(s).extent(), maxKappa, 0.15), autoCombScale(s, 7, 0.15));

  // One segment at a time: the same teeth, and the curvature at them (signed in 2D) with its extremes.
  std::vector<CombTooth<D>> teeth;
  for (std::size_t i = 0; i < s.segments.size(); ++i) {
    const Bezier<D>& seg = s.segments[i];
    teeth.clear();
    appendCombTeeth(seg, scale, 7, teeth);
    ASSERT_EQ(teeth.size(), 8u);
    const ToothCurvatures range = combToothCurvatures(seg, 7);
    double least = 1e300, greatest = -1e300;
    for (int j = 0; j <= 7; ++j) {
      const std::size_t k = plain.segmentStart[i] + j;
      EXPECT_EQ(teeth[j].base, plain.base[k]) << "segment " << i << " tooth " << j;
      EXPECT_EQ(teeth[j].tip, plain.tip[k]) << "segment " << i << " tooth " << j;
      const CombTooth<D> alone = combTooth(seg, scale, 7, j);
      EXPECT_EQ(alone.base, teeth[j].base);
      EXPECT_EQ(alone.tip, teeth[j].tip);
      EXPECT_EQ(alone.kappa, teeth[j].kappa);
      const double u = plainToothParameter(seg, j, 7);
      double kappa = plainDefined(seg, u) ? plainCurvatureMagnitude(seg, u) : 0.0;
      if constexpr (D == 2) {  // Signed: positive turning left.
        const Vec<D> v = derivative(seg, u, 1), a = derivative(seg, u, 2);
        if (v.x * a.y - v.y * a.x < 0.0) kappa = -kappa;
      }
      EXPECT_NEAR(teeth[j].kappa, kappa, 1e-9 * std::max(1.0, std::abs(kappa)));
      if (j == 0) {
        EXPECT_EQ(range.first, teeth[j].kappa);
      }
      if (j == 7) {
        EXPECT_EQ(range.last, teeth[j].kappa);
      }
      least = std::min(least, teeth[j].kappa);
      greatest = std::max(greatest, teeth[j].kappa);
    }
    EXPECT_EQ(range.min, least);
    EXPECT_EQ(range.max, greatest);
    EXPECT_EQ(teeth[range.argMin].kappa, least);
    EXPECT_EQ(teeth[range.argMax].kappa, greatest);
  }
}

TEST(Curvature, CombTeethAreThePlainDefinitionBitForBit) {
  std::mt19937 rng(17);
  for (int round = 0; round < 20; ++round) {
    expectCombMatchesThePlainOne<2>(rng);
    expectCombMatchesThePlainOne<3>(rng);
  }
}

TEST(Curvature, RetractedEndStopsInsideTheSegment) {
  const Bezier2 b{{{0, 0}, {0, 0}, {1, 1}, {2, 0}}};
  EXPECT_FALSE(curvature(b, 0.0));
  EXPECT_TRUE(curvature(b, 0.01));
  BezierSpline2 s{{b}, {0.0, 1.0}, false};
  const auto samples = sampleCurvatureUniform(s, 8);
  ASSERT_EQ(samples.size(), 9u);
  EXPECT_GT(samples.front().u, 0.0);
  EXPECT_LT(samples.front().u, 0.01);
  for (const auto& c : samples) EXPECT_TRUE(std::isfinite(c.kappa));
}

TEST(Curvature, InflectionsOfKnownCurves) {
  // x = u, y = u^3 - 1.2 u^2: y'' = 6u - 2.4 vanishes at u = 0.4. Power to Bernstein: b0 = a0,
  // b1 = a0 + a1/3, b2 = a0 + 2 a1/3 + a2/3, b3 = a0 + a1 + a2 + a3.
  const Bezier2 b{{{0, 0}, {1.0 / 3, 0}, {2.0 / 3, -0.4}, {1, -0.2}}};
  const auto r = inflections(b);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0], 0.4, 1e-14);
  // A point-symmetric S curve inflects at its centre.
  const Bezier2 s{{{0, 0}, {1, 1}, {2, -1}, {3, 0}}};
  const auto rs = inflections(s);
  ASSERT_EQ(rs.size(), 1u);
  EXPECT_NEAR(rs[0], 0.5, 1e-14);
  // Straight (with uneven speed) and convex curves have none.
  EXPECT_TRUE(inflections(Bezier2{{{0, 0}, {0.1, 0.2}, {2, 4}, {3, 6}}}).empty());
  EXPECT_TRUE(inflections(Bezier2{{{0, 0}, {0, 1}, {1, 1}, {1, 0}}}).empty());
}

TEST(Curvature, ExtremaOfKnownCurves) {
  // The parabola's curvature peaks at its vertex.
  const auto e = curvatureExtrema(parabola(-1.0, 2.0));
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NEAR(e[0], 1.0 / 3.0, 1e-12);
  // Monotone part of the parabola: none.
  EXPECT_TRUE(curvatureExtrema(parabola(0.5, 2.0)).empty());
  // A straight segment: none.
  EXPECT_TRUE(curvatureExtrema(Bezier2{{{0, 0}, {0.1, 0.2}, {2, 4}, {3, 6}}}).empty());
  // 3D agrees with 2D for a planar curve.
  const auto b2 = parabola(-1.0, 2.0);
  Bezier3 b3;
  for (const auto& p : b2.p) b3.p.push_back({p.x, 0.5 * p.y, -0.5 * p.y * std::sqrt(3.0)});
  const auto e3 = curvatureExtrema(b3);
  ASSERT_EQ(e3.size(), 1u);
  EXPECT_NEAR(e3[0], 1.0 / 3.0, 1e-12);
}

TEST(Curvature, SamplesUniformInArcLength) {
  const auto b = parabola(-1.0, 2.0);
  BezierSpline2 s{{portion(b, 0.0, 0.4), portion(b, 0.4, 1.0)}, {0.0, 1.0, 3.0}, false};
  const auto samples = sampleCurvatureByArcLength(s, 31);
  ASSERT_EQ(samples.size(), 31u);
  const double total = samples.back().arcLength;
  // The parabola's arc length from x = -1 to 2 in closed form.
  auto primitive = [](double x) { return 0.5 * x * std::sqrt(1 + 4 * x * x) + 0.25 * std::asinh(2 * x); };
  EXPECT_NEAR(total, primitive(2.0) - primitive(-1.0), 1e-10);
  for (size_t k = 0; k < samples.size(); ++k) {
    const auto& c = samples[k];
    // Independent check of where the sample sits: x from the point, arc length from the closed form.
    EXPECT_NEAR(primitive(c.point.x) - primitive(-1.0), total * k / 30.0, 1e-8) << "sample " << k;
    EXPECT_NEAR(c.kappa, parabolaCurvature(c.point.x), 1e-12);
  }
  const auto uniform = sampleCurvatureUniform(s, 4);
  ASSERT_EQ(uniform.size(), 10u);
  EXPECT_DOUBLE_EQ(uniform[7].t, 2.0);  // Segment 1, u = 0.5.
}

TEST(Curvature, ParameterAtArcLengthInvertsKnownLengths) {
  // A straight cubic on the x axis with control points 0, 0.1, 0.2, 1: x(u) increases, so the arc length
  // from u = 0 is x(u) itself (uneven speed: the linear guess length / total is far off).
  const Bezier2 line{{{0, 0}, {0.1, 0}, {0.2, 0}, {1, 0}}};
  const double tolerance = 1e-12;
  for (double length : {0.01, 0.2, 0.5, 0.9, 0.999}) {
    const double u = parameterAtArcLength(line, length, 1.0, tolerance);
    EXPECT_NEAR(evaluate(line, u).x, length, 1e-11) << "length " << length << ", tolerance 1e-11";
  }
  // The parabola y = x^2 from x = -1 (x linear in u): the arc length in closed form.
  auto primitive = [](double x) { return 0.5 * x * std::sqrt(1 + 4 * x * x) + 0.25 * std::asinh(2 * x); };
  const auto b = parabola(-1.0, 2.0);
  const double total = primitive(2.0) - primitive(-1.0);
  for (double fraction : {0.1, 0.37, 0.5, 0.8}) {
    const double u = parameterAtArcLength(b, fraction * total, total, tolerance);
    EXPECT_NEAR(primitive(-1.0 + 3.0 * u) - primitive(-1.0), fraction * total, 1e-11) << "fraction " << fraction;
  }
  // Outside [0, total], and a curve of length 0.
  EXPECT_EQ(parameterAtArcLength(b, -1.0, total, tolerance), 0.0);
  EXPECT_EQ(parameterAtArcLength(b, 2.0 * total, total, tolerance), 1.0);
  const Bezier2 point{{{1, 1}, {1, 1}, {1, 1}, {1, 1}}};
  EXPECT_EQ(parameterAtArcLength(point, 0.5, 0.0, tolerance), 0.0);
}

}  // namespace
}  // namespace continuum::core
