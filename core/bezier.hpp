// A single Bezier curve of any degree d >= 1 on the local parameter u in [0, 1], as a value type with free
// functions. Points are in world units. Dimension D is 2 or 3; the functions are explicitly instantiated in
// bezier.cpp for both. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <algorithm>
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

// ---- The arithmetic every evaluator of core and render shares (so the same points give the same bits) ----
// T is a point (Vec<D>) or a scalar Bernstein coefficient (double).

/// One level of de Casteljau's algorithm: w[j] = (1 - u) w[j] + u w[j + 1] for j + 1 < w.size() (the last
/// entry is left as it was). The one place of the formula.
template <class T>
void casteljauStep(std::span<T> w, double u) {
  for (std::size_t j = 0; j + 1 < w.size(); ++j) w[j] = (1.0 - u) * w[j] + u * w[j + 1];
}

/// de Casteljau's algorithm in place on the control points w (at least one): the point at u. w is used up.
template <class T>
T casteljauInPlace(std::span<T> w, double u) {
  for (std::size_t m = w.size(); m > 1; --m) casteljauStep(w.first(m), u);
  return w[0];
}

/// The control points of the pieces on [0, u] and [u, 1] of the curve with control points c, each
/// reparameterized to [0, 1] (left, right and c of one size; w is scratch of that size). The shared point
/// left.back() == right.front() is one value.
template <class T>
void casteljauSplit(std::span<const T> c, double u, std::span<T> w, std::span<T> left, std::span<T> right) {
  const std::size_t n = c.size();
  std::copy(c.begin(), c.end(), w.begin());
  left[0] = w[0];
  right[n - 1] = w[n - 1];
  for (std::size_t r = 1; r < n; ++r) {
    casteljauStep(w.first(n - r + 1), u);
    left[r] = w[0];
    right[n - 1 - r] = w[n - 1 - r];
  }
}

/// The hodograph in place: w[j] = d (w[j + 1] - w[j]) for j + 1 < w.size(), d = w.size() - 1 the degree.
/// Then w.first(w.size() - 1) are the control points of the derivative (the last entry is left as it was).
template <class T>
void hodographInPlace(std::span<T> w) {
  const double d = static_cast<double>(w.size() - 1);
  for (std::size_t j = 0; j + 1 < w.size(); ++j) w[j] = d * (w[j + 1] - w[j]);
}

/// One degree elevation: the control points of degree d + 1 (out, c.size() + 1 entries) of the curve with
/// control points c (degree d = c.size() - 1 >= 0). Exact up to rounding. The one place of the formula.
template <class T>
void elevateOnce(std::span<const T> c, std::span<T> out) {
  const std::size_t d = c.size() - 1;
  out[0] = c[0];
  out[d + 1] = c[d];
  for (std::size_t i = 1; i <= d; ++i) {
    const double a = static_cast<double>(i) / static_cast<double>(d + 1);
    out[i] = a * c[i - 1] + (1.0 - a) * c[i];
  }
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

/// The same curve raised to degree `degree` >= b.degree(), one elevation at a time (exact up to rounding).
template <int D>
Bezier<D> elevateTo(const Bezier<D>& b, int degree);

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

// ---- A cubic of fixed size ----

/// A cubic Bezier curve y(u) = sum_j B_j^3(u) p[j], u in [0, 1], held by value (no allocation): the
/// renderer's flattening works on these, in whatever space its points are (world units or pixels). Evaluated
/// by the same de Casteljau and hodograph arithmetic as Bezier<D>, so a CubicBezier and a Bezier of the same
/// four points give the same bits.
template <int D>
struct CubicBezier {
  std::array<Vec<D>, 4> p;

  bool operator==(const CubicBezier&) const = default;
};

using CubicBezier2 = CubicBezier<2>;
using CubicBezier3 = CubicBezier<3>;

/// Point at u, as evaluate(Bezier) does it.
template <int D>
Vec<D> evaluate(const CubicBezier<D>& c, double u) {
  std::array<Vec<D>, 4> w = c.p;
  return casteljauInPlace(std::span<Vec<D>>(w), u);
}

/// The r-th derivative (r >= 0) with respect to u, as derivative(Bezier) does it; zero when r > 3.
template <int D>
Vec<D> derivative(const CubicBezier<D>& c, double u, int r) {
  if (r > 3) return Vec<D>(0.0);
  std::array<Vec<D>, 4> w = c.p;
  std::size_t m = w.size();  // Points of the current hodograph.
  for (int i = 0; i < r; ++i, --m) hodographInPlace(std::span<Vec<D>>(w).first(m));
  return casteljauInPlace(std::span<Vec<D>>(w).first(m), u);
}

/// The curve split at u into the pieces on [0, u] and [u, 1], each reparameterized to [0, 1], as
/// split(Bezier) does it. The shared point is one value in both halves.
template <int D>
std::pair<CubicBezier<D>, CubicBezier<D>> split(const CubicBezier<D>& c, double u) {
  std::array<Vec<D>, 4> w;
  std::pair<CubicBezier<D>, CubicBezier<D>> halves;
  casteljauSplit(std::span<const Vec<D>>(c.p), u, std::span<Vec<D>>(w), std::span<Vec<D>>(halves.first.p),
                 std::span<Vec<D>>(halves.second.p));
  return halves;
}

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
