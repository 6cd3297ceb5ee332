// The C² run solver (MATH.md §4): after solving, every C² knot's joint classifies as C = 2, the handles of
// the other knots do not move, open ends honour the curve's end condition, a whole closed curve is periodic.
#include <gtest/gtest.h>

#include <random>

#include <glm/geometric.hpp>

#include "core/c2_runs.hpp"
#include "core/continuity.hpp"
#include "core/curvature.hpp"

namespace continuum::core {
namespace {

Curve makeCurve(const std::vector<KnotMode>& modes, bool closed, std::mt19937& rng) {
  std::uniform_real_distribution<double> c(-1, 1), dt(0.3, 3.0);
  Curve curve;
  curve.id = 1;
  curve.closed = closed;
  double t = 0;
  for (size_t i = 0; i < modes.size(); ++i) {
    Knot k;
    k.id = static_cast<std::int64_t>(i + 2);
    k.p = Vec2(2.0 * i, 0) + Vec2(c(rng), c(rng));
    k.in = k.p + 0.3 * Vec2(c(rng), c(rng));
    k.out = k.p + 0.3 * Vec2(c(rng), c(rng));
    k.t = t;
    k.mode = modes[i];
    t += dt(rng);
    curve.knots.push_back(k);
  }
  curve.tClose = t;
  return curve;
}

/// Joint j of the curve's spline: interior joints 1 ... n-1 are at knot j; the closing joint 0 at knot 0.
JointReport jointAtKnot(const Curve& c, int knot) {
  const BezierSpline2 s = toSpline(c);
  for (const auto& j : classifyJoints(s))
    if (j.index == knot) return j;
  ADD_FAILURE() << "no joint at knot " << knot;
  return {};
}

TEST(C2Runs, FindsMaximalRuns) {
  std::mt19937 rng(51);
  using M = KnotMode;
  const auto open = makeCurve({M::C2, M::C2, M::C1, M::C2, M::C0, M::C2, M::C2, M::C2}, false, rng);
  const auto runs = findC2Runs(open);
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_EQ(runs[0].first, 0);
  EXPECT_EQ(runs[0].count, 2);
  EXPECT_EQ(runs[1].first, 3);
  EXPECT_EQ(runs[1].count, 1);
  EXPECT_EQ(runs[2].first, 5);
  EXPECT_EQ(runs[2].count, 3);
  // Closed: the run across the wrap is one run.
  auto closed = open;
  closed.closed = true;
  const auto wrapped = findC2Runs(closed);
  ASSERT_EQ(wrapped.size(), 2u);
  EXPECT_EQ(wrapped[0].first, 3);
  EXPECT_EQ(wrapped[1].first, 5);
  EXPECT_EQ(wrapped[1].count, 5);
  closed.knots.assign(closed.knots.begin(), closed.knots.begin() + 2);
  closed.knots.push_back(closed.knots[0]);
  for (auto& k : closed.knots) k.mode = M::C2;
  EXPECT_TRUE(findC2Runs(closed).front().wholeClosedCurve);
}

TEST(C2Runs, SolvedRunsAreC2AndOtherHandlesStay) {
  std::mt19937 rng(52);
  using M = KnotMode;
  for (bool closed : {false, true}) {
    auto curve = makeCurve({M::C0, M::C2, M::C2, M::C2, M::C1, M::C2, M::G1, M::C2, M::C2}, closed, rng);
    const Curve before = curve;
    ASSERT_TRUE(solveC2Runs(curve).ok());
    for (size_t i = 0; i < curve.knots.size(); ++i) {
      if (curve.knots[i].mode != M::C2) {
        EXPECT_EQ(curve.knots[i].in, before.knots[i].in) << "knot " << i;
        EXPECT_EQ(curve.knots[i].out, before.knots[i].out) << "knot " << i;
        continue;
      }
      if (!closed && (i == 0 || i + 1 == curve.knots.size())) continue;
      EXPECT_EQ(jointAtKnot(curve, static_cast<int>(i)).C, 2) << (closed ? "closed" : "open") << " knot " << i;
    }
  }
}

TEST(C2Runs, OpenEndsUseTheCurvesEndCondition) {
  std::mt19937 rng(53);
  using M = KnotMode;
  auto curve = makeCurve({M::C2, M::C2, M::C2, M::C2, M::C0}, false, rng);
  curve.interpolation.end[0] = EndCondition::Natural;
  ASSERT_TRUE(solveC2Runs(curve).ok());
  const BezierSpline2 s = toSpline(curve);
  // Natural: x''(t0) = 0, so the curvature at the start vanishes.
  EXPECT_NEAR(*curvature(s.segments.front(), 0.0), 0.0, 1e-12);
  for (int j = 1; j <= 3; ++j) EXPECT_EQ(jointAtKnot(curve, j).C, 2);
  // A clamped end needs its tangent.
  curve.interpolation.end[0] = EndCondition::Clamped;
  curve.interpolation.startTangent.reset();
  const Curve kept = curve;
  EXPECT_FALSE(solveC2Runs(curve).ok());
  EXPECT_EQ(curve, kept);
}

TEST(C2Runs, WholeClosedCurveIsPeriodic) {
  std::mt19937 rng(54);
  auto curve = makeCurve(std::vector<KnotMode>(7, KnotMode::C2), true, rng);
  ASSERT_TRUE(solveC2Runs(curve).ok());
  for (const auto& j : classifyJoints(toSpline(curve))) EXPECT_EQ(j.C, 2) << "joint " << j.index;
}

}  // namespace
}  // namespace continuum::core
