// A single Bezier curve of any degree d >= 1 on the local parameter u in [0, 1], as a value type with free
// functions. Points are in world units. Dimension D is 2 or 3; the functions are explicitly instantiated in
// bezier.cpp for both. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "core/types.hpp"

namespace continuum::core {

/// Bezier curve y(u) = sum_j B_j^d(u) p[j], u in [0, 1]. Degree is p.size() - 1; a "curve" of degree 0
/// (one point) appears only as a high-order hodograph.
template <int D>
struct Bezier {
  std::vector<Vec<D>> p;

  int degree() const { return static_cast<int>(p.size()) - 1; }
  bool operator==(const Bezier&) const = default;
};

using Bezier2 = Bezier<2>;
using Bezier3 = Bezier<3>;

/// Control points held on the stack: curves of up to kStackPoints points are evaluated without allocating.
inline constexpr std::size_t kStackPoints = 16;
template <int D>
using StackPoints = std::array<Vec<D>, kStackPoints>;

/// de Casteljau's algorithm on the first m points of w (1 <= m <= kStackPoints), in place: the point at u.
/// The one order of operations evaluate(), derivative() and the curvature code share (so the same bits).
template <int D>
Vec<D> casteljauInPlace(StackPoints<D>& w, std::size_t m, double u) {
  for (std::size_t k = 1; k < m; ++k)
    for (std::size_t j = 0; j + k < m; ++j) w[j] = (1.0 - u) * w[j] + u * w[j + 1];
  return w[0];
}

/// Point at u by de Casteljau's algorithm (numerically stable for u in [0, 1]).
template <int D>
Vec<D> evaluate(const Bezier<D>& b, double u);

/// The hodograph: the derivative curve y'(u), of degree d - 1 (a degree-0 curve's is {0}).
template <int D>
Bezier<D> hodograph(const Bezier<D>& b);

/// The r-th derivative y^(r)(u) with respect to u; zero when r > d. r = 0 is the point.
template <int D>
Vec<D> derivative(const Bezier<D>& b, double u, int r);

/// The curve split at u into the pieces on [0, u] and [u, 1], each reparameterized to [0, 1]. The shared
/// point is bit-identical in both halves.
template <int D>
std::pair<Bezier<D>, Bezier<D>> split(const Bezier<D>& b, double u);

/// The piece on [u0, u1] (u0 < u1) reparameterized to [0, 1].
template <int D>
Bezier<D> portion(const Bezier<D>& b, double u0, double u1);

/// The same curve of degree d + 1 (exact up to rounding).
template <int D>
Bezier<D> elevate(const Bezier<D>& b);

/// Tight axis-aligned bounds of the curve (not of its control polygon): the end points and the interior
/// extrema of each coordinate, found as roots of the hodograph.
template <int D>
Box<D> bounds(const Bezier<D>& b);

/// Bounds of the control points (contains the curve).
template <int D>
Box<D> controlBounds(const Bezier<D>& b);

/// Arc length of the curve on [u0, u1], to an absolute error below `tolerance` (world units) by adaptive
/// Gauss-Legendre quadrature. tolerance > 0.
template <int D>
double arcLength(const Bezier<D>& b, double tolerance, double u0 = 0.0, double u1 = 1.0);

/// Closest point of the curve to q (world units): all interior stationary points of |y(u) - q|^2 are found
/// as roots of the polynomial (y - q) . y' in Bernstein form, then compared with both ends.
struct NearestPoint {
  double u = 0.0;
  double distance = 0.0;
};
template <int D>
NearestPoint nearestPoint(const Bezier<D>& b, const Vec<D>& q);

// ---- Scalar polynomials in Bernstein form on [0, 1], used by the geometric queries above. ----

/// f(u) = sum_j B_j^n(u) c[j].
struct Bernstein {
  std::vector<double> c;

  int degree() const { return static_cast<int>(c.size()) - 1; }
};

double evaluate(const Bernstein& f, double u);
Bernstein derivative(const Bernstein& f);
Bernstein multiply(const Bernstein& f, const Bernstein& g);
/// f raised to degree `degree` >= f.degree() (the same polynomial).
Bernstein elevateTo(const Bernstein& f, int degree);
/// f + s * g, at the larger degree.
Bernstein addScaled(const Bernstein& f, double s, const Bernstein& g);
/// Coordinate k of a curve as a scalar polynomial.
template <int D>
Bernstein coordinate(const Bezier<D>& b, int k);
/// The dot product of two curves as a polynomial of degree da + db.
template <int D>
Bernstein dot(const Bezier<D>& a, const Bezier<D>& b);

/// Roots of f in the open interval (0, 1), ascending, each to about 1e-15 in u (simple roots; a cluster
/// or multiple root is reported once, to about 1e-14). Coefficients of magnitude <= zeroTolerance (an
/// absolute threshold the caller derives from its scale; at least 1e-15 x the largest coefficient) count as
/// zero, so a polynomial that vanishes identically up to rounding gives no roots. Roots at u = 0 or 1 are
/// deflated away.
std::vector<double> roots(const Bernstein& f, double zeroTolerance = 0.0);

}  // namespace continuum::core
