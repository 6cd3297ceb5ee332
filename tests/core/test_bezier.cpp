// Bezier curves: evaluation against the Bernstein sum, derivatives against MATH.md §2 and finite
// differences, split / elevation / bounds / arc length / nearest point against independent computations;
// the fixed-size CubicBezier against Bezier (bit for bit) and against the Bernstein form written out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/geometric.hpp>

#include "core/bezier.hpp"

namespace continuum::core {
namespace {

double binom(int n, int k) {
  double r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

/// Slow reference: the Bernstein sum evaluated term by term.
template <int D>
Vec<D> bernsteinSum(const Bezier<D>& b, double u) {
  const int d = b.degree();
  Vec<D> sum(0.0);
  for (int j = 0; j <= d; ++j) sum += binom(d, j) * std::pow(u, j) * std::pow(1 - u, d - j) * b.p[j];
  return sum;
}

/// Slow reference: the recursive definition b[i..j](u) = (1 - u) b[i..j-1](u) + u b[i+1..j](u),
/// exponential in the degree.
template <int D>
Vec<D> recursive(const Bezier<D>& b, int i, int j, double u) {
  if (i == j) return b.p[i];
  return (1 - u) * recursive(b, i, j - 1, u) + u * recursive(b, i + 1, j, u);
}

template <int D>
Bezier<D> randomBezier(std::mt19937& rng, int degree) {
  std::uniform_real_distribution<double> coord(-2.0, 2.0);
  Bezier<D> b;
  for (int j = 0; j <= degree; ++j) {
    Vec<D> p;
    for (int k = 0; k < D; ++k) p[k] = coord(rng);
    b.p.push_back(p);
  }
  return b;
}

TEST(Bezier, EvaluateMatchesBernsteinSum) {
  std::mt19937 rng(1);
  for (int degree = 1; degree <= 20; ++degree) {
    const auto b2 = randomBezier<2>(rng, degree);
    const auto b3 = randomBezier<3>(rng, degree);
    for (double u = 0; u <= 1.0; u += 0.0625) {
      EXPECT_LT(glm::length(evaluate(b2, u) - bernsteinSum(b2, u)), 1e-12) << "degree " << degree << " u " << u;
      EXPECT_LT(glm::length(evaluate(b3, u) - bernsteinSum(b3, u)), 1e-12) << "degree " << degree << " u " << u;
      if (degree <= 12) {
        EXPECT_LT(glm::length(evaluate(b3, u) - recursive(b3, 0, degree, u)), 1e-13);
      }
    }
    // The end points are interpolated exactly.
    EXPECT_EQ(evaluate(b2, 0.0), b2.p.front());
    EXPECT_EQ(evaluate(b2, 1.0), b2.p.back());
  }
}

TEST(Bezier, EndDerivativesMatchClosedForm) {
  // MATH.md §2: f'(0) = d(p1 - p0), f'(1) = d(pd - pd-1), f''(0) = d(d-1)(p2 - 2p1 + p0), likewise at 1.
  std::mt19937 rng(2);
  for (int d : {2, 3, 4, 5, 7}) {
    const auto b = randomBezier<2>(rng, d);
    const auto& p = b.p;
    const Vec2 d0 = double(d) * (p[1] - p[0]), d1 = double(d) * (p[d] - p[d - 1]);
    const Vec2 dd0 = double(d * (d - 1)) * (p[2] - 2.0 * p[1] + p[0]);
    const Vec2 dd1 = double(d * (d - 1)) * (p[d] - 2.0 * p[d - 1] + p[d - 2]);
    EXPECT_LT(glm::length(derivative(b, 0.0, 1) - d0), 1e-12);
    EXPECT_LT(glm::length(derivative(b, 1.0, 1) - d1), 1e-12);
    EXPECT_LT(glm::length(derivative(b, 0.0, 2) - dd0), 1e-12);
    EXPECT_LT(glm::length(derivative(b, 1.0, 2) - dd1), 1e-12);
    EXPECT_EQ(derivative(b, 0.3, d + 1), Vec2(0.0));
    EXPECT_EQ(derivative(b, 0.3, 0), evaluate(b, 0.3));
  }
}

TEST(Bezier, DerivativeIsTheEvaluatedHodographBitForBit) {
  // derivative() works in place without allocating up to degree 15; it must give exactly what r hodographs
  // and de Casteljau give, on both sides of that size and at the ends (where de Casteljau picks an end point).
  std::mt19937 rng(11);
  for (int d = 1; d <= 19; ++d) {
    const auto b = randomBezier<3>(rng, d);
    for (double u : {0.0, 0.2, 0.5, 0.77, 1.0}) {
      Bezier<3> h = b;
      for (int r = 0; r <= d; ++r) {
        EXPECT_EQ(derivative(b, u, r), evaluate(h, u)) << "degree " << d << " order " << r << " u " << u;
        h = hodograph(h);
      }
    }
  }
}

TEST(Bezier, DerivativesMatchFiniteDifferences) {
  std::mt19937 rng(3);
  const double h = 1e-5;
  for (int d = 1; d <= 6; ++d) {
    const auto b = randomBezier<3>(rng, d);
    for (double u : {0.1, 0.37, 0.5, 0.81}) {
      for (int r = 1; r <= std::min(d, 3); ++r) {
        // Central difference of the (r-1)-th derivative: error O(h^2) * |y^(r+2)|, cancellation ~1e-16/h.
        const Vec3 fd = (derivative(b, u + h, r - 1) - derivative(b, u - h, r - 1)) / (2 * h);
        const Vec3 exact = derivative(b, u, r);
        EXPECT_LT(glm::length(fd - exact), 1e-5 * (1 + glm::length(exact))) << "d " << d << " r " << r;
      }
    }
  }
}

TEST(Bezier, SplitReproducesBothHalves) {
  std::mt19937 rng(4);
  for (int d = 1; d <= 8; ++d) {
    const auto b = randomBezier<2>(rng, d);
    for (double s : {0.25, 0.5, 0.73}) {
      const auto [left, right] = split(b, s);
      EXPECT_EQ(left.p.back(), right.p.front());  // Bit-identical shared point.
      EXPECT_EQ(left.p.front(), b.p.front());
      EXPECT_EQ(right.p.back(), b.p.back());
      for (double u = 0; u <= 1.0; u += 0.125) {
        EXPECT_LT(glm::length(evaluate(left, u) - evaluate(b, s * u)), 1e-13);
        EXPECT_LT(glm::length(evaluate(right, u) - evaluate(b, s + (1 - s) * u)), 1e-13);
      }
    }
    const auto piece = portion(b, 0.2, 0.6);
    for (double u = 0; u <= 1.0; u += 0.125)
      EXPECT_LT(glm::length(evaluate(piece, u) - evaluate(b, 0.2 + 0.4 * u)), 1e-13);
  }
}

TEST(Bezier, ElevationPreservesTheCurve) {
  // Raised by up to five degrees, the curve is the same at 1001 parameters, to rounding: each elevation is a
  // convex combination of neighbouring points, so its error stays a few ulps of the coordinates (~2).
  constexpr double kTol = 1e-13;
  std::mt19937 rng(5);
  for (int d = 1; d <= 10; ++d) {
    const auto b = randomBezier<3>(rng, d);
    EXPECT_EQ(elevateTo(b, d), b);  // Already of that degree: unchanged.
    for (int k = 1; k <= 5; ++k) {
      const auto e = elevateTo(b, d + k);
      ASSERT_EQ(e.degree(), d + k);
      EXPECT_EQ(e.p.front(), b.p.front());  // The ends are kept exactly.
      EXPECT_EQ(e.p.back(), b.p.back());
      double worst = 0.0;
      for (int i = 0; i <= 1000; ++i) {
        const double u = i / 1000.0;
        worst = std::max(worst, glm::length(evaluate(e, u) - bernsteinSum(b, u)));
      }
      EXPECT_LT(worst, kTol) << "degree " << d << " raised by " << k;
    }
  }
}

TEST(Bezier, ElevationByHand) {
  // A line to a cubic: the points at thirds. A quadratic q0, q1, q2 to a cubic: q0, (q0 + 2 q1) / 3,
  // (2 q1 + q2) / 3, q2. Rounding of the thirds only.
  constexpr double kTol = 1e-15;
  const Bezier2 line{{{0.0, 0.0}, {3.0, 6.0}}};
  const Bezier2 cubic = elevateTo(line, 3);
  ASSERT_EQ(cubic.degree(), 3);
  const Vec2 expectLine[4] = {{0.0, 0.0}, {1.0, 2.0}, {2.0, 4.0}, {3.0, 6.0}};
  for (int j = 0; j < 4; ++j) EXPECT_LT(glm::length(cubic.p[j] - expectLine[j]), kTol) << j;
  const Bezier2 quadratic{{{0.0, 0.0}, {1.0, 2.0}, {2.0, 0.0}}};
  const Bezier2 raised = elevateTo(quadratic, 3);
  const Vec2 expectQuadratic[4] = {{0.0, 0.0}, {2.0 / 3.0, 4.0 / 3.0}, {4.0 / 3.0, 4.0 / 3.0}, {2.0, 0.0}};
  for (int j = 0; j < 4; ++j) EXPECT_LT(glm::length(raised.p[j] - expectQuadratic[j]), kTol) << j;
  // The scalar form raises the same way: the quadratic's y coordinate 0 2 0 -> 0 4/3 4/3 0, which is
  // 2 B_1^2(u) = 4 u (1 - u) at every u.
  const Bernstein f = elevateTo(Bernstein{{0.0, 2.0, 0.0}}, 3);
  ASSERT_EQ(f.degree(), 3);
  EXPECT_NEAR(f.c[1], 4.0 / 3.0, kTol);
  EXPECT_NEAR(f.c[2], 4.0 / 3.0, kTol);
  for (int i = 0; i <= 100; ++i) {
    const double u = i / 100.0;
    EXPECT_NEAR(evaluate(f, u), 4.0 * u * (1.0 - u), kTol) << u;
  }
}

// ---- CubicBezier ----

template <int D>
CubicBezier<D> randomCubic(std::mt19937& rng) {
  const Bezier<D> b = randomBezier<D>(rng, 3);
  return CubicBezier<D>{{b.p[0], b.p[1], b.p[2], b.p[3]}};
}

template <int D>
void expectCubicIsTheGeneralBezierBitForBit(std::mt19937& rng) {
  for (int k = 0; k < 200; ++k) {
    const CubicBezier<D> c = randomCubic<D>(rng);
    const Bezier<D> b{{c.p[0], c.p[1], c.p[2], c.p[3]}};
    for (int i = 0; i <= 64; ++i) {
      const double u = i / 64.0 + (i > 0 && i < 64 ? 1e-3 * std::sin(i) : 0.0);  // Not only dyadic u.
      EXPECT_EQ(evaluate(c, u), evaluate(b, u)) << "u " << u;
      for (int r = 0; r <= 4; ++r) EXPECT_EQ(derivative(c, u, r), derivative(b, u, r)) << "u " << u << " r " << r;
    }
    for (double s : {0.5, 0.3, 0.91}) {
      const auto [left, right] = split(c, s);
      const auto [bl, br] = split(b, s);
      for (int j = 0; j < 4; ++j) {
        EXPECT_EQ(left.p[j], bl.p[j]);
        EXPECT_EQ(right.p[j], br.p[j]);
      }
      EXPECT_EQ(left.p[3], right.p[0]);  // One shared point.
    }
  }
}

TEST(CubicBezier, IsTheGeneralBezierBitForBit) {
  // The same de Casteljau and hodograph arithmetic: evaluate, derivatives of every order and split agree to
  // the bit with Bezier<D> of the same four points.
  std::mt19937 rng(21);
  expectCubicIsTheGeneralBezierBitForBit<2>(rng);
  expectCubicIsTheGeneralBezierBitForBit<3>(rng);
}

TEST(CubicBezier, MatchesTheBernsteinFormByHand) {
  // y(u) = (1-u)^3 p0 + 3u(1-u)^2 p1 + 3u^2(1-u) p2 + u^3 p3,
  // y'(u) = 3 [(1-u)^2 (p1 - p0) + 2u(1-u) (p2 - p1) + u^2 (p3 - p2)],
  // y''(u) = 6 [(1-u) (p2 - 2 p1 + p0) + u (p3 - 2 p2 + p1)],  y'''(u) = 6 (p3 - 3 p2 + 3 p1 - p0).
  // Dyadic points at u = 1/2 make every operation exact: y = (2, 1.5), y' = (4.5, 0), y'' = (0, -12),
  // y''' = (-12, 0).
  const CubicBezier2 c{{Vec2{0.0, 0.0}, Vec2{1.0, 2.0}, Vec2{3.0, 2.0}, Vec2{4.0, 0.0}}};
  EXPECT_EQ(evaluate(c, 0.5), Vec2(2.0, 1.5));
  EXPECT_EQ(derivative(c, 0.5, 1), Vec2(4.5, 0.0));
  EXPECT_EQ(derivative(c, 0.5, 2), Vec2(0.0, -12.0));
  EXPECT_EQ(derivative(c, 0.5, 3), Vec2(-12.0, 0.0));
  EXPECT_EQ(derivative(c, 0.5, 4), Vec2(0.0));
  EXPECT_EQ(evaluate(c, 0.0), c.p[0]);  // The ends are interpolated exactly.
  EXPECT_EQ(evaluate(c, 1.0), c.p[3]);
  // Random cubics against the formulas above, coordinates in [-2, 2]: rounding of a few operations on
  // numbers up to ~100 (the third derivative's terms reach 6 x 3 x 2).
  constexpr double kTol = 1e-12;
  std::mt19937 rng(22);
  for (int k = 0; k < 100; ++k) {
    const CubicBezier3 q = randomCubic<3>(rng);
    const auto& p = q.p;
    for (int i = 0; i <= 50; ++i) {
      const double u = i / 50.0, v = 1.0 - u;
      const Vec3 y = v * v * v * p[0] + 3.0 * u * v * v * p[1] + 3.0 * u * u * v * p[2] + u * u * u * p[3];
      const Vec3 y1 = 3.0 * (v * v * (p[1] - p[0]) + 2.0 * u * v * (p[2] - p[1]) + u * u * (p[3] - p[2]));
      const Vec3 y2 = 6.0 * (v * (p[2] - 2.0 * p[1] + p[0]) + u * (p[3] - 2.0 * p[2] + p[1]));
      const Vec3 y3 = 6.0 * (p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0]);
      EXPECT_LT(glm::length(evaluate(q, u) - y), kTol) << u;
      EXPECT_LT(glm::length(derivative(q, u, 0) - y), kTol) << u;
      EXPECT_LT(glm::length(derivative(q, u, 1) - y1), kTol) << u;
      EXPECT_LT(glm::length(derivative(q, u, 2) - y2), kTol) << u;
      EXPECT_LT(glm::length(derivative(q, u, 3) - y3), kTol) << u;
    }
  }
}

TEST(CubicBezier, SplitHalvesAreTheCurve) {
  // Each half reparameterized: left(u) = y(s u), right(u) = y(s + (1 - s) u), against the Bernstein sum.
  constexpr double kTol = 1e-13;
  std::mt19937 rng(23);
  for (int k = 0; k < 50; ++k) {
    const CubicBezier2 c = randomCubic<2>(rng);
    const Bezier2 b{{c.p[0], c.p[1], c.p[2], c.p[3]}};
    for (double s : {0.5, 0.25, 0.8}) {
      const auto [left, right] = split(c, s);
      EXPECT_EQ(left.p[0], c.p[0]);
      EXPECT_EQ(right.p[3], c.p[3]);
      for (int i = 0; i <= 20; ++i) {
        const double u = i / 20.0;
        EXPECT_LT(glm::length(evaluate(left, u) - bernsteinSum(b, s * u)), kTol);
        EXPECT_LT(glm::length(evaluate(right, u) - bernsteinSum(b, s + (1 - s) * u)), kTol);
      }
    }
  }
}

TEST(Bezier, BoundsAreTightAgainstDenseSampling) {
  std::mt19937 rng(6);
  for (int d = 1; d <= 7; ++d) {
    for (int trial = 0; trial < 5; ++trial) {
      const auto b = randomBezier<2>(rng, d);
      const Box<2> box = bounds(b);
      Box<2> sampled;
      for (int i = 0; i <= 20000; ++i) sampled.add(evaluate(b, i / 20000.0));
      for (int k = 0; k < 2; ++k) {
        // The true bounds contain every sample and exceed them by at most the sampling error
        // (|y''| <= d(d-1) * 8 with coordinates in [-2, 2], step 5e-5: error < 1e-6).
        EXPECT_LE(box.lo[k], sampled.lo[k] + 1e-15);
        EXPECT_GE(box.hi[k], sampled.hi[k] - 1e-15);
        EXPECT_GT(box.lo[k], sampled.lo[k] - 1e-6);
        EXPECT_LT(box.hi[k], sampled.hi[k] + 1e-6);
      }
    }
  }
}

TEST(Bezier, ArcLengthOfKnownCurves) {
  // A straight cubic with uneven control points: length is the chord exactly.
  const Bezier2 line{{{0, 0}, {0.1, 0}, {2.5, 0}, {3, 0}}};
  EXPECT_NEAR(arcLength(line, 1e-12), 3.0, 1e-12);
  // The parabola y = x^2 on [0, 1] as a quadratic Bezier (0,0), (0.5,0), (1,1):
  // L = sqrt(5)/2 + asinh(2)/4.
  const Bezier2 parabola{{{0, 0}, {0.5, 0}, {1, 1}}};
  const double exact = std::sqrt(5.0) / 2 + std::asinh(2.0) / 4;
  for (double tol : {1e-4, 1e-8, 1e-12}) EXPECT_NEAR(arcLength(parabola, tol), exact, tol) << "tolerance " << tol;
  // Sub-intervals add up.
  EXPECT_NEAR(arcLength(parabola, 1e-12, 0, 0.3) + arcLength(parabola, 1e-12, 0.3, 1), exact, 2e-12);
  // A cusp (control polygon folding back) still integrates: (0,0),(1,1),(0,1),(1,0) is symmetric.
  const Bezier2 cusp{{{0, 0}, {1, 1}, {0, 1}, {1, 0}}};
  EXPECT_NEAR(arcLength(cusp, 1e-10, 0, 0.5), arcLength(cusp, 1e-10, 0.5, 1), 1e-9);
}

TEST(Bezier, NearestPointAgainstDenseSearch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  for (int d = 1; d <= 6; ++d) {
    for (int trial = 0; trial < 10; ++trial) {
      const auto b = randomBezier<2>(rng, d);
      const Vec2 q{coord(rng), coord(rng)};
      const NearestPoint np = nearestPoint(b, q);
      double best = 1e300;
      for (int i = 0; i <= 20000; ++i) best = std::min(best, glm::length(evaluate(b, i / 20000.0) - q));
      EXPECT_LE(np.distance, best + 1e-12);
      EXPECT_GT(np.distance, best - 1e-6);
      EXPECT_NEAR(glm::length(evaluate(b, np.u) - q), np.distance, 1e-12);
    }
  }
}

TEST(Bernstein, RootsOfKnownPolynomials) {
  // (u - 0.2)(u - 0.5)(u - 0.9) expanded in Bernstein form via multiply of linear factors.
  auto linear = [](double r) { return Bernstein{{-r, 1 - r}}; };
  const Bernstein f = multiply(multiply(linear(0.2), linear(0.5)), linear(0.9));
  const auto r = roots(f);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0], 0.2, 1e-14);
  EXPECT_NEAR(r[1], 0.5, 1e-14);
  EXPECT_NEAR(r[2], 0.9, 1e-14);
  // Roots at the ends of [0, 1] are not in the open interval.
  EXPECT_TRUE(roots(multiply(linear(0.0), linear(1.0))).empty());
  // Identically zero gives none.
  EXPECT_TRUE(roots(Bernstein{{0, 0, 0}}).empty());
  // Two roots 1e-3 apart are both found.
  const auto dbl = roots(multiply(linear(0.3), linear(0.3 + 1e-3)));
  EXPECT_EQ(dbl.size(), 2u);
}

}  // namespace
}  // namespace continuum::core
