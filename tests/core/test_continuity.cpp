// Joint classification by the pair (C, G) (MATH.md §1-3, FORMAT.md `check`). Every expectation here is
// derived by hand, in the comments, from the derivative definitions of MATH.md §1 and the control-point
// rules of §2-3 — never by running the code under test: joints at degrees 2, 3 and 5, open (joint 1) and
// closed (closing joint 0), 2D and 3D, equal and unequal knot intervals; retracted handles; gaps; the
// measured numbers (position gap, tangent angle, speed ratio, curvature jump against §2's end-curvature
// formula); the tolerance; and a seeded property test on C² cubics built from de Boor polygons (§3 A-frame).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/continuity.hpp"

namespace continuum::core {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = kDefaultJointTolerance;
// Measured numbers against their hand-derived values: coordinates are O(10) and pass through a handful of
// roundings, so the errors are ~1e-14; 1e-12 leaves margin and is far below every difference tested.
constexpr double kNum = 1e-12;
// Sentinels for an expected optional number: kNull expects std::nullopt, kAny checks nothing.
constexpr double kNull = std::numeric_limits<double>::quiet_NaN();
constexpr double kAny = std::numeric_limits<double>::infinity();

struct Expect {
  int C = 0;
  int G = 0;
  double gap = 0.0;             // position_gap
  double angle = kAny;          // tangent_angle
  double speedRatio = kAny;     // speed_ratio
  double curvatureJump = kAny;  // curvature_jump
};

void expectNumber(const std::optional<double>& got, double want, const char* what, const std::string& where) {
  if (std::isinf(want)) return;
  if (std::isnan(want)) {
    EXPECT_FALSE(got.has_value()) << where << ": " << what << " should be null, is " << got.value_or(0.0);
    return;
  }
  ASSERT_TRUE(got.has_value()) << where << ": " << what << " should be " << want << ", is null";
  EXPECT_NEAR(*got, want, kNum * (1.0 + std::abs(want))) << where << ": " << what;
}

void expectJoint(const JointReport& r, const Expect& e, const std::string& where) {
  EXPECT_EQ(r.C, e.C) << where;
  EXPECT_EQ(r.G, e.G) << where;
  EXPECT_NEAR(r.positionGap, e.gap, kNum * (1.0 + e.gap)) << where;
  expectNumber(r.tangentAngle, e.angle, "tangent angle", where);
  expectNumber(r.speedRatio, e.speedRatio, "speed ratio", where);
  expectNumber(r.curvatureJump, e.curvatureJump, "curvature jump", where);
}

template <int D>
Vec<D> vecOf(double x, double y, double z = 0.0) {
  Vec<D> v{0.0};
  v[0] = x;
  v[1] = y;
  if constexpr (D == 3) v[2] = z;
  return v;
}

template <int D>
Bezier<D> bez(std::initializer_list<Vec<D>> pts) {
  return Bezier<D>{std::vector<Vec<D>>(pts)};
}

/// A straight degree-d piece from a to b (equally spaced control points).
template <int D>
Bezier<D> straight(int d, const Vec<D>& a, const Vec<D>& b) {
  Bezier<D> s;
  for (int j = 0; j <= d; ++j) s.p.push_back(a + (static_cast<double>(j) / d) * (b - a));
  return s;
}

/// Classifies the joint left|right three ways and checks each against `e`:
///  - classifyJoint directly;
///  - open: the spline [left, right] on knots {0, dl, dl + dr} (joint index 1), built from shared control
///    points by fromControlPoints when the pieces meet and have one degree, else from segments;
///  - closed: [right, connector, left] on {0, dr, dr + 1, dr + 1 + dl}, so the joint is the closing joint 0
///    (the connector is a straight piece from right's end to left's start; its joints are not checked).
template <int D>
void checkJoint(const Bezier<D>& left, double dl, const Bezier<D>& right, double dr, const Expect& e,
                const std::string& where, double tol = kTol) {
  expectJoint(classifyJoint(left, dl, right, dr, tol), e, where + " [classifyJoint]");

  BezierSpline<D> open{{left, right}, {0.0, dl, dl + dr}, false};
  if (left.degree() == right.degree() && left.p.back() == right.p.front()) {
    std::vector<Vec<D>> pts = left.p;
    pts.insert(pts.end(), right.p.begin() + 1, right.p.end());
    open = fromControlPoints<D>(left.degree(), pts, {0.0, dl, dl + dr}, false);
  }
  const auto openJoints = classifyJoints(open, tol);
  ASSERT_EQ(openJoints.size(), 1u) << where;
  EXPECT_EQ(openJoints[0].index, 1) << where;
  expectJoint(openJoints[0], e, where + " [open, joint 1]");

  const BezierSpline<D> closed{{right, straight(right.degree(), right.p.back(), left.p.front()), left},
                               {0.0, dr, dr + 1.0, dr + 1.0 + dl},
                               true};
  const auto closedJoints = classifyJoints(closed, tol);
  ASSERT_EQ(closedJoints.size(), 3u) << where;
  EXPECT_EQ(closedJoints[0].index, 0) << where;
  EXPECT_EQ(closedJoints[1].index, 1) << where;
  EXPECT_EQ(closedJoints[2].index, 2) << where;
  expectJoint(closedJoints[0], e, where + " [closed, joint 0]");
}

// ---------------------------------------------------------------------------------------------------------
// Joints built from one-sided derivatives, at every degree, in 2D and 3D.

/// An orthonormal frame that places plane coordinates in D dimensions. Rigid motions change none of the
/// quantities tested (lengths, angles, curvature magnitudes), so the hand derivations in plane coordinates
/// hold in every frame; the frames are tilted so no coordinate is special.
template <int D>
struct Frame {
  Vec<D> origin, e1, e2;
  Vec<D> vec(const Vec2& v) const { return v.x * e1 + v.y * e2; }
  Vec<D> point(const Vec2& p) const { return origin + vec(p); }
};

Frame<2> frame2() {
  const double c = std::cos(0.7), s = std::sin(0.7);
  return {{1.5, -2.0}, {c, s}, {-s, c}};
}

Frame<3> frame3() {
  // (1,2,2)/3 and (2,1,-2)/3 are orthonormal.
  return {{1.0, -2.0, 0.5}, {1.0 / 3, 2.0 / 3, 2.0 / 3}, {2.0 / 3, 1.0 / 3, -2.0 / 3}};
}

/// Degree-d pieces meeting at knot k with one-sided velocities v and accelerations a in global t, by MATH.md
/// §2 inverted (x'(1) = d(b_d - b_{d-1})/Δ⁻, x''(1) = d(d-1)(b_d - 2b_{d-1} + b_{d-2})/Δ⁻², likewise at 0):
///   left:  b_d = k, b_{d-1} = k - (Δ⁻/d) v⁻, b_{d-2} = 2 b_{d-1} - b_d + Δ⁻²/(d(d-1)) a⁻;
///   right: b_0 = k, b_1 = k + (Δ⁺/d) v⁺,     b_2 = 2 b_1 - b_0 + Δ⁺²/(d(d-1)) a⁺.
/// For d >= 4 the remaining points continue the polygon by fixed steps; they do not reach the joint.
template <int D>
std::pair<Bezier<D>, Bezier<D>> piecesFromDerivatives(int d, double dl, double dr, const Frame<D>& f, Vec2 vl, Vec2 al,
                                                      Vec2 vr, Vec2 ar) {
  const double dd = d * (d - 1.0);
  const Vec<D> k = f.point({0.0, 0.0});
  std::vector<Vec<D>> L(d + 1), R(d + 1);
  L[d] = k;
  L[d - 1] = k - (dl / d) * f.vec(vl);
  L[d - 2] = 2.0 * L[d - 1] - L[d] + (dl * dl / dd) * f.vec(al);
  for (int j = d - 3; j >= 0; --j) L[j] = L[j + 1] + f.vec({-0.7, 0.4});
  R[0] = k;
  R[1] = k + (dr / d) * f.vec(vr);
  R[2] = 2.0 * R[1] - R[0] + (dr * dr / dd) * f.vec(ar);
  for (int j = 3; j <= d; ++j) R[j] = R[j - 1] + f.vec({0.6, 0.5});
  return {Bezier<D>{L}, Bezier<D>{R}};
}

struct DerivativeCase {
  const char* name;
  Vec2 vl, al, vr, ar;  // plane coordinates
  Expect e;
};

// Derivations. Curvature vector K = a⊥/|v|² with a⊥ the part of a normal to v (MATH.md §7, FORMAT.md).
// Left side of the curved cases: v⁻ = (2,0), a⁻ = (1,3), so K⁻ = (0,3)/4 = (0, 3/4).
// Straight cases: a⁻ = (1,0) ∥ v⁻, K⁻ = 0. speed_ratio = |v⁺|/|v⁻|. tangent angle from the directions of v.
const std::vector<DerivativeCase>& derivativeCases() {
  static const std::vector<DerivativeCase> cases = {
      // v⁺ ⟂ v⁻: no common tangent. K⁺ = (1,0)/4 (a⁺⊥ = (1,0) for v⁺ along y); |K⁺ - K⁻| = |(1/4, -3/4)|.
      {"corner", {2, 0}, {1, 3}, {0, 2}, {1, 3}, {0, 0, 0, kPi / 2, 1, std::sqrt(10.0) / 4}},
      // v⁺ = -v⁻: a cusp, tangents opposite (angle π) — not G¹ although K⁺ = (0,3)/4 = K⁻.
      {"cusp", {2, 0}, {1, 3}, {-2, 0}, {1, 3}, {0, 0, 0, kPi, 1, 0}},
      // v⁺ = 1.5 v⁻: same unit tangent, speed differs. K⁺ = (0,3)/9 = (0,1/3); jump 3/4 - 1/3 = 5/12.
      {"G1 not C1", {2, 0}, {1, 3}, {3, 0}, {1, 3}, {0, 1, 0, 0, 1.5, 5.0 / 12}},
      // v equal, a⁺ - a⁻ = (0,2) not ∥ v: C¹; K⁺ = (0,5/4), jump 1/2.
      {"C1 not C2", {2, 0}, {1, 3}, {2, 0}, {1, 5}, {1, 1, 0, 0, 1, 0.5}},
      // v equal, K⁺ = (0,-3/4) = -K⁻ (an inflection at the joint): jump 3/2.
      {"C1 inflection", {2, 0}, {1, 3}, {2, 0}, {1, -3}, {1, 1, 0, 0, 1, 1.5}},
      // v equal, a⁺ - a⁻ = (3,0) ∥ v: not C², but K⁺ = (0,3)/4 = K⁻, so G² (MATH.md §1's G² test).
      {"C1 G2 not C2", {2, 0}, {1, 3}, {2, 0}, {4, 3}, {1, 2, 0, 0, 1, 0}},
      // v⁺ = 2 v⁻, a⁺⊥ = 4 a⁻⊥ = (0,12): K⁺ = (0,12)/16 = K⁻. G² without C¹ (MATH.md §1).
      {"G2 not C1", {2, 0}, {1, 3}, {4, 0}, {-1, 12}, {0, 2, 0, 0, 2, 0}},
      // Everything equal.
      {"C2", {2, 0}, {1, 3}, {2, 0}, {1, 3}, {2, 2, 0, 0, 1, 0}},
      // Zero curvature on both sides (a ∥ v), accelerations differ along the tangent: C¹ and G², not C².
      {"flat C1 G2", {2, 0}, {1, 0}, {2, 0}, {-3, 0}, {1, 2, 0, 0, 1, 0}},
      // Zero curvature both sides, speed 5 against 2: G² (K⁺ = K⁻ = 0), not C¹.
      {"flat G2 not C1", {2, 0}, {1, 0}, {5, 0}, {0, 0}, {0, 2, 0, 0, 2.5, 0}},
      // Zero curvature, all derivatives equal.
      {"flat C2", {2, 0}, {1, 0}, {2, 0}, {1, 0}, {2, 2, 0, 0, 1, 0}},
  };
  return cases;
}

template <int D>
void runDerivativeCases(const Frame<D>& f) {
  // Knot intervals: equal, 1:3 and 2.5:0.4. The derivatives are given in global t, so the expectations do
  // not depend on them — but the control points do (handle lengths Δ/d · v, MATH.md §2).
  const double deltas[][2] = {{1.0, 1.0}, {1.0, 3.0}, {2.5, 0.4}};
  for (int d : {2, 3, 5}) {
    for (const auto& dt : deltas) {
      for (const auto& c : derivativeCases()) {
        std::ostringstream where;
        where << D << "D degree " << d << " Δ=(" << dt[0] << "," << dt[1] << ") " << c.name;
        const auto [L, R] = piecesFromDerivatives<D>(d, dt[0], dt[1], f, c.vl, c.al, c.vr, c.ar);
        // The construction itself (not the code under test): one-sided derivatives as asked.
        ASSERT_LT(glm::length(derivative(L, 1.0, 1) / dt[0] - f.vec(c.vl)), 1e-12) << where.str();
        ASSERT_LT(glm::length(derivative(L, 1.0, 2) / (dt[0] * dt[0]) - f.vec(c.al)), 1e-11) << where.str();
        ASSERT_LT(glm::length(derivative(R, 0.0, 1) / dt[1] - f.vec(c.vr)), 1e-12) << where.str();
        ASSERT_LT(glm::length(derivative(R, 0.0, 2) / (dt[1] * dt[1]) - f.vec(c.ar)), 1e-11) << where.str();
        checkJoint(L, dt[0], R, dt[1], c.e, where.str());

        // The same right piece moved off the knot by (3e-3, 4e-3): a gap of 5e-3, C = G = -1.
        Bezier<D> moved = R;
        for (auto& p : moved.p) p += f.vec({3e-3, 4e-3});
        checkJoint(L, dt[0], moved, dt[1], Expect{-1, -1, 5e-3}, where.str() + " + gap");
      }
    }
  }
}

TEST(ContinuityDerivatives, EveryClassAtDegrees2To5In2D) {
  runDerivativeCases(frame2());
}

TEST(ContinuityDerivatives, EveryClassAtDegrees2To5In3D) {
  runDerivativeCases(frame3());
}

// ---------------------------------------------------------------------------------------------------------
// Cubic joints written out as control points (the §3 rules).

TEST(ContinuityCubic, RightAngleCorner) {
  // Straight in along +x, straight out along +y, unit knot intervals: v⁻ = 3(1,0), v⁺ = 3(0,1): speed ratio
  // 1, tangent angle π/2; both sides straight, so K⁺ = K⁻ = 0 and the jump is 0 — still G⁰ only.
  const auto L = bez<2>({{-3, 0}, {-2, 0}, {-1, 0}, {0, 0}});
  const auto R = bez<2>({{0, 0}, {0, 1}, {0, 2}, {0, 3}});
  checkJoint(L, 1.0, R, 1.0, Expect{0, 0, 0, kPi / 2, 1, 0}, "90° corner");
  // Handles on the same side (R turns back along -x): a cusp, angle π.
  const auto back = bez<2>({{0, 0}, {-1, 0}, {-2, 1}, {-3, 1}});
  checkJoint(L, 1.0, back, 1.0, Expect{0, 0, 0, kPi, 1, kAny}, "cusp");
}

// Left piece of the next tests, on Δ⁻ = 1: handle b⁻₂ - k = (-1,0) (h = 1), b⁻₁ = (-2,1) at distance e = 1
// above the tangent line y = 0, so κ⁻ = (2/3) e/h² = 2/3 (MATH.md §2), K⁻ = (0, 2/3) (b⁻₁ above: turning
// towards +y). Derivatives: v⁻ = 3(1,0), a⁻ = 6(b₃ - 2b₂ + b₁) = 6(0,1) = (0,6), K⁻ = (0,6)/9 ✓.
Bezier2 leftCubic() {
  return bez<2>({{-3, 1}, {-2, 1}, {-1, 0}, {0, 0}});
}

TEST(ContinuityCubic, MirroredHandlesAreOnlyG1WhenKnotIntervalsDiffer) {
  // Δ = (1, 3), handles mirrored (both length 1): collinear with k between → G¹; C¹ needs 1:3 (MATH.md §3).
  // v⁺ = 3(1,0)/3 = (1,0): speed ratio = (length ratio 1) × (Δ⁻/Δ⁺ = 1/3) = 1/3.
  // b⁺₂ = (2,2): e = 2, h = 1 → κ⁺ = 4/3, K⁺ = (0, 4/3): jump 2/3.
  const auto R = bez<2>({{0, 0}, {1, 0}, {2, 2}, {3, 2}});
  checkJoint(leftCubic(), 1.0, R, 3.0, Expect{0, 1, 0, 0, 1.0 / 3, 2.0 / 3}, "mirrored, Δ=(1,3)");
  // With b⁺₂ = (2,1), κ⁺ = 2/3 = κ⁻ (curvature is independent of Δ): G² although not C¹.
  const auto R2 = bez<2>({{0, 0}, {1, 0}, {2, 1}, {3, 1}});
  checkJoint(leftCubic(), 1.0, R2, 3.0, Expect{0, 2, 0, 0, 1.0 / 3, 0}, "mirrored, equal curvature, Δ=(1,3)");
  // The same mirrored handles on equal intervals are C¹: v⁺ = 3(1,0) = v⁻. a⁺ = 6(0,2) ≠ a⁻: not C².
  checkJoint(leftCubic(), 1.0, R, 1.0, Expect{1, 1, 0, 0, 1, 2.0 / 3}, "mirrored, Δ=(1,1)");
}

TEST(ContinuityCubic, HandleRatioOneToThreeIsC1) {
  // Δ = (1, 3), right handle (3,0): length ratio 1:3 = Δ⁻:Δ⁺, so v⁺ = 3(3,0)/3 = (3,0) = v⁻: C¹, speed 1.
  // b⁺₂ = (6,1): a⁺ = 6((6,1) - 2(3,0) + 0)/9 = (0, 2/3) ≠ (0,6): not C². κ⁺ = (2/3)·1/3² = 2/27 (e = 1,
  // h = 3), K⁺ = (0, 2/27) (= a⁺/|v⁺|² = (0,2/3)/9 ✓): jump 2/3 - 2/27 = 16/27.
  checkJoint(leftCubic(), 1.0, bez<2>({{0, 0}, {3, 0}, {6, 1}, {9, 1}}), 3.0, Expect{1, 1, 0, 0, 1, 16.0 / 27},
             "C1 not C2, Δ=(1,3)");
  // b⁺₂ = (9,9): a⁺ = 6(3,9)/9 = (2,6), a⁺ - a⁻ = (2,0) ∥ v: not C², but κ⁺ = (2/3)·9/9 = 2/3 = κ⁻: G².
  checkJoint(leftCubic(), 1.0, bez<2>({{0, 0}, {3, 0}, {9, 9}, {12, 9}}), 3.0, Expect{1, 2, 0, 0, 1, 0},
             "C1 G2 not C2, Δ=(1,3)");
  // b⁺₂ = (6,9): a⁺ = 6(0,9)/9 = (0,6) = a⁻: C². A-frame (MATH.md §3): d⁻ = b⁻₂ + 3(b⁻₂ - b⁻₁) =
  // (-1,0) + 3(1,-1) = (2,-3); d⁺ = b⁺₁ - (1/3)(b⁺₂ - b⁺₁) = (3,0) - (1,3) = (2,-3) ✓.
  const auto R = bez<2>({{0, 0}, {3, 0}, {6, 9}, {9, 9}});
  const Vec2 dMinus = leftCubic().p[2] + 3.0 * (leftCubic().p[2] - leftCubic().p[1]);
  const Vec2 dPlus = R.p[1] - (1.0 / 3.0) * (R.p[2] - R.p[1]);
  ASSERT_EQ(dMinus, Vec2(2, -3));
  ASSERT_EQ(dPlus, Vec2(2, -3));
  checkJoint(leftCubic(), 1.0, R, 3.0, Expect{2, 2, 0, 0, 1, 0}, "C2, Δ=(1,3)");
  // Mirrored handle lengths (1:1) with the C² far point are not even C¹ on Δ = (1,3): v⁺ = (1,0).
  checkJoint(leftCubic(), 1.0, bez<2>({{0, 0}, {1, 0}, {6, 9}, {9, 9}}), 3.0, Expect{0, 1, 0, 0, 1.0 / 3, kAny},
             "mirrored, Δ=(1,3)");
}

TEST(ContinuityCubic, SignedAreaRuleGivesG2WithoutC1) {
  // MATH.md §3, G² (cubic): a = |k - b⁻₂| = 1, b = |b⁺₁ - k| = 2; area(b⁻₁,b⁻₂,k) = ½ cross((1,-1),(2,-1))
  // = ½; area(k,b⁺₁,b⁺₂) = ½ cross((2,0),(3,4)) = 4; ratio 1/8 = a³/b³, same sign (b⁻₁, b⁺₂ both above
  // the tangent line): G². Check: κ⁺ = (2/3)·4/2² = 2/3 = κ⁻. v⁺ = 3(2,0) = 2 v⁻: not C¹, speed ratio 2.
  const auto R = bez<2>({{0, 0}, {2, 0}, {3, 4}, {4, 4}});
  checkJoint(leftCubic(), 1.0, R, 1.0, Expect{0, 2, 0, 0, 2, 0}, "area rule, same side");
  // b⁺₂ below the tangent line: the areas have opposite signs, K⁺ = (0,-2/3) = -K⁻: jump 4/3, only G¹.
  const auto below = bez<2>({{0, 0}, {2, 0}, {3, -4}, {4, -4}});
  checkJoint(leftCubic(), 1.0, below, 1.0, Expect{0, 1, 0, 0, 2, 4.0 / 3}, "area rule, opposite sides");
  // Area ratio off by a factor 2 (b⁺₂ at height 2): κ⁺ = 1/3, jump 1/3, G¹.
  const auto half = bez<2>({{0, 0}, {2, 0}, {3, 2}, {4, 2}});
  checkJoint(leftCubic(), 1.0, half, 1.0, Expect{0, 1, 0, 0, 2, 1.0 / 3}, "area ratio wrong");
}

TEST(ContinuityCubic, OneSegmentSplines) {
  // Open, one segment: no joints. Closed, one segment: the closing joint 0 joins the end to the start.
  // v⁻ = 3((0,0) - (-1,1)) = (3,-3), v⁺ = 3(1,1): perpendicular, equal speed.
  BezierSpline2 s{{bez<2>({{0, 0}, {1, 1}, {-1, 1}, {0, 0}})}, {0.0, 1.0}, false};
  EXPECT_TRUE(classifyJoints(s).empty());
  s.closed = true;
  const auto joints = classifyJoints(s);
  ASSERT_EQ(joints.size(), 1u);
  EXPECT_EQ(joints[0].index, 0);
  expectJoint(joints[0], Expect{0, 0, 0, kPi / 2, 1, kAny}, "one closed segment");
}

// ---------------------------------------------------------------------------------------------------------
// Straight runs of collinear control points (along the diagonal (3,4), so no coordinate is exactly zero).

TEST(ContinuityStraight, EquallySpacedWithUniformKnotsIsC2) {
  const Vec2 dir{3, 4};
  for (int d : {2, 3, 5}) {
    // Points s·dir, s = 0 … 2d, knots 0, 1, 2: v = d·dir on both sides, x'' = 0 on both sides.
    std::vector<Vec2> pts;
    for (int s = 0; s <= 2 * d; ++s) pts.push_back(static_cast<double>(s) * dir);
    const auto spline = fromControlPoints<2>(d, pts, {0.0, 1.0, 2.0}, false);
    const auto joints = classifyJoints(spline);
    ASSERT_EQ(joints.size(), 1u);
    expectJoint(joints[0], Expect{2, 2, 0, 0, 1, 0}, "degree " + std::to_string(d));
  }
}

TEST(ContinuityStraight, UnevenKnotsNeedMatchingSpacing) {
  const Vec2 dir{3, 4};
  for (int d : {2, 3, 5}) {
    const std::string where = "degree " + std::to_string(d);
    // Left: s = 0 … d on Δ⁻ = 1, v⁻ = d·dir, x''⁻ = 0.
    Bezier2 L;
    for (int s = 0; s <= d; ++s) L.p.push_back(static_cast<double>(s) * dir);
    const Vec2 k = L.p.back();
    // Right on Δ⁺ = 2 with spacing 2: v⁺ = d·2·dir/2 = v⁻, x''⁺ = 0: C² although the knots are uneven.
    Bezier2 R;
    for (int s = 0; s <= d; ++s) R.p.push_back(k + 2.0 * s * dir);
    checkJoint(L, 1.0, R, 2.0, Expect{2, 2, 0, 0, 1, 0}, where + ", spacing 2 on Δ=2");
    // Same first handle, second point pulled back by one step: v⁺ = v⁻ but x''⁺ = d(d-1)(-dir)/4 ≠ 0: C¹
    // only — and G², since both sides are straight (K = 0).
    Bezier2 R1 = R;
    R1.p[2] -= dir;
    checkJoint(L, 1.0, R1, 2.0, Expect{1, 2, 0, 0, 1, 0}, where + ", uneven spacing on Δ=2");
    // Spacing 1 on Δ⁺ = 2: v⁺ = v⁻/2: not C¹, G² (straight), speed ratio 1/2.
    Bezier2 R2;
    for (int s = 0; s <= d; ++s) R2.p.push_back(k + static_cast<double>(s) * dir);
    checkJoint(L, 1.0, R2, 2.0, Expect{0, 2, 0, 0, 0.5, 0}, where + ", spacing 1 on Δ=2");
  }
}

// ---------------------------------------------------------------------------------------------------------
// Retracted handles (MATH.md §2, FORMAT.md): at most G¹, curvature jump null, tangent from the next control
// point that does not coincide with the knot, speed ratio null when the left side is retracted.

TEST(ContinuityRetracted, LeftHandleOnTheKnot) {
  // b⁻₂ = b⁻₃: the left tangent comes from b⁻₁ = (-1,0): direction (1,0) = the right tangent. v⁻ = 0 and
  // v⁺ = 3(1,0)/2 on Δ⁺ = 2: not C¹; G¹. Speed ratio |v⁺|/0 undefined: null.
  const auto L = bez<2>({{-2, -1}, {-1, 0}, {0, 0}, {0, 0}});
  const auto R = bez<2>({{0, 0}, {1, 0}, {2, 1}, {3, 1}});
  checkJoint(L, 1.0, R, 2.0, Expect{0, 1, 0, 0, kNull, kNull}, "left retracted");
  EXPECT_TRUE(classifyJoint(L, 1.0, R, 2.0).retracted);
  // Rotating R's handle direction away: tangent angle = angle((1,0), (1,1)) = π/4, G⁰.
  const auto R45 = bez<2>({{0, 0}, {1, 1}, {2, 1}, {3, 1}});
  checkJoint(L, 1.0, R45, 2.0, Expect{0, 0, 0, kPi / 4, kNull, kNull}, "left retracted, 45°");
}

TEST(ContinuityRetracted, RightHandleOnTheKnot) {
  // b⁺₁ = b⁺₀: tangent from b⁺₂ = (1,0). v⁻ = 3(1,0)/2, v⁺ = 0: speed ratio 0 (defined), curvature null.
  const auto L = bez<2>({{-3, 1}, {-2, 0}, {-1, 0}, {0, 0}});
  const auto R = bez<2>({{0, 0}, {0, 0}, {1, 0}, {2, 1}});
  checkJoint(L, 2.0, R, 1.0, Expect{0, 1, 0, 0, 0, kNull}, "right retracted");
}

TEST(ContinuityRetracted, BothHandlesOnTheKnot) {
  // v⁻ = v⁺ = 0: C¹ by definition (MATH.md §1). a⁻ = 6(b₃ - 2b₂ + b₁) = (-6,0), a⁺ = 6(b₂ - 2b₁ + b₀) =
  // (6,0): not C². Tangents (1,0) from b⁻₁ and b⁺₂: G¹, but no more (FORMAT.md: at most G¹).
  const auto L = bez<2>({{-2, 0}, {-1, 0}, {0, 0}, {0, 0}});
  const auto R = bez<2>({{0, 0}, {0, 0}, {1, 0}, {2, 0}});
  checkJoint(L, 1.0, R, 1.0, Expect{1, 1, 0, 0, kNull, kNull}, "both retracted, collinear");
  // "C¹ with zero speed does not imply G¹" (MATH.md §1): the right side leaves along +y.
  const auto up = bez<2>({{0, 0}, {0, 0}, {0, 1}, {0, 2}});
  checkJoint(L, 1.0, up, 1.0, Expect{1, 0, 0, kPi / 2, kNull, kNull}, "both retracted, perpendicular");
}

TEST(ContinuityRetracted, TangentFromTheNextDistinctPointAtDegrees2And5) {
  // Quadratic with b⁻₁ = b⁻₂: the tangent comes from b⁻₀ = (-2,1): direction (2,-1)/√5.
  const auto q = bez<2>({{-2, 1}, {0, 0}, {0, 0}});
  checkJoint(q, 1.0, bez<2>({{0, 0}, {2, -1}, {3, 0}}), 1.0, Expect{0, 1, 0, 0, kNull, kNull}, "quadratic");
  // Quintic with b⁻₃ = b⁻₄ = b⁻₅: the tangent comes from b⁻₂ = (-2,1), direction (2,-1)/√5.
  const auto L = bez<2>({{-5, 4}, {-4, 3}, {-2, 1}, {0, 0}, {0, 0}, {0, 0}});
  const auto along = bez<2>({{0, 0}, {2, -1}, {4, -1}, {5, 0}, {6, 0}, {7, 1}});
  checkJoint(L, 1.0, along, 1.0, Expect{0, 1, 0, 0, kNull, kNull}, "quintic, tangent along (2,-1)");
  // Against a right tangent (1,0): the angle is atan(1/2) (not 0, as b⁻₄ or b⁻₃ would not give one at all).
  const auto flat = bez<2>({{0, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}});
  checkJoint(L, 1.0, flat, 1.0, Expect{0, 0, 0, std::atan(0.5), kNull, kNull}, "quintic, tangent along (1,0)");
}

TEST(ContinuityRetracted, CoincidenceThresholdIsRelativeToTheExtent) {
  // FORMAT.md: a handle within 1e-12·extent of the knot is retracted. L's control extent is |(3,1)| = √10.
  // For the short real handle below, L's inner points are k - 2h and k - h along x, so a⁻ = 6(k - 2(k - h) +
  // (k - 2h)) = 0 exactly and K⁻ = 0 (a tangential a⁻ would make K⁻ = a⊥/|v|² ill-conditioned at |v| ~ 1e-10). R: v⁺ =
  // (3,0), K⁺ = 6((2,1) - (2,0))/9 = (0,2/3). Either way not C¹ (|v⁻| ≈ 0 vs 3) and G¹.
  std::cout << "[ threshold ] kCoincidentRelative = " << kCoincidentRelative << "\n";
  const auto R = bez<2>({{0, 0}, {1, 0}, {2, 1}, {3, 1}});
  // Handle 1e-13 ≤ 1e-12·√10: retracted — speed ratio and curvature jump null; the tangent comes from b⁻₁ =
  // (-2,0) (with b⁻₁ also within the threshold it would come from b⁻₀ = (-3,1), at atan(1/3) to R's).
  const auto L13 = bez<2>({{-3, 1}, {-2, 0}, {-1e-13, 0}, {0, 0}});
  checkJoint(L13, 1.0, R, 1.0, Expect{0, 1, 0, 0, kNull, kNull}, "handle 1e-13");
  // Handle 1e-10: a real (short) handle: curvature jump |K⁺ - 0| = 2/3, speed ratio 3/(3e-10) = 1e10.
  const auto L10 = bez<2>({{-3, 1}, {-2e-10, 0}, {-1e-10, 0}, {0, 0}});
  Expect e{0, 1, 0, 0, kAny, 2.0 / 3};
  checkJoint(L10, 1.0, R, 1.0, e, "handle 1e-10");
  const auto r = classifyJoint(L10, 1.0, R, 1.0);
  ASSERT_TRUE(r.speedRatio.has_value());
  EXPECT_NEAR(*r.speedRatio, 1e10, 1e10 * 1e-6);
  EXPECT_FALSE(r.retracted);
}

// ---------------------------------------------------------------------------------------------------------
// Gaps.

TEST(ContinuityGap, ClosedControlPointsWhoseLastPointDiffers) {
  // Closed, 2 cubic segments, last point (3,4) ≠ first (0,0): joint 0 is a gap of 5 (FORMAT.md: reported,
  // not refused). Joint 1: b₂ = (2,1), k = (3,1), b₄ = (4,1): mirrored handles on equal Δ → C¹;
  // a⁻ = 6((3,1) - 2(2,1) + (1,0)) = (0,-6) = a⁺ = 6((5,0) - 2(4,1) + (3,1)): C².
  const std::vector<Vec2> pts = {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 1}, {5, 0}, {3, 4}};
  const auto joints = classifyJoints(fromControlPoints<2>(3, pts, {0.0, 1.0, 2.0}, true));
  ASSERT_EQ(joints.size(), 2u);
  EXPECT_EQ(joints[0].index, 0);
  expectJoint(joints[0], Expect{-1, -1, 5.0}, "closing gap");
  EXPECT_EQ(joints[1].index, 1);
  expectJoint(joints[1], Expect{2, 2, 0, 0, 1, 0}, "joint 1");
}

