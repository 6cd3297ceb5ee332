// C² cubic interpolation (MATH.md §5) and parameterizations (§6), against formulas derived independently:
// the Bessel parabola, the quadratic end's defining equation, C² conditions at every joint, the few-point
// conventions by hand, Foley's reversal symmetry, Nielson's affine invariance, the lecture's circle figure.
// (scipy's CubicSpline checks natural / clamped / not-a-knot / periodic in tests/scripts/scipy_fit_check.py.)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <glm/geometric.hpp>

#include "core/continuity.hpp"
#include "core/curvature.hpp"
#include "core/interpolation.hpp"
#include "core/parameterization.hpp"

namespace continuum::core {
namespace {

std::vector<Vec2> randomPoints(std::mt19937& rng, int m) {
  std::uniform_real_distribution<double> c(-3, 3);
  std::vector<Vec2> p;
  for (int i = 0; i < m; ++i) p.push_back({c(rng), c(rng)});
  return p;
}

CubicSpline<2> fitOrDie(const std::vector<Vec2>& k, const std::vector<double>& t, EndSpec<2> a, EndSpec<2> b,
                        bool closed = false) {
  auto r = interpolateCubic<2>(k, t, a, b, closed);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? *r : CubicSpline<2>{};
}

/// x^(r) from the left and right of knot i (1 <= i < n), in global t.
Vec2 sideDerivative(const CubicSpline<2>& c, int i, int r, bool right) {
  const BezierSpline2 s = toBezierSpline(c);
  return right ? derivative(s, SplineParam{i, 0.0}, r) : derivative(s, SplineParam{i - 1, 1.0}, r);
}

TEST(Interpolation, EveryEndConditionGivesC2JointsThroughTheKnots) {
  std::mt19937 rng(21);
  const EndCondition all[] = {EndCondition::Natural, EndCondition::Bessel, EndCondition::Clamped,
                              EndCondition::NotAKnot, EndCondition::Quadratic};
  for (int m : {4, 5, 9}) {
    const auto k = randomPoints(rng, m);
    const auto t = *parameterize<2>(k, Parameterization::Centripetal, false);
    for (EndCondition a : all) {
      for (EndCondition b : all) {
        const auto c = fitOrDie(k, t, {a, Vec2(1, -2)}, {b, Vec2(0.5, 3)});
        for (int i = 0; i < m; ++i) EXPECT_EQ(c.points[3 * i], k[i]);
        for (int i = 1; i + 1 < m; ++i) {
          for (int r = 1; r <= 2; ++r) {
            const Vec2 l = sideDerivative(c, i, r, false), rr = sideDerivative(c, i, r, true);
            EXPECT_LT(glm::length(l - rr), 1e-10 * (1 + glm::length(l))) << "joint " << i << " order " << r;
          }
        }
      }
    }
  }
}

TEST(Interpolation, EndConditionsHoldTheirDefiningEquations) {
  std::mt19937 rng(22);
  const auto k = randomPoints(rng, 7);
  const auto t = *parameterize<2>(k, Parameterization::Chordal, false);
  const int n = 6;
  const auto& b = [&](EndCondition e) { return fitOrDie(k, t, {e, Vec2(2, 1)}, {e, Vec2(-1, 4)}).points; };
  // Natural: b1 = (b0 + b2) / 2 and b_{3n-1} = (b_{3n-2} + b_{3n}) / 2 (MATH.md §5).
  auto nat = b(EndCondition::Natural);
  EXPECT_LT(glm::length(nat[1] - 0.5 * (nat[0] + nat[2])), 1e-13);
  EXPECT_LT(glm::length(nat[3 * n - 1] - 0.5 * (nat[3 * n - 2] + nat[3 * n])), 1e-13);
  // Clamped: b1 = k0 + Delta0/3 x'(t0), b_{3n-1} = kn - Delta_{n-1}/3 x'(tn).
  auto cl = b(EndCondition::Clamped);
  EXPECT_LT(glm::length(cl[1] - (k[0] + (t[1] - t[0]) / 3 * Vec2(2, 1))), 1e-13);
  EXPECT_LT(glm::length(cl[3 * n - 1] - (k[n] - (t[n] - t[n - 1]) / 3 * Vec2(-1, 4))), 1e-13);
  // Quadratic: b0 - 3 b1 + 3 b2 - b3 = 0 at both ends.
  auto q = b(EndCondition::Quadratic);
  EXPECT_LT(glm::length(q[0] - 3.0 * q[1] + 3.0 * q[2] - q[3]), 1e-12);
  EXPECT_LT(glm::length(q[3 * n] - 3.0 * q[3 * n - 1] + 3.0 * q[3 * n - 2] - q[3 * n - 3]), 1e-12);
  // Bessel: the tangent of the parabola through the first / last three knots, written as in MATH.md §5.
  auto be = b(EndCondition::Bessel);
  const double t0 = t[0], t1 = t[1], t2 = t[2];
  const Vec2 p0 = -((t2 - t0) + (t1 - t0)) / ((t2 - t0) * (t1 - t0)) * k[0] +
                  (t2 - t0) / ((t2 - t1) * (t1 - t0)) * k[1] - (t1 - t0) / ((t2 - t1) * (t2 - t0)) * k[2];
  EXPECT_LT(glm::length(be[1] - (k[0] + (t1 - t0) / 3 * p0)), 1e-12);
  const double tn = t[n], tm = t[n - 1], tl = t[n - 2];
  const Vec2 pn = ((tn - tm) + (tn - tl)) / ((tn - tm) * (tn - tl)) * k[n] -
                  (tn - tl) / ((tn - tm) * (tm - tl)) * k[n - 1] + (tn - tm) / ((tm - tl) * (tn - tl)) * k[n - 2];
  EXPECT_LT(glm::length(be[3 * n - 1] - (k[n] - (tn - tm) / 3 * pn)), 1e-12);
  // Not-a-knot: x''' continuous at t1 and t_{n-1}; x''' of a cubic segment is 6 (b3 - 3 b2 + 3 b1 - b0) / Delta^3.
  auto nak = b(EndCondition::NotAKnot);
  auto third = [&](int seg) {
    const auto* s = &nak[3 * seg];
    const double d = t[seg + 1] - t[seg];
    return 6.0 * (s[3] - 3.0 * s[2] + 3.0 * s[1] - s[0]) / (d * d * d);
  };
  EXPECT_LT(glm::length(third(0) - third(1)), 1e-9 * (1 + glm::length(third(0))));
  EXPECT_LT(glm::length(third(n - 1) - third(n - 2)), 1e-9 * (1 + glm::length(third(n - 1))));
}

TEST(Interpolation, TwoPointConventions) {
  const std::vector<Vec2> k = {{0, 0}, {3, 6}};
  const std::vector<double> t = {0, 2};
  // Natural, Bessel, not-a-knot, quadratic: the straight segment b1 = (2k0 + k1)/3, b2 = (k0 + 2k1)/3.
  for (EndCondition e :
       {EndCondition::Natural, EndCondition::Bessel, EndCondition::NotAKnot, EndCondition::Quadratic}) {
    const auto c = fitOrDie(k, t, {e, {}}, {e, {}});
    ASSERT_EQ(c.points.size(), 4u);
    EXPECT_LT(glm::length(c.points[1] - Vec2(1, 2)), 1e-15);
    EXPECT_LT(glm::length(c.points[2] - Vec2(2, 4)), 1e-15);
  }
  // Clamped at both ends: the Hermite cubic, b1 = k0 + Delta/3 v0, b2 = k1 - Delta/3 v1.
  const auto h = fitOrDie(k, t, {EndCondition::Clamped, Vec2(3, 0)}, {EndCondition::Clamped, Vec2(0, -3)});
  EXPECT_LT(glm::length(h.points[1] - Vec2(2, 0)), 1e-15);
  EXPECT_LT(glm::length(h.points[2] - Vec2(3, 8)), 1e-15);
}

TEST(Interpolation, ThreePointsGiveTheParabola) {
  // Knots on y = x^2 at x = t (so the parabola in t is (t, t^2) exactly, with x'(t) = (1, 2t)).
  const std::vector<Vec2> k = {{0, 0}, {1, 1}, {3, 9}};
  const std::vector<double> t = {0, 1, 3};
  for (EndCondition e : {EndCondition::Bessel, EndCondition::Quadratic, EndCondition::NotAKnot}) {
    const auto c = fitOrDie(k, t, {e, {}}, {e, {}});
    const BezierSpline2 s = toBezierSpline(c);
    for (double tt = 0; tt <= 3.0; tt += 0.25) {
      EXPECT_LT(glm::length(evaluate(s, tt) - Vec2(tt, tt * tt)), 1e-13) << name(e) << " t " << tt;
    }
  }
}

TEST(Interpolation, ClosedCurvesArePeriodicC2) {
  std::mt19937 rng(23);
  for (int m : {3, 4, 11}) {
    const auto k = randomPoints(rng, m);
    const auto t = *parameterize<2>(k, Parameterization::Chordal, true);
    const auto c = fitOrDie(k, t, {}, {}, true);
    ASSERT_EQ(c.points.size(), static_cast<size_t>(3 * m + 1));
    EXPECT_EQ(c.points.back(), c.points.front());
    for (const JointReport& j : classifyJoints(toBezierSpline(c))) EXPECT_EQ(j.C, 2) << "joint " << j.index;
  }
}

TEST(Interpolation, CollinearPointsGiveAStraightResult) {
  const std::vector<Vec2> k = {{0, 0}, {1, 2}, {1.5, 3}, {4, 8}, {5, 10}};
  for (EndCondition e :
       {EndCondition::Natural, EndCondition::Bessel, EndCondition::NotAKnot, EndCondition::Quadratic}) {
    const auto c = fitOrDie(k, *parameterize<2>(k, Parameterization::Foley, false), {e, {}}, {e, {}});
    for (const auto& p : c.points) EXPECT_NEAR(2 * p.x - p.y, 0.0, 1e-13);
  }
}

TEST(Interpolation, ErrorsAreReportedNeverNaN) {
  const std::vector<Vec2> one = {{0, 0}};
  EXPECT_FALSE(interpolateCubic<2>(one, std::vector<double>{0.0}, {}, {}, false).ok());
  const std::vector<Vec2> two = {{0, 0}, {1, 0}};
  EXPECT_FALSE(interpolateCubic<2>(two, std::vector<double>{0.0, 1.0, 2.0}, {}, {}, true).ok());
  EXPECT_FALSE(interpolateCubic<2>(two, std::vector<double>{1.0, 1.0}, {}, {}, false).ok());
  auto missing = interpolateCubic<2>(two, std::vector<double>{0.0, 1.0}, {EndCondition::Clamped, {}}, {}, false);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("start_tangent"), std::string::npos) << missing.error().message;
  const std::vector<Vec2> coincide = {{0, 0}, {1, 1}, {1, 1}, {2, 0}};
  auto r = parameterize<2>(coincide, Parameterization::Chordal, false);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "points 1 and 2 coincide");
  EXPECT_TRUE(parameterize<2>(coincide, Parameterization::Uniform, false).ok());
}

