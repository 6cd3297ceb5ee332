// Incremental updates of an interpolating spline: after every move the Bezier points equal a full re-solve
// (interpolateCubic on the same points, an independent path) to 1e-12 x extent, for every incremental
// parameterization, open and closed, with even and very uneven spacing; and the work does not grow with n.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "core/incremental_spline.hpp"
#include "core/parameterization.hpp"

namespace continuum::core {
namespace {

/// Points along a wavy path whose steps vary over `decades` orders of magnitude.
std::vector<Vec2> wavyPoints(std::mt19937& rng, int m, double decades) {
  std::uniform_real_distribution<double> e(-0.5 * decades, 0.5 * decades), angle(-1.2, 1.2);
  std::vector<Vec2> p{{0, 0}};
  double heading = 0;
  for (int i = 1; i < m; ++i) {
    heading += angle(rng);
    p.push_back(p.back() + std::pow(10.0, e(rng)) * Vec2(std::cos(heading), std::sin(heading)));
  }
  return p;
}

double maxDifference(std::span<const Vec2> a, std::span<const Vec2> b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, glm::length(a[i] - b[i]));
  return d;
}

void checkAgainstFullSolve(Parameterization p, bool closed, double decades, EndCondition end) {
  std::mt19937 rng(31 + static_cast<int>(p) * 7 + closed + static_cast<int>(decades));
  const int m = 600;
  auto pts = wavyPoints(rng, m, decades);
  EndSpec<2> a{end, Vec2(1, 0)}, b{end, Vec2(0, 1)};
  auto inc = IncrementalSpline<2>::create(pts, p, a, b, closed);
  ASSERT_TRUE(inc.ok()) << inc.error().message;
  Box<2> box;
  for (const auto& q : pts) box.add(q);
  std::uniform_int_distribution<int> pick(0, m - 1);
  std::normal_distribution<double> nudge(0.0, 1.0);
  double worst = 0;
  int maxRows = 0;
  for (int move = 0; move < 40; ++move) {
    // The knots next to the ends first (the end rows of Bessel and not-a-knot read three knots), then random.
    const int nearEnds[] = {2, m - 3, 0, 1, 3, m - 1, m - 2, m - 4};
    const int j = move < 8 ? (closed ? (nearEnds[move] + m / 2) % m : nearEnds[move]) : pick(rng);
    const double step = 1e-2 * glm::length(pts[(j + 1) % m] - pts[j]);
    const Vec2 to = pts[j] + step * Vec2(nudge(rng), nudge(rng));
    auto up = inc->moveKnot(j, to);
    ASSERT_TRUE(up.ok()) << up.error().message;
    pts[j] = to;
    maxRows = std::max(maxRows, up->rows);
    const auto delta = *parameterIntervals<2>(pts, p, closed);
    const auto full = *interpolateCubicIntervals<2>(pts, delta, a, b, closed);
    const auto& t = full.knots;
    // Extent of the control polygon: with very uneven spacing, handles on a long interval next to a short one
    // reach far beyond the knots, and rounding scales with them.
    Box<2> now;
    for (const auto& q : full.points) now.add(q);
    const double diff = maxDifference(inc->bezierPoints(), full.points);
    worst = std::max(worst, diff / now.extent());
    ASSERT_LE(diff, 1e-12 * now.extent())
        << name(p) << (closed ? " closed" : " open") << " move " << move << " knot " << j;
    // Stored intervals match the parameterization of the moved points.
    const auto knots = inc->knots();
    for (size_t i = 0; i < t.size(); ++i) ASSERT_NEAR(knots[i], t[i], 1e-9 * t.back());
  }
  std::printf(
      "%-11s %-6s spacing 1e%-3.0f %-10s worst |incremental - full| = %.2e x extent (limit 1e-12), "
      "largest window %d of %d rows\n",
      name(p), closed ? "closed" : "open", decades, name(end), worst, maxRows, m);
}

TEST(IncrementalSpline, EqualsFullSolveEvenSpacing) {
  for (Parameterization p :
       {Parameterization::Uniform, Parameterization::Chordal, Parameterization::Centripetal, Parameterization::Foley})
    for (bool closed : {false, true}) checkAgainstFullSolve(p, closed, 0.0, EndCondition::Natural);
}

TEST(IncrementalSpline, EqualsFullSolveVeryUnevenSpacing) {
  for (Parameterization p : {Parameterization::Chordal, Parameterization::Centripetal, Parameterization::Foley})
    for (bool closed : {false, true}) checkAgainstFullSolve(p, closed, 6.0, EndCondition::Natural);
}

TEST(IncrementalSpline, EqualsFullSolveEveryEndCondition) {
  for (EndCondition e : {EndCondition::Bessel, EndCondition::Clamped, EndCondition::NotAKnot, EndCondition::Quadratic})
    checkAgainstFullSolve(Parameterization::Chordal, false, 2.0, e);
}

TEST(IncrementalSpline, AffineReSolvesFully) {
  std::mt19937 rng(41);
  auto pts = wavyPoints(rng, 50, 1.0);
  auto inc = IncrementalSpline<2>::create(pts, Parameterization::Affine, {}, {}, false);
  ASSERT_TRUE(inc.ok());
  auto up = inc->moveKnot(20, pts[20] + Vec2(0.1, 0.2));
  ASSERT_TRUE(up.ok());
  EXPECT_TRUE(up->full);
  pts[20] += Vec2(0.1, 0.2);
  const auto full =
      *interpolateCubicIntervals<2>(pts, *parameterIntervals<2>(pts, Parameterization::Affine, false), {}, {}, false);
  EXPECT_LT(maxDifference(inc->bezierPoints(), full.points), 1e-12 * 10);
}

TEST(IncrementalSpline, WorkDoesNotGrowWithN) {
  // The rows solved for a move in the middle are the same for 1e3 and 1e5 knots.
  std::mt19937 rng(42);
  int rows[2];
  int idx = 0;
  for (int m : {1000, 100000}) {
    auto pts = wavyPoints(rng, m, 1.0);
    auto inc = IncrementalSpline<2>::create(pts, Parameterization::Chordal, {}, {}, false);
    ASSERT_TRUE(inc.ok());
    auto up = inc->moveKnot(m / 2, pts[m / 2] + Vec2(1e-3, 0));
    ASSERT_TRUE(up.ok());
    EXPECT_FALSE(up->full);
    rows[idx++] = up->rows;
  }
  std::printf("rows solved per move: %d at n = 1e3, %d at n = 1e5\n", rows[0], rows[1]);
  EXPECT_LE(rows[1], 2 * rows[0]);
  EXPECT_LT(rows[1], 200);
}

TEST(IncrementalSpline, RefusesCoincidentKnotsAndKeepsTheSpline) {
  std::vector<Vec2> pts = {{0, 0}, {1, 1}, {2, 0}, {3, 1}};
  auto inc = IncrementalSpline<2>::create(pts, Parameterization::Chordal, {}, {}, false);
  ASSERT_TRUE(inc.ok());
  const std::vector<Vec2> before(inc->bezierPoints().begin(), inc->bezierPoints().end());
  auto up = inc->moveKnot(1, Vec2(2, 0));
  ASSERT_FALSE(up.ok());
  EXPECT_EQ(up.error().message, "knots 1 and 2 would coincide");
  EXPECT_EQ(maxDifference(inc->bezierPoints(), before), 0.0);
  EXPECT_FALSE(inc->moveKnot(1, Vec2(std::nan(""), 0)).ok());
}

}  // namespace
}  // namespace continuum::core