TEST(ContinuityGap, ThreeDimensionalGap) {
  // A straight 3D joint whose right piece is lifted by 1e-3 along z: a gap of 1e-3.
  const auto L = bez<3>({{-3, 0, 0}, {-2, 0, 0}, {-1, 0, 0}, {0, 0, 0}});
  const auto R = bez<3>({{0, 0, 1e-3}, {1, 0, 1e-3}, {2, 0, 1e-3}, {3, 0, 1e-3}});
  checkJoint(L, 1.0, R, 1.0, Expect{-1, -1, 1e-3}, "3D gap");
}

// ---------------------------------------------------------------------------------------------------------
// 3D joints.

TEST(Continuity3D, NonCoplanarEqualCurvatureIsOnlyG1) {
  // The area-rule joint of SignedAreaRuleGivesG2WithoutC1 with the right far point turned out of the plane:
  // b⁺₂ = (3,0,4). |areas| still in ratio a³/b³ (κ⁺ = (2/3)·4/4 = 2/3 = κ⁻), but K⁻ = (0,2/3,0) and
  // K⁺ = (0,0,2/3) (a⁺ = 6((3,0,4) - (4,0,0)) = (-6,0,24), a⁺⊥ = (0,0,24), /|v⁺|² = 36): the five points
  // are not coplanar, jump (2/3)√2, G¹ only. Speed ratio 2, not C¹.
  const auto L = bez<3>({{-3, 1, 0}, {-2, 1, 0}, {-1, 0, 0}, {0, 0, 0}});
  const auto R = bez<3>({{0, 0, 0}, {2, 0, 0}, {3, 0, 4}, {4, 0, 4}});
  checkJoint(L, 1.0, R, 1.0, Expect{0, 1, 0, 0, 2, 2.0 / 3 * std::sqrt(2.0)}, "non-coplanar");
  // In the plane (b⁺₂ = (3,4,0)): G².
  const auto Rp = bez<3>({{0, 0, 0}, {2, 0, 0}, {3, 4, 0}, {4, 4, 0}});
  checkJoint(L, 1.0, Rp, 1.0, Expect{0, 2, 0, 0, 2, 0}, "coplanar");
}

