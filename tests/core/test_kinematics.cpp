// Tests of core/kinematics: the particle's values at a parameter, de Casteljau, the hodograph and the joint
// constructions, against hand values (a parabola y = x² that cubics hold exactly, MATH.md §2's end
// curvature of a circle arc, joints built by hand or by splitting one cubic) and finite differences of the
// test's own de Casteljau evaluator.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "core/kinematics.hpp"

namespace continuum::core {
namespace {

/// The test's own cubic evaluator.
Vec2 casteljau(std::array<Vec2, 4> b, double u) {
  for (int level = 3; level > 0; --level)
    for (int i = 0; i < level; ++i) b[i] = (1.0 - u) * b[i] + u * b[i + 1];
  return b[0];
}

BezierSpline2 oneSegment(std::array<Vec2, 4> b, double t0, double t1) {
  BezierSpline2 s;
  s.segments.push_back(Bezier2{{b[0], b[1], b[2], b[3]}});
  s.knots = {t0, t1};
  return s;
}

void expectNear(Vec2 a, Vec2 b, double tol, const char* what) {
  EXPECT_NEAR(a.x, b.x, tol) << what;
  EXPECT_NEAR(a.y, b.y, tol) << what;
}

/// A curve of `handles` knots at these positions, handles and parameters.
Knot knot(std::int64_t id, Vec2 p, Vec2 in, Vec2 out, double t) {
  Knot k;
  k.id = id;
  k.p = p;
  k.in = in;
  k.out = out;
  k.t = t;
  return k;
}

// y = x² on t in [-1, 1]: the quadratic (-1, 1), (0, -1), (1, 1) raised to a cubic is exactly x(t) = (t, t²), so
// x′ = (1, 2t), x″ = (0, 2), κ = 2 / (1 + 4t²)^{3/2}, and at the vertex the centre is (0, 1/2), radius 1/2.
const std::array<Vec2, 4> kParabola{Vec2(-1, 1), Vec2(-1.0 / 3, -1.0 / 3), Vec2(1.0 / 3, -1.0 / 3), Vec2(1, 1)};

TEST(Kinematics, ParabolaHasItsClosedForms) {
  const BezierSpline2 s = oneSegment(kParabola, -1.0, 1.0);
  for (double t : {-0.8, -0.25, 0.0, 0.4, 0.9}) {
    const CursorKinematics c = cursorKinematics(s, t);
    EXPECT_FALSE(c.atJoint);
    const Kinematics& k = c.after;
    expectNear(k.position, Vec2(t, t * t), 1e-14, "position");
    expectNear(k.velocity, Vec2(1, 2 * t), 1e-14, "velocity");
    expectNear(k.acceleration, Vec2(0, 2), 1e-13, "acceleration");
    EXPECT_NEAR(k.speed, std::sqrt(1 + 4 * t * t), 1e-14);
    ASSERT_TRUE(k.curvature);
    EXPECT_NEAR(*k.curvature, 2.0 / std::pow(1 + 4 * t * t, 1.5), 1e-13);
    ASSERT_TRUE(k.radius && k.centre);
    EXPECT_NEAR(*k.radius, std::pow(1 + 4 * t * t, 1.5) / 2.0, 1e-13);
    // The centre of curvature of y = x² at x: (-4x³, 3x² + 1/2).
    expectNear(*k.centre, Vec2(-4 * t * t * t, 3 * t * t + 0.5), 1e-13, "centre");
    ASSERT_TRUE(c.speedRatio);
    EXPECT_EQ(*c.speedRatio, 1.0);
  }
  const Kinematics vertex = cursorKinematics(s, 0.0).after;
  EXPECT_NEAR(*vertex.radius, 0.5, 1e-15);
}

// The cubic quarter circle of radius 1 over t in [0, π/2], with handles k = 4(√2 − 1)/3 long. At u = 0 the
// velocity is 3(b₁ − b₀)/Δ and MATH.md §2 gives κ = (4/3) area(b₀, b₁, b₂)/k³ = (2/3)(1 − k)/k²; the midpoint
// lies on the circle with the velocity perpendicular to the radius.
TEST(Kinematics, CircleArcEndsAndMidpoint) {
  const double k = 4.0 * (std::sqrt(2.0) - 1.0) / 3.0, delta = std::numbers::pi / 2;
  const BezierSpline2 s = oneSegment({Vec2(1, 0), Vec2(1, k), Vec2(k, 1), Vec2(0, 1)}, 0.0, delta);
  const Kinematics start = cursorKinematics(s, 0.0).after;
  expectNear(start.velocity, Vec2(0, 3 * k / delta), 1e-15, "velocity at 0");
  const double kappa = 2.0 / 3.0 * (1 - k) / (k * k);
  EXPECT_NEAR(*start.curvature, kappa, 1e-14);
  expectNear(*start.centre, Vec2(1 - 1 / kappa, 0), 1e-14, "centre at 0");
  std::cout << "[kinematics] quarter circle: kappa at the end " << *start.curvature << " (closed form " << kappa
            << ")\n";

  const Kinematics mid = cursorKinematics(s, delta / 2).after;
  EXPECT_NEAR(glm::length(mid.position), 1.0, 1e-15);
  EXPECT_NEAR(glm::dot(mid.position, mid.velocity), 0.0, 1e-14);
  // The approximation bends within 1 % of the circle's curvature; turning left (counter-clockwise): positive.
  EXPECT_NEAR(*mid.curvature, 1.0, 0.01);
  EXPECT_NEAR(*mid.radius, 1.0, 0.01);
}

TEST(Kinematics, StraightSegmentHasNoCircleAndAStillPointHasNoCurvature) {
  const BezierSpline2 line = oneSegment({Vec2(0, 0), Vec2(1, 0), Vec2(2, 0), Vec2(3, 0)}, 0.0, 1.0);
  const Kinematics k = cursorKinematics(line, 0.5).after;
  ASSERT_TRUE(k.curvature);
  EXPECT_EQ(*k.curvature, 0.0);
  EXPECT_FALSE(k.centre);
  EXPECT_FALSE(k.radius);
  // A retracted handle: x′(0) = 0, so no curvature, no circle and no speed ratio.
  const BezierSpline2 still = oneSegment({Vec2(0, 0), Vec2(0, 0), Vec2(1, 1), Vec2(2, 0)}, 0.0, 1.0);
  const CursorKinematics c = cursorKinematics(still, 0.0);
  EXPECT_EQ(c.after.speed, 0.0);
  EXPECT_FALSE(c.after.curvature);
  EXPECT_FALSE(c.after.centre);
  EXPECT_FALSE(c.speedRatio);
}

// Two segments meeting at k = (0, 0) with the tangent along x: b⁻₂ = (−a, 0), b⁺₁ = (b, 0), b⁻₁ and b⁺₂ at
// heights e₁, e₂. By hand: area(b⁻₁, b⁻₂, k) = a e₁/2, area(k, b⁺₁, b⁺₂) = b e₂/2, κ⁻ = (2/3) e₁/a²,
// κ⁺ = (2/3) e₂/b²: G² when e₂ = e₁ b²/a², and then the area ratio is a³/b³.
Curve handBuiltJoint(double a, double b, double e1, double e2, double delta0, double delta1) {
  Curve c;
  c.id = 1;
  c.knots.push_back(knot(2, Vec2(-a - 1, e1 + 0.5), Vec2(-a - 1, e1 + 0.5), Vec2(-a - 0.5, e1), 0.0));
  c.knots.push_back(knot(3, Vec2(0, 0), Vec2(-a, 0), Vec2(b, 0), delta0));
  c.knots.push_back(knot(4, Vec2(b + 1, e2 + 0.5), Vec2(b + 0.5, e2), Vec2(b + 1, e2 + 0.5), delta0 + delta1));
  return c;
}

TEST(Kinematics, G2TrianglesHaveTheRatioOfTheCubedHandles) {
  const double a = 1.0, b = 2.0, e1 = 0.3, e2 = e1 * b * b / (a * a);  // e2 = 1.2
  const Curve c = handBuiltJoint(a, b, e1, e2, 1.0, 1.0);
  const auto j = jointConstruction(c, 1);
  ASSERT_TRUE(j);
  EXPECT_NEAR(j->areaBefore, a * e1 / 2, 1e-15);
  EXPECT_NEAR(j->areaAfter, b * e2 / 2, 1e-15);
  ASSERT_TRUE(j->areaRatio && j->cubeRatio);
  EXPECT_NEAR(*j->areaRatio, 0.125, 1e-15);
  EXPECT_NEAR(*j->cubeRatio, 0.125, 1e-15);
  EXPECT_EQ(j->handleBefore, a);
  EXPECT_EQ(j->handleAfter, b);
  // G² means equal curvature on both sides, (2/3) e₁/a² = 0.2, with a velocity that jumps (G¹, not C¹: 3a vs
  // 3b over unit intervals, same direction).
  const CursorKinematics k = cursorKinematics(toSpline(c), 1.0);
  ASSERT_TRUE(k.atJoint);
  EXPECT_EQ(k.joint, 1);
  EXPECT_NEAR(*k.before.curvature, 0.2, 1e-14);
  EXPECT_NEAR(*k.after.curvature, 0.2, 1e-14);
  expectNear(k.before.velocity, Vec2(3 * a, 0), 1e-15, "velocity before");
  expectNear(k.after.velocity, Vec2(3 * b, 0), 1e-15, "velocity after");
  EXPECT_NEAR(*k.speedRatio, 2.0, 1e-15);

  // Not G²: e₂ halved halves the second area and κ⁺.
  const auto off = jointConstruction(handBuiltJoint(a, b, e1, e2 / 2, 1.0, 1.0), 1);
  EXPECT_NEAR(*off->areaRatio, 0.25, 1e-15);
  EXPECT_NEAR(*off->cubeRatio, 0.125, 1e-15);
}

TEST(Kinematics, C1JointWithUnequalIntervalsHasEqualOneSidedVelocities) {
  // Handles 1 and 2 long over intervals 1 and 2: a : b = Δ₀ : Δ₁, so x′⁻ = 3·1/1 = x′⁺ = 3·2/2 = (3, 0).
  const Curve c = handBuiltJoint(1.0, 2.0, 0.3, 0.4, 1.0, 2.0);
  const CursorKinematics k = cursorKinematics(toSpline(c), 1.0);
  ASSERT_TRUE(k.atJoint);
  expectNear(k.before.velocity, Vec2(3, 0), 1e-15, "velocity before");
  expectNear(k.after.velocity, Vec2(3, 0), 1e-15, "velocity after");
  EXPECT_NEAR(*k.speedRatio, 1.0, 1e-15);
  const auto j = jointConstruction(c, 1);
  EXPECT_NEAR(j->intervalRatio, 0.5, 1e-15);
  EXPECT_NEAR(*j->lengthRatio, 0.5, 1e-15);
  // Just off the joint the cursor is on one segment only.
  const CursorKinematics near = cursorKinematics(toSpline(c), 1.0 + 1e-9);
  EXPECT_FALSE(near.atJoint);
  EXPECT_EQ(near.after.segment, 1);
  // Within kJointRelative of the span (3) it is at the joint.
  EXPECT_TRUE(cursorKinematics(toSpline(c), 1.0 + 1e-12).atJoint);
}

/// One cubic split at u = s by the test's own de Casteljau: the pieces join C^∞ (so C²) over [0, s], [s, 1].
Curve splitCubic(const std::array<Vec2, 4>& b, double s) {
  const Vec2 b01 = (1 - s) * b[0] + s * b[1], b12 = (1 - s) * b[1] + s * b[2], b23 = (1 - s) * b[2] + s * b[3];
  const Vec2 l2 = (1 - s) * b01 + s * b12, r1 = (1 - s) * b12 + s * b23;
  const Vec2 m = (1 - s) * l2 + s * r1;
  Curve c;
  c.id = 1;
  c.knots.push_back(knot(2, b[0], b[0], b01, 0.0));
  c.knots.push_back(knot(3, m, l2, r1, s));
  c.knots.push_back(knot(4, b[3], b23, b[3], 1.0));
  return c;
}

TEST(Kinematics, AFramePointsCoincideAtAC2JointAndNotAtAC1OnlyJoint) {
  const std::array<Vec2, 4> b{Vec2(0, 0), Vec2(1, 2), Vec2(3, 2.5), Vec2(4, 0)};
  const Curve c2 = splitCubic(b, 0.3);
  const auto j = jointConstruction(c2, 1);
  ASSERT_TRUE(j);
  // d⁻ and d⁺ are both b's middle point b₁₂ = (1 − s) b₁ + s b₂, the apex of the A-frame.
  const Vec2 apex = 0.7 * b[1] + 0.3 * b[2];
  std::cout << "[kinematics] C2 joint: |d- - d+| = " << j->dGap << " (bound 1e-12)\n";
  EXPECT_LE(j->dGap, 1e-12);
  expectNear(j->dBefore, apex, 1e-12, "d-");
  expectNear(j->dAfter, apex, 1e-12, "d+");
  EXPECT_NEAR(j->intervalRatio, 0.3 / 0.7, 1e-15);
  EXPECT_NEAR(*j->lengthRatio, 0.3 / 0.7, 1e-12);  // C¹: a : b = Δ₀ : Δ₁
  // The one-sided accelerations agree too.
  const CursorKinematics k = cursorKinematics(toSpline(c2), 0.3);
  ASSERT_TRUE(k.atJoint);
  expectNear(k.before.acceleration, k.after.acceleration, 1e-11, "acceleration");

  // Move b⁺₂ (knot 4's in handle) by v: still C¹, not C²; d⁺ moves by −(Δ₀/Δ₁) v, d⁻ stays.
  Curve c1 = c2;
  const Vec2 v(0.5, -0.25);
  c1.knots[2].in += v;
  const auto j1 = jointConstruction(c1, 1);
  expectNear(j1->dBefore, apex, 1e-12, "d- of the C1 joint");
  expectNear(j1->dAfter, apex - (0.3 / 0.7) * v, 1e-12, "d+ of the C1 joint");
  EXPECT_NEAR(j1->dGap, 0.3 / 0.7 * glm::length(v), 1e-12);
  const CursorKinematics k1 = cursorKinematics(toSpline(c1), 0.3);
  expectNear(k1.before.velocity, k1.after.velocity, 1e-12, "velocity of the C1 joint");
  EXPECT_GT(glm::length(k1.before.acceleration - k1.after.acceleration), 1.0);
}

TEST(Kinematics, ClosedCurveWrapsAndItsClosingJointHasBothSides) {
  Curve c;
  c.id = 1;
  c.closed = true;
  c.knots.push_back(knot(2, Vec2(0, 0), Vec2(-1, -1), Vec2(1, -1), 0.0));
  c.knots.push_back(knot(3, Vec2(2, 0), Vec2(2, -1), Vec2(2, 1), 1.0));
  c.knots.push_back(knot(4, Vec2(1, 2), Vec2(2, 2), Vec2(0, 2), 2.0));
  c.tClose = 4.0;  // The closing segment takes 2.
  const BezierSpline2 s = toSpline(c);
  for (double t : {0.0, 4.0, -4.0, 8.0}) {
    const CursorKinematics k = cursorKinematics(s, t);
    ASSERT_TRUE(k.atJoint) << t;
    EXPECT_EQ(k.joint, 0);
    EXPECT_EQ(k.t, 0.0);
    EXPECT_EQ(k.before.segment, 2);
    EXPECT_EQ(k.after.segment, 0);
    // x′⁻ = 3 (k₀ − in₀)/2, x′⁺ = 3 (out₀ − k₀)/1.
    expectNear(k.before.velocity, Vec2(1.5, 1.5), 1e-15, "closing velocity before");
    expectNear(k.after.velocity, Vec2(3, -3), 1e-15, "closing velocity after");
  }
  EXPECT_EQ(cursorKinematics(s, 5.5).t, 1.5);
  const auto j = jointConstruction(c, 0);
  ASSERT_TRUE(j);
  EXPECT_EQ(j->deltaBefore, 2.0);
  EXPECT_EQ(j->deltaAfter, 1.0);
  EXPECT_EQ(j->before1, Vec2(0, 2));  // knot 4's out
  EXPECT_EQ(j->after2, Vec2(2, -1));  // knot 3's in
  EXPECT_FALSE(jointConstruction(Curve{}, 0));
  Curve open = c;
  open.closed = false;
  EXPECT_FALSE(jointConstruction(open, 0));
  EXPECT_FALSE(jointConstruction(open, 2));
  EXPECT_TRUE(jointConstruction(open, 1));
}

TEST(Kinematics, OpenCurveClampsAtItsEnds) {
  const BezierSpline2 s = oneSegment(kParabola, -1.0, 1.0);
  const CursorKinematics lo = cursorKinematics(s, -3.0), hi = cursorKinematics(s, 7.0);
  EXPECT_FALSE(lo.atJoint);
  EXPECT_EQ(lo.t, -1.0);
  expectNear(lo.after.position, Vec2(-1, 1), 1e-15, "start");
  EXPECT_EQ(hi.t, 1.0);
  EXPECT_EQ(hi.after.u, 1.0);
  expectNear(hi.after.velocity, Vec2(1, 2), 1e-14, "velocity at the end");
}

TEST(Kinematics, DeCasteljauLevelsByHand) {
  const Bezier2 b{{Vec2(0, 0), Vec2(0, 1), Vec2(1, 1), Vec2(1, 0)}};
  const DeCasteljau d = deCasteljau(b, 0.5);
  ASSERT_EQ(d.levels.size(), 4u);
  EXPECT_EQ(d.levels[0], b.p);
  EXPECT_EQ(d.levels[1], (std::vector<Vec2>{Vec2(0, 0.5), Vec2(0.5, 1), Vec2(1, 0.5)}));
  EXPECT_EQ(d.levels[2], (std::vector<Vec2>{Vec2(0.25, 0.75), Vec2(0.75, 0.75)}));
  EXPECT_EQ(d.point(), Vec2(0.5, 0.75));
  const DeCasteljau q = deCasteljau(Bezier2{{Vec2(0, 0), Vec2(2, 4), Vec2(4, 0)}}, 0.25);
  ASSERT_EQ(q.levels.size(), 3u);
  EXPECT_EQ(q.point(), Vec2(1.0, 1.5));  // (2u·... ) x = 4u, y = 8u(1 − u) at u = 1/4
}

// The hodograph's control polygon, evaluated as a quadratic by the test, against central differences of the
// test's own cubic evaluator in the global parameter.
TEST(Kinematics, HodographAgainstFiniteDifferences) {
  const std::array<Vec2, 4> b{Vec2(0.2, -0.4), Vec2(1.1, 2.3), Vec2(2.9, -1.7), Vec2(4.2, 0.6)};
  const double t0 = 3.0, t1 = 3.7, delta = t1 - t0;
  const BezierSpline2 s = oneSegment(b, t0, t1);
  const std::vector<Vec2> h = hodographPolygon(s, 0);
  ASSERT_EQ(h.size(), 3u);
  expectNear(h[0], 3.0 * (b[1] - b[0]) / delta, 1e-14, "h0");
  double worst = 0.0;
  for (double u : {0.0, 0.1, 0.35, 0.5, 0.8, 1.0}) {
    const Vec2 quadratic = (1 - u) * (1 - u) * h[0] + 2 * u * (1 - u) * h[1] + u * u * h[2];
    const double e = 1e-6;  // in u; the difference quotient's error is O(e²) times the third derivative
    const Vec2 fd = (casteljau(b, u + e) - casteljau(b, u - e)) / (2 * e * delta);
    worst = std::max(worst, glm::length(quadratic - fd));
    expectNear(quadratic, fd, 1e-7, "hodograph");
    expectNear(cursorKinematics(s, t0 + u * delta).after.velocity, quadratic, 1e-12, "velocity");
  }
  std::cout << "[kinematics] hodograph vs central differences: worst " << worst << " (bound 1e-7)\n";
}

}  // namespace
}  // namespace continuum::core
