// Splines over a global knot vector: locating t, the 1/Delta^r derivative scaling (against finite
// differences in global t), validation of built splines.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "core/spline.hpp"

namespace continuum::core {
namespace {

BezierSpline2 unevenCubicSpline() {
  // Three cubic segments over [0, 0.5, 2, 6]: Delta = 0.5, 1.5, 4.
  const std::vector<Vec2> pts = {{0, 0}, {1, 2}, {2, 2}, {3, 0}, {4, -1}, {5, 1}, {6, 3}, {7, 2}, {8, 0}, {9, 1}};
  return fromControlPoints<2>(3, pts, {0.0, 0.5, 2.0, 6.0}, false);
}

TEST(Spline, LocateFindsSegmentAndLocalParameter) {
  const auto s = unevenCubicSpline();
  auto p = locate(s, 1.25);
  EXPECT_EQ(p.segment, 1);
  EXPECT_DOUBLE_EQ(p.u, 0.5);
  p = locate(s, 0.5);  // A joint belongs to the segment starting there.
  EXPECT_EQ(p.segment, 1);
  EXPECT_EQ(p.u, 0.0);
  p = locate(s, 6.0);  // t_n belongs to the last segment.
  EXPECT_EQ(p.segment, 2);
  EXPECT_EQ(p.u, 1.0);
  p = locate(s, -3.0);  // Open: clamped.
  EXPECT_EQ(p.segment, 0);
  EXPECT_EQ(p.u, 0.0);
  EXPECT_DOUBLE_EQ(globalParameter(s, SplineParam{2, 0.25}), 3.0);
}

TEST(Spline, ClosedSplineWrapsPeriodically) {
  auto s = unevenCubicSpline();
  s.closed = true;
  const auto p = locate(s, 6.0 + 1.25);
  EXPECT_EQ(p.segment, 1);
  EXPECT_NEAR(p.u, 0.5, 1e-15);
  const auto q = locate(s, -6.0 + 0.25);
  EXPECT_EQ(q.segment, 0);
  EXPECT_NEAR(q.u, 0.5, 1e-15);
}

TEST(Spline, DerivativesAreScaledByDeltaPowers) {
  const auto s = unevenCubicSpline();
  const double h = 1e-6;
  for (double t : {0.2, 0.9, 1.7, 3.3, 5.5}) {
    const auto p = locate(s, t);
    const double delta = s.delta(p.segment);
    for (int r = 1; r <= 3; ++r) {
      // x^(r)(t) = y^(r)(u) / Delta^r (MATH.md §2), checked against both the definition and a central
      // difference of x^(r-1) in global t.
      const Vec2 local = derivative(s.segments[p.segment], p.u, r);
      EXPECT_LT(glm::length(derivative(s, t, r) - local / std::pow(delta, r)), 1e-12 * (1 + glm::length(local)));
      const Vec2 fd = (derivative(s, t + h, r - 1) - derivative(s, t - h, r - 1)) / (2 * h);
      EXPECT_LT(glm::length(fd - derivative(s, t, r)), 1e-5 * (1 + glm::length(fd))) << "t " << t << " r " << r;
    }
  }
  EXPECT_EQ(evaluate(s, 6.0), Vec2(9, 1));
  EXPECT_EQ(evaluate(s, 0.5), Vec2(3, 0));
}

TEST(Spline, ThreeDimensional) {
  const std::vector<Vec3> pts = {{0, 0, 0}, {1, 0, 1}, {2, 1, 1}, {3, 1, 0}, {4, 1, -1}, {5, 0, 0}, {6, 0, 1}};
  const auto s = fromControlPoints<3>(3, pts, {0.0, 2.0, 3.0}, false);
  EXPECT_TRUE(validate(s).ok());
  // Velocity at the start of segment 1: 3 (b4 - b3) / Delta_1 = 3 (1, 0, -1) / 1.
  const Vec3 v = derivative(s, 2.0, 1);
  EXPECT_LT(glm::length(v - Vec3(3, 0, -3)), 1e-14);
  // At the end of segment 0 from the left: 3 (b3 - b2) / 2.
  const Vec3 vLeft = derivative(s, SplineParam{0, 1.0}, 1);
  EXPECT_LT(glm::length(vLeft - Vec3(1.5, 0, -1.5)), 1e-14);
}

TEST(Spline, ValidateRefusesBrokenSplines) {
  auto s = unevenCubicSpline();
  EXPECT_TRUE(validate(s).ok());
  auto bad = s;
  bad.knots[2] = bad.knots[1];
  auto st = validate(bad);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("knot 2"), std::string::npos) << st.error().message;
  bad = s;
  bad.knots.pop_back();
  EXPECT_FALSE(validate(bad).ok());
  bad = s;
  bad.segments[1].p[2].x = std::nan("");
  st = validate(bad);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("segment 1"), std::string::npos) << st.error().message;
}

}  // namespace
}  // namespace continuum::core