TEST(Continuity3D, TiltedPlaneAreaRuleIsG2) {
  // The 2D area-rule joint placed in the tilted plane of frame3(): G², speed ratio 2.
  const Frame<3> f = frame3();
  Bezier3 L, R;
  for (const Vec2& p : leftCubic().p) L.p.push_back(f.point(p));
  for (const Vec2& p : {Vec2{0, 0}, Vec2{2, 0}, Vec2{3, 4}, Vec2{4, 4}}) R.p.push_back(f.point(p));
  checkJoint(L, 1.0, R, 1.0, Expect{0, 2, 0, 0, 2, 0}, "tilted G2");
  // Moving b⁺₂ off the plane by 0.5 along the normal e1 × e2: the five points are no longer coplanar, G¹.
  R.p[2] += 0.5 * glm::cross(f.e1, f.e2);
  R.p[3] += 0.5 * glm::cross(f.e1, f.e2);
  EXPECT_EQ(classifyJoint(L, 1.0, R, 1.0).G, 1);
}

// ---------------------------------------------------------------------------------------------------------
// Curvature jump against MATH.md §2's end curvature κ = 2(d-1)/d · area(b_{d-2}, b_{d-1}, b_d)/|b_d - b_{d-1}|³.
// Each joint is C¹ with a straight right side (K⁺ = 0), so the jump is |κ⁻|.