TEST(Parameterization, ClosedFormsOfEachMethod) {
  const std::vector<Vec2> k = {{0, 0}, {3, 4}, {3, 0}, {7, 3}};  // Chords 5, 4, 5.
  EXPECT_EQ(*parameterIntervals<2>(k, Parameterization::Uniform, false), (std::vector<double>{1, 1, 1}));
  EXPECT_EQ(*parameterIntervals<2>(k, Parameterization::Chordal, false), (std::vector<double>{5, 4, 5}));
  const auto cen = *parameterIntervals<2>(k, Parameterization::Centripetal, false);
  EXPECT_DOUBLE_EQ(cen[0], std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(cen[1], 2.0);
  // Foley by hand: interior angle at k1 between (-3,-4) and (0,-4): cos = 16/20; at k2 between (0,4) and (4,3):
  // cos = 12/20. alphaHat = min(pi - alpha, pi/2).
  const double a1 = std::min(std::numbers::pi - std::acos(0.8), std::numbers::pi / 2);
  const double a2 = std::min(std::numbers::pi - std::acos(0.6), std::numbers::pi / 2);
  const auto fol = *parameterIntervals<2>(k, Parameterization::Foley, false);
  EXPECT_NEAR(fol[0], 5 * (1 + 1.5 * a1 * 4 / (5 + 4)), 1e-14);
  EXPECT_NEAR(fol[1], 4 * (1 + 1.5 * a1 * 5 / (5 + 4) + 1.5 * a2 * 5 / (4 + 5)), 1e-14);
  EXPECT_NEAR(fol[2], 5 * (1 + 1.5 * a2 * 4 / (4 + 5)), 1e-14);
}

TEST(Parameterization, FoleyIsSymmetricUnderReversal) {
  std::mt19937 rng(24);
  for (bool closed : {false, true}) {
    auto k = randomPoints(rng, 9);
    const auto forward = *parameterIntervals<2>(k, Parameterization::Foley, closed);
    std::vector<Vec2> rev(k.rbegin(), k.rend());
    const auto backward = *parameterIntervals<2>(rev, Parameterization::Foley, closed);
    const size_t n = forward.size();
    for (size_t i = 0; i < n; ++i) {
      // Open: interval i of the reversed list is interval n-1-i. Closed: the reversed list starts at k_{m-1},
      // so its interval i joins k_{m-1-i} and k_{m-2-i}: forward interval (m-2-i) mod m.
      const size_t j = closed ? (2 * n - 2 - i) % n : n - 1 - i;
      EXPECT_NEAR(backward[i], forward[j], 1e-13) << "interval " << i << (closed ? " closed" : " open");
    }
  }
}

TEST(Parameterization, AffineInvariantUnderRandomAffineMaps) {
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> c(-2, 2);
  for (int trial = 0; trial < 10; ++trial) {
    const auto k = randomPoints(rng, 8);
    const auto base = *parameterIntervals<2>(k, Parameterization::Affine, false);
    double a = c(rng), b = c(rng), cc = c(rng), d = c(rng);
    if (std::abs(a * d - b * cc) < 0.1) d += 1.0;  // Keep the map well away from singular.
    std::vector<Vec2> mapped;
    for (const auto& p : k) mapped.push_back({a * p.x + b * p.y + 5, cc * p.x + d * p.y - 2});
    const auto moved = *parameterIntervals<2>(mapped, Parameterization::Affine, false);
    for (size_t i = 0; i < base.size(); ++i) EXPECT_NEAR(moved[i], base[i], 1e-9 * base[i]) << "trial " << trial;
  }
  // The 2D closed form of MATH.md §6 on a small example.
  const std::vector<Vec2> k = {{0, 0}, {2, 1}, {1, 3}, {-1, 1}};
  Vec2 mean(0.0);
  for (const auto& p : k) mean += p / 4.0;
  double vx = 0, vy = 0, vxy = 0;
  for (const auto& p : k) {
    vx += (p.x - mean.x) * (p.x - mean.x) / 4;
    vy += (p.y - mean.y) * (p.y - mean.y) / 4;
    vxy += (p.x - mean.x) * (p.y - mean.y) / 4;
  }
  const auto got = *parameterIntervals<2>(k, Parameterization::Affine, false);
  for (size_t i = 0; i + 1 < k.size(); ++i) {
    const Vec2 v = k[i + 1] - k[i];
    const double expected = std::sqrt((v.x * v.x * vy - 2 * v.x * v.y * vxy + v.y * v.y * vx) / (vx * vy - vxy * vxy));
    EXPECT_NEAR(got[i], expected, 1e-13);
  }
  // Collinear data: the pseudo-inverse keeps the direction along the line.
  const std::vector<Vec2> line = {{0, 0}, {1, 1}, {3, 3}};
  const auto l = *parameterIntervals<2>(line, Parameterization::Affine, false);
  EXPECT_NEAR(l[1] / l[0], 2.0, 1e-12);
  const std::vector<Vec2> same = {{1, 1}, {1, 1}, {1, 1}};
  EXPECT_FALSE(parameterIntervals<2>(same, Parameterization::Affine, false).ok());
}

TEST(Interpolation, LectureCircleFigure) {
  // Knots every 7.5 degrees on a quarter of the unit circle (MATH.md §5): the Bessel end keeps kappa(t0) >= 0.97,
  // the natural end forces kappa(t0) = 0.
  std::vector<Vec2> k;
  for (int i = 0; i <= 12; ++i) {
    const double a = i * 7.5 * std::numbers::pi / 180;
    k.push_back({std::cos(a), std::sin(a)});
  }
  const auto t = *parameterize<2>(k, Parameterization::Chordal, false);
  const auto bessel = toBezierSpline(fitOrDie(k, t, {EndCondition::Bessel, {}}, {EndCondition::Bessel, {}}));
  const auto natural = toBezierSpline(fitOrDie(k, t, {EndCondition::Natural, {}}, {EndCondition::Natural, {}}));
  const double kb = *curvature(bessel.segments.front(), 0.0), kn = *curvature(natural.segments.front(), 0.0);
  std::printf("circle, 7.5 degree knots: bessel kappa(t0) = %.6f, natural kappa(t0) = %.3g\n", kb, kn);
  EXPECT_GE(kb, 0.97);
  EXPECT_NEAR(kn, 0.0, 1e-12);
  // MATH.md: with a step theta the Bessel end dips to about 1 - 1.4 theta^2; 0.47 at 45 degrees.
  std::vector<Vec2> coarse;
  for (int i = 0; i <= 4; ++i)
    coarse.push_back({std::cos(i * std::numbers::pi / 4), std::sin(i * std::numbers::pi / 4)});
  const auto tc = *parameterize<2>(coarse, Parameterization::Chordal, false);
  const auto bc = toBezierSpline(fitOrDie(coarse, tc, {EndCondition::Bessel, {}}, {EndCondition::Bessel, {}}));
  EXPECT_NEAR(*curvature(bc.segments.front(), 0.0), 0.47, 0.02);
}

}  // namespace
}  // namespace continuum::core
