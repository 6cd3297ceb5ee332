// Bezier curves: evaluation against the Bernstein sum, derivatives against MATH.md §2 and finite
// differences, split / elevation / bounds / arc length / nearest point against independent computations.
#include <gtest/gtest.h>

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
  std::mt19937 rng(5);
  for (int d = 1; d <= 10; ++d) {
    const auto b = randomBezier<3>(rng, d);
    auto e = elevate(b);
    ASSERT_EQ(e.degree(), d + 1);
    auto e2 = elevate(e);
    for (int i = 0; i <= 200; ++i) {
      const double u = i / 200.0;
      EXPECT_LT(glm::length(evaluate(e, u) - evaluate(b, u)), 1e-13);
      EXPECT_LT(glm::length(evaluate(e2, u) - evaluate(b, u)), 1e-13);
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