TEST(ContinuityCurvature, JumpIsTheEndCurvatureFormula) {
  // Last three left points (-2,1), (-1,0), (0,0): area ½|cross((1,-1),(2,-1))| = ½, h = 1.
  // Quadratic: κ = 1 · ½ = 1/2 (check: v = 2(1,0), a = 2(0,1), K = (0,2)/4 ✓). Right (0,0),(1,0),(2,0).
  checkJoint(bez<2>({{-2, 1}, {-1, 0}, {0, 0}}), 1.0, bez<2>({{0, 0}, {1, 0}, {2, 0}}), 1.0, Expect{1, 1, 0, 0, 1, 0.5},
             "quadratic");
  // Cubic: κ = 4/3 · ½ = 2/3.
  checkJoint(bez<2>({{-3, 3}, {-2, 1}, {-1, 0}, {0, 0}}), 1.0, straight<2>(3, {0, 0}, {3, 0}), 1.0,
             Expect{1, 1, 0, 0, 1, 2.0 / 3}, "cubic");
  // Quintic: κ = 8/5 · ½ = 4/5 (check: v = 5(1,0), a = 20(0,1), K = (0,20)/25 ✓).
  checkJoint(bez<2>({{-5, 6}, {-4, 4}, {-3, 2}, {-2, 1}, {-1, 0}, {0, 0}}), 1.0, straight<2>(5, {0, 0}, {5, 0}), 1.0,
             Expect{1, 1, 0, 0, 1, 0.8}, "quintic");
  // Cubic with h = 2: points (-4,2), (-2,0), (0,0): area ½|cross((2,-2),(4,-2))| = 2, κ = 4/3 · 2/8 = 1/3
  // (= (2/3) e/h² = (2/3)·2/4 ✓). Right straight with handle 2 on equal Δ: C¹.
  checkJoint(bez<2>({{-6, 2}, {-4, 2}, {-2, 0}, {0, 0}}), 1.0, straight<2>(3, {0, 0}, {6, 0}), 1.0,
             Expect{1, 1, 0, 0, 1, 1.0 / 3}, "cubic, h = 2");
}

