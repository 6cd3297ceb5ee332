// Fits of points whose coordinates are all tiny (1e-200 and below): squared distances underflow there, so
// such inputs used to be refused as "points 0 and 1 coincide". Scaling the points by a power of two scales
// every step of the fit exactly, so the fit of the points times 2^-k must be the fit of the points times 1,
// scaled — bit for bit — under every parameterization, end condition and closed curve.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/io/fit_io.hpp"

namespace {

using namespace continuum::core;

std::vector<Vec2> points(double scale) {
  const std::vector<Vec2> unit{{0, 0}, {1, 0.5}, {2.5, -0.25}, {3, 1}, {4.5, 0.75}};
  std::vector<Vec2> out;
  for (const Vec2& p : unit) out.push_back(p * scale);
  return out;
}

CubicSpline<2> fitted(double scale, Parameterization p, EndCondition end, bool closed, double tangentScale) {
  FitInput in;
  in.points = points(scale);
  in.startTangent = std::vector<double>{0.5 * tangentScale, 1.0 * tangentScale};
  in.endTangent = std::vector<double>{1.0 * tangentScale, -0.25 * tangentScale};
  FitSettings s;
  s.parameterization = p;
  s.end[0] = s.end[1] = end;
  s.closed = closed;
  auto r = fit(in, s);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::get<CubicSpline<2>>(*r) : CubicSpline<2>{};
}

TEST(FitTiny, TinyInputsFitAsTheirScaledCopies) {
  const Parameterization params[] = {Parameterization::Uniform, Parameterization::Chordal,
                                     Parameterization::Centripetal, Parameterization::Foley, Parameterization::Affine};
  for (const int k : {-700, -1000}) {
    const double scale = std::ldexp(1.0, k);
    for (const Parameterization p : params) {
      // How the knots scale with the points: chordal and Foley as the points, centripetal as their square root.
      const int knotExponent = p == Parameterization::Chordal || p == Parameterization::Foley
                                   ? k
                                   : (p == Parameterization::Centripetal ? k / 2 : 0);
      for (const EndCondition end : {EndCondition::Natural, EndCondition::Bessel, EndCondition::Clamped,
                                     EndCondition::NotAKnot, EndCondition::Quadratic}) {
        for (const bool closed : {false, true}) {
          const std::string what = "2^" + std::to_string(k) + " " + std::to_string(static_cast<int>(p)) + " " +
                                   std::to_string(static_cast<int>(end)) + (closed ? " closed" : " open");
          // dx/dt scales by what the points scale by over what the knots scale by.
          const CubicSpline<2> unit = fitted(1.0, p, end, closed, 1.0);
          const CubicSpline<2> tiny = fitted(scale, p, end, closed, std::ldexp(1.0, k - knotExponent));
          ASSERT_EQ(tiny.points.size(), unit.points.size()) << what;
          ASSERT_EQ(tiny.knots.size(), unit.knots.size()) << what;
          for (std::size_t i = 0; i < unit.points.size(); ++i) {
            EXPECT_EQ(tiny.points[i].x, std::ldexp(unit.points[i].x, k)) << what << " point " << i;
            EXPECT_EQ(tiny.points[i].y, std::ldexp(unit.points[i].y, k)) << what << " point " << i;
          }
          for (std::size_t i = 0; i < unit.knots.size(); ++i)
            EXPECT_EQ(tiny.knots[i], std::ldexp(unit.knots[i], knotExponent)) << what << " knot " << i;
        }
      }
    }
  }
}

TEST(FitTiny, SubnormalInputsAndLargeTangentsFitToo) {
  // Below 1e-308 the scale 2^e is itself beyond a double: each coordinate is scaled on its own.
  FitInput in;
  in.points = std::vector<Vec2>{{0, 0}, {1e-310, 1e-310}, {2e-310, 0}};
  auto r = fit(in, FitSettings{});
  ASSERT_TRUE(r.ok()) << r.error().message;
  const auto& c = std::get<CubicSpline<2>>(*r);
  EXPECT_EQ(c.points.back().x, 2e-310);
  EXPECT_GT(c.knots[1], 0.0);
  EXPECT_GT(c.knots[2], c.knots[1]);
  // A clamped tangent large against tiny points: the range check sees the result scaled back, not the scaled
  // solve. Uniform knots (Delta = 1): b1 = k0 + Delta / 3 * tangent = (1/3, 0) (MATH.md §5).
  FitInput clamped;
  clamped.points = std::vector<Vec2>{{0, 0}, {1e-200, 1e-200}, {2e-200, 0}};
  clamped.startTangent = clamped.endTangent = std::vector<double>{1, 0};
  FitSettings s;
  s.parameterization = Parameterization::Uniform;
  s.end[0] = s.end[1] = EndCondition::Clamped;
  r = fit(clamped, s);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(std::get<CubicSpline<2>>(*r).points[1], Vec2(1.0 / 3.0, 0.0));
}

TEST(FitTiny, TinyPointsThatDoCoincideAreStillRefused) {
  FitInput in;
  in.points = std::vector<Vec2>{{0, 0}, {1e-200, 1e-200}, {1e-200, 1e-200}};
  auto r = fit(in, FitSettings{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().message, "points 1 and 2 coincide");
}

}  // namespace