// ---------------------------------------------------------------------------------------------------------
// Tolerance (FORMAT.md): a relative perturbation of 1e-6 is caught at the default 1e-8, accepted at 1e-5.

TEST(ContinuityTolerance, RotationByOneMicroradian) {
  std::cout << "[ tolerance ] default " << kTol << ", loose 1e-5\n";
  for (int d : {2, 3, 5}) {
    const auto c = derivativeCases()[7];  // "C2"
    ASSERT_STREQ(c.name, "C2");
    const auto [L, R] = piecesFromDerivatives<2>(d, 1.0, 1.0, frame2(), c.vl, c.al, c.vr, c.ar);
    // Turn R about the knot by 1e-6 rad: the tangent angle is 1e-6, and v, x'', K turn by 1e-6 relative.
    // Default: angle 1e-6 > 1e-8 → not G¹; |Δv| = 1e-6|v| > 1e-8·max(|v|, S/h) → not C¹.
    // At 1e-5 every test passes with a factor ≥ 5 to spare: C², G².
    Bezier2 turned = R;
    const double a = 1e-6, ca = std::cos(a), sa = std::sin(a);
    const Vec2 k = R.p[0];
    for (auto& p : turned.p) {
      const Vec2 q = p - k;
      p = k + Vec2(ca * q.x - sa * q.y, sa * q.x + ca * q.y);
    }
    const std::string where = "degree " + std::to_string(d);
    checkJoint(L, 1.0, turned, 1.0, Expect{0, 0, 0, 1e-6, 1, kAny}, where + ", default tolerance");
    checkJoint(L, 1.0, turned, 1.0, Expect{2, 2, 0, 1e-6, 1, kAny}, where + ", --tol 1e-5", 1e-5);
  }
}

TEST(ContinuityTolerance, GapOfOneMillionthOfTheExtent) {
  // The C² joint of HandleRatioOneToThreeIsC1: extent of both polygons = |(9,9) - (-3,0)| = 15. Moving R by
  // 1.5e-5 (1e-6·S) along (0.6, 0.8): default → gap (1.5e-5 > 1e-8·15); at 1e-5 → C², G² (the derivatives
  // are unchanged by a translation).
  Bezier2 R = bez<2>({{0, 0}, {3, 0}, {6, 9}, {9, 9}});
  for (auto& p : R.p) p += Vec2(0.6, 0.8) * 1.5e-5;
  checkJoint(leftCubic(), 1.0, R, 3.0, Expect{-1, -1, 1.5e-5}, "default tolerance");
  checkJoint(leftCubic(), 1.0, R, 3.0, Expect{2, 2, 1.5e-5, 0, 1, kAny}, "--tol 1e-5", 1e-5);
}

// ---------------------------------------------------------------------------------------------------------
// Short handles that are not retracted. FORMAT.md's tests are separate: Cᵏ by the floored derivative test,
// G¹ by the tangent angle, G² by the curvature vectors. With tiny handles the C floors S/hᵏ accept velocity
// or acceleration differences that the G tests do not — the orders are independent (MATH.md §1), and the
// report must not claim G¹ at a π/2 tangent angle or G² beside a curvature jump of 66.7. (Forcing G ≥ C
// here must not come back as the fix: RandomC2CubicsWithVeryUnevenKnots needs C² ⇒ G² at rounding level.)

TEST(ContinuityShortHandles, CornerWithTinyHandlesIsC1ButNotG1) {
  // Handles of length 1e-10 (not retracted: L's extent ≈ 1.1, threshold 1.1e-12), at 90°. Δ = (1,1).
  // v⁻ = (3e-10, 0), v⁺ = (0, 3e-10): |Δv| = 4.2e-10 ≤ 1e-8·max(3e-10, 3e-10, S/h ≈ 2.06) → C¹ by FORMAT.md.
  // a⁻ ≈ (-3,3), a⁺ ≈ (3,3): not C². Tangent angle π/2 > T → not G¹: (C, G) = (1, 0).
  const auto L = bez<2>({{-1, 0}, {-0.5, 0.5}, {-1e-10, 0}, {0, 0}});
  const auto R = bez<2>({{0, 0}, {0, 1e-10}, {0.5, 0.5}, {1, 0}});
  checkJoint(L, 1.0, R, 1.0, Expect{1, 0, 0, kPi / 2, 1, kAny}, "tiny-handle corner");
}

TEST(ContinuityShortHandles, C2ByTheFloorWithACurvatureJumpIsNotG2) {
  // Straight left piece along x with handle 1e-5 (b⁻₁ = 2b⁻₂ - k, so a⁻ = 0, K⁻ = 0); right: b⁺₁ = (1e-5,0),
  // b⁺₂ = 2b⁺₁ - b⁺₀ + (0,1e-8): v⁺ = v⁻ = (3e-5,0) exactly, a⁺ = (0,6e-8). S = 20, h = 1:
  // |Δa| = 6e-8 ≤ 1e-8·max(0, 6e-8, 20) → C² by FORMAT.md. K⁺ = (0,6e-8)/9e-10 = (0, 200/3): the jump
  // 66.7 > 1e-8·max(0, 66.7, 1/20) → not G². (C, G) = (2, 1).
  const auto L = bez<2>({{-10, 0}, {-2e-5, 0}, {-1e-5, 0}, {0, 0}});
  const auto R = bez<2>({{0, 0}, {1e-5, 0}, {2e-5, 1e-8}, {10, 0}});
  checkJoint(L, 1.0, R, 1.0, Expect{2, 1, 0, 0, 1, 200.0 / 3}, "C2 by the floor");
}

// ---------------------------------------------------------------------------------------------------------
// Extreme knot intervals. The scale-free form of the C test divides by powers of sqrt(Delta+ / Delta-); with
// Delta- = 1e-300 and Delta+ = 1e15 that quotient overflowed, inf <= T inf passed, and `check` reported C = 2
// at a joint that reverses. Whatever the intervals, a joint that turns back is C = 0, a kinked one is not C^1,
// and the speed ratio is a finite number or none.

TEST(ContinuityExtremeIntervals, ZeroVelocitiesAreEqualWhateverTheAngle) {
  // Both handles retracted: x'- = x'+ = 0, so C^1 holds by definition (MATH.md §1: C^1 with zero speed does not
  // imply G^1), at a right angle and beyond it alike.
  const auto L = bez<2>({{0, 0}, {1, 0}, {2, 0}, {2, 0}});
  for (const auto& R : {bez<2>({{2, 0}, {2, 0}, {2, 1}, {1, 2}}), bez<2>({{2, 0}, {2, 0}, {1, 1}, {0, 2}})}) {
    const JointReport r = classifyJoint(L, 1.0, R, 1.0);
    EXPECT_EQ(r.C, 1);
    EXPECT_EQ(r.G, 0);
  }
}

TEST(ContinuityExtremeIntervals, NoIntervalsInventContinuity) {
  const auto L = bez<2>({{0, 0}, {0.3, 0.3}, {0.7, 0.7}, {1, 1}});
  const auto back = bez<2>({{1, 1}, {0.7, 0.7}, {0.3, 0.3}, {0, 0}});    // reverses: angle pi
  const auto kinked = bez<2>({{1, 1}, {1.3, 1.2}, {1.5, 1.7}, {2, 2}});  // angle 0.197
  const std::pair<double, double> intervals[] = {{1e-300, 1e15},   {1e15, 1e-300},  {1e-300, 1.0},  {1.0, 1e-300},
                                                 {1e-300, 3e-300}, {1e-150, 1e150}, {5e-324, 1e15}, {1.0, 1.0}};
  for (const auto& [dl, dr] : intervals) {
    const std::string where = "intervals " + std::to_string(dl) + ", " + std::to_string(dr);
    const JointReport reversing = classifyJoint(L, dl, back, dr);
    EXPECT_EQ(reversing.C, 0) << where;
    EXPECT_EQ(reversing.G, 0) << where;
    EXPECT_NEAR(*reversing.tangentAngle, kPi, 1e-12) << where;
    const JointReport kink = classifyJoint(L, dl, kinked, dr);
    EXPECT_EQ(kink.C, 0) << where;
    EXPECT_EQ(kink.G, 0) << where;
    for (const JointReport& r : {reversing, kink}) {
      if (r.speedRatio) {
        EXPECT_TRUE(std::isfinite(*r.speedRatio)) << where;
      }
    }
    // |x'+| / |x'-| = (|y'+| / Delta+) / (|y'-| / Delta-), with |y'+| = |y'-| here: Delta- / Delta+.
    if (reversing.speedRatio && std::isnormal(dl / dr)) {
      EXPECT_NEAR(*reversing.speedRatio, dl / dr, 1e-12 * dl / dr) << where;
    }
  }
}

// ---------------------------------------------------------------------------------------------------------
// Scale invariance. Scaling every knot interval by λ scales x⁽ᵏ⁾ and the floor S/hᵏ alike by λ⁻ᵏ, and the
// G tests do not see the parameterization; scaling every point by μ scales x⁽ᵏ⁾ and S by μ, K and 1/S by
// 1/μ. So FORMAT.md's classification — and the speed ratio and μ·(curvature jump) — do not change. Both
// scales stay inside what an input may hold (knots as small as 1e-300 are finite, increasing and valid).

/// "" when r has e's classes, speed ratio and jumpScale × curvature jump; else what differs.
std::string scaledMismatch(const JointReport& r, const Expect& e, double jumpScale) {
  std::ostringstream m;
  if (r.C != e.C || r.G != e.G) m << " (C,G) = (" << r.C << "," << r.G << ") instead of (" << e.C << "," << e.G << ")";
  if (!r.speedRatio || std::abs(*r.speedRatio - e.speedRatio) > kNum * (1 + e.speedRatio))
    m << " speed ratio " << (r.speedRatio ? std::to_string(*r.speedRatio) : "null") << " instead of " << e.speedRatio;
  if (!r.curvatureJump || std::abs(*r.curvatureJump * jumpScale - e.curvatureJump) > kNum * (1 + e.curvatureJump))
    m << " curvature jump " << (r.curvatureJump ? std::to_string(*r.curvatureJump * jumpScale) : "null")
      << " instead of " << e.curvatureJump;
  return m.str();
}

void expectNoMismatch(const std::vector<std::string>& mismatches, int total) {
  std::ostringstream first;
  for (size_t i = 0; i < mismatches.size() && i < 12; ++i) first << "\n  " << mismatches[i];
  EXPECT_TRUE(mismatches.empty()) << mismatches.size() << " of " << total
                                  << " joints differ; the first:" << first.str();
}

TEST(ContinuityScale, KnotIntervalsScaledByAnyPowerOfTen) {
  std::vector<std::string> mismatches;
  int total = 0;
  for (double lambda : {1e-300, 1e-160, 1e-100, 1e-80, 1e-40, 1e-10, 1e10, 1e15}) {
    for (int d : {2, 3, 5}) {
      for (const auto& c : derivativeCases()) {
        const auto [L, R] = piecesFromDerivatives<2>(d, 1.0, 3.0, frame2(), c.vl, c.al, c.vr, c.ar);
        const std::string m = scaledMismatch(classifyJoint(L, lambda, R, 3.0 * lambda), c.e, 1.0);
        ++total;
        if (!m.empty()) {
          std::ostringstream where;
          where << "Δ = (1, 3) × " << lambda << ", degree " << d << ", " << c.name << ":" << m;
          mismatches.push_back(where.str());
        }
      }
    }
  }
  expectNoMismatch(mismatches, total);
}

TEST(ContinuityScale, PointsScaledByAnyPowerOfTen) {
  std::vector<std::string> mismatches;
  int total = 0;
  for (double mu : {1e-200, 1e-100, 1e-20, 1e20, 1e100, 1e150}) {
    for (int d : {2, 3, 5}) {
      for (const auto& c : derivativeCases()) {
        auto [L, R] = piecesFromDerivatives<2>(d, 1.0, 3.0, frame2(), c.vl, c.al, c.vr, c.ar);
        for (auto& p : L.p) p *= mu;
        for (auto& p : R.p) p *= mu;
        const std::string m = scaledMismatch(classifyJoint(L, 1.0, R, 3.0), c.e, mu);
        ++total;
        if (!m.empty()) {
          std::ostringstream where;
          where << "points × " << mu << ", degree " << d << ", " << c.name << ":" << m;
          mismatches.push_back(where.str());
        }
      }
    }
  }
  expectNoMismatch(mismatches, total);
}

// ---------------------------------------------------------------------------------------------------------
// Property test: C² cubic splines from random de Boor polygons over random knots.

/// The closed C² cubic spline of the periodic de Boor points dB[0 … n-1] over intervals Δ[0 … n-1] (indices
/// mod n), by the standard B-spline → Bezier conversion (Farin): segment j's inner points divide the leg
/// dB[j] → dB[j+1] in the ratio Δ[j-1] : Δ[j] : Δ[j+1]; knot j divides b_{3j-1} → b_{3j+1} in the ratio
/// Δ[j-1] : Δ[j].
template <int D>
BezierSpline<D> closedC2FromDeBoor(const std::vector<Vec<D>>& dB, const std::vector<double>& delta, double t0) {
  const int n = static_cast<int>(dB.size());
  auto m = [n](int i) { return ((i % n) + n) % n; };
  std::vector<Vec<D>> inner1(n), inner2(n), knot(n);
  for (int j = 0; j < n; ++j) {
    const double a = delta[m(j - 1)], b = delta[j], c = delta[m(j + 1)], sum = a + b + c;
    const Vec<D> leg = dB[m(j + 1)] - dB[j];
    inner1[j] = dB[j] + (a / sum) * leg;
    inner2[j] = dB[j] + ((a + b) / sum) * leg;
  }
  for (int j = 0; j < n; ++j) {
    const double a = delta[m(j - 1)], b = delta[j];
    knot[j] = (b * inner2[m(j - 1)] + a * inner1[j]) / (a + b);
  }
  BezierSpline<D> s;
  s.closed = true;
  s.knots.push_back(t0);
  for (int j = 0; j < n; ++j) {
    s.segments.push_back(Bezier<D>{{knot[j], inner1[j], inner2[j], knot[m(j + 1)]}});
    s.knots.push_back(s.knots.back() + delta[j]);
  }
  return s;
}

template <int D>
void randomC2Splines(unsigned seed, double logDeltaMin, double logDeltaMax, int trials) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-10.0, 10.0), logDelta(logDeltaMin, logDeltaMax);
  std::uniform_int_distribution<int> count(3, 10);
  std::cout << "[ tolerance ] " << D << "D, seed " << seed << ", Δ in [1e" << logDeltaMin << ", 1e" << logDeltaMax
            << "]: tolerance " << kTol << "\n";
  for (int trial = 0; trial < trials; ++trial) {
    const int n = count(rng);
    std::vector<Vec<D>> dB(n);
    std::vector<double> delta(n);
    for (auto& p : dB)
      for (int k = 0; k < D; ++k) p[k] = coord(rng);
    for (auto& dt : delta) dt = std::pow(10.0, logDelta(rng));
    const auto s = closedC2FromDeBoor<D>(dB, delta, coord(rng));
    // The construction against MATH.md §3 (independent of the code under test): C¹ handles in ratio
    // Δⱼ₋₁:Δⱼ and the A-frame d⁻ = d⁺ = the de Boor point dB[j].
    double scale = 0;
    for (const auto& p : dB) scale = std::max(scale, glm::length(p));
    for (int j = 0; j < n; ++j) {
      const auto& lm = s.segments[(j + n - 1) % n].p;
      const auto& rp = s.segments[j].p;
      const double dl = delta[(j + n - 1) % n], dr = delta[j];
      ASSERT_LT(glm::length((lm[3] - lm[2]) / dl - (rp[1] - rp[0]) / dr), 1e-12 * scale / std::min(dl, dr));
      ASSERT_LT(glm::length(lm[2] + (dr / dl) * (lm[2] - lm[1]) - dB[j]), 1e-11 * scale * (1 + dr / dl));
      ASSERT_LT(glm::length(rp[1] - (dl / dr) * (rp[2] - rp[1]) - dB[j]), 1e-11 * scale * (1 + dl / dr));
    }
    const auto joints = classifyJoints(s);
    ASSERT_EQ(static_cast<int>(joints.size()), n);
    for (int j = 0; j < n; ++j) {
      EXPECT_EQ(joints[j].index, j);
      EXPECT_EQ(joints[j].C, 2) << "trial " << trial << " joint " << j << " Δ " << delta[(j + n - 1) % n] << ", "
                                << delta[j];
      EXPECT_EQ(joints[j].G, 2) << "trial " << trial << " joint " << j;
      EXPECT_LT(joints[j].positionGap, 1e-12 * scale);
      ASSERT_TRUE(joints[j].tangentAngle.has_value());
      EXPECT_LT(*joints[j].tangentAngle, kTol);
    }
    // The same segments as an open spline: joints 1 … n-1, all C².
    BezierSpline<D> open = s;
    open.closed = false;
    const auto openJoints = classifyJoints(open);
    ASSERT_EQ(static_cast<int>(openJoints.size()), n - 1);
    for (int j = 1; j < n; ++j) {
      EXPECT_EQ(openJoints[j - 1].index, j);
      EXPECT_EQ(openJoints[j - 1].C, 2) << "open, trial " << trial << " joint " << j;
    }
  }
}

TEST(ContinuityProperty, RandomC2CubicsAreC2Everywhere2D) {
  randomC2Splines<2>(20240611u, -0.7, 0.7, 150);
}

TEST(ContinuityProperty, RandomC2CubicsAreC2Everywhere3D) {
  randomC2Splines<3>(7u, -0.7, 0.7, 150);
}

TEST(ContinuityProperty, RandomC2CubicsWithVeryUnevenKnots) {
  // Intervals spanning four decades (ratios up to 1e4 between neighbours). Here FORMAT.md's G² test taken
  // alone fails by rounding on a few joints (a tiny segment beside a long one: relative curvature residual
  // ~3e-8 from the rounding of the control points), while the C² test passes by its floor; C² with non-zero
  // speed implies G² (MATH.md §1), so G = 2 is expected.
  randomC2Splines<2>(99u, -2.0, 2.0, 150);
}

}  // namespace
}  // namespace continuum::core
