#include "core/bezier.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

#include <glm/geometric.hpp>

namespace continuum::core {
namespace {

/// Binomial coefficient as a double (exact for the degrees used here, n <= 60).
double binomial(int n, int k) {
  if (k < 0 || k > n) return 0.0;
  k = std::min(k, n - k);
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return std::round(r);
}

/// Gauss-Legendre nodes and weights on [-1, 1], 8 points.
constexpr std::array<double, 8> kGaussNodes = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                               -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                               0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kGaussWeights = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                                 0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                                 0.2223810344533745, 0.1012285362903763};

template <int D>
double gaussSpeed(const Bezier<D>& h, double a, double b) {
  const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
  double sum = 0.0;
  for (size_t i = 0; i < kGaussNodes.size(); ++i)
    sum += kGaussWeights[i] * glm::length(evaluate(h, mid + half * kGaussNodes[i]));
  return sum * half;
}

template <int D>
double adaptiveLength(const Bezier<D>& h, double a, double b, double whole, double tolerance, int depth) {
  const double mid = 0.5 * (a + b);
  const double left = gaussSpeed(h, a, mid), right = gaussSpeed(h, mid, b);
  // The 8-point rule converges very fast on smooth pieces; the difference between one and two panels
  // bounds the error of the two-panel sum by a wide margin.
  if (depth >= 40 || std::abs(left + right - whole) <= tolerance) return left + right;
  return adaptiveLength(h, a, mid, left, 0.5 * tolerance, depth + 1) +
         adaptiveLength(h, mid, b, right, 0.5 * tolerance, depth + 1);
}

/// Splits scalar Bernstein coefficients at u = 1/2 (de Casteljau).
void splitHalf(const std::vector<double>& c, std::vector<double>& left, std::vector<double>& right) {
  std::vector<double> w(c.size());
  left.resize(c.size());
  right.resize(c.size());
  casteljauSplit(std::span<const double>(c), 0.5, std::span<double>(w), std::span<double>(left),
                 std::span<double>(right));
}

double evaluateCoefficients(const std::vector<double>& c, double u) {
  std::vector<double> w(c);
  return casteljauInPlace(std::span<double>(w), u);
}

/// The coefficients (points or scalars) raised to degree `degree` >= c.size() - 1, one elevation at a time.
template <class T>
std::vector<T> elevatedTo(const std::vector<T>& c, int degree) {
  assert(degree + 1 >= static_cast<int>(c.size()));
  std::vector<T> e = c;
  std::vector<T> next;
  while (static_cast<int>(e.size()) < degree + 1) {
    next.resize(e.size() + 1);
    elevateOnce(std::span<const T>(e), std::span<T>(next));
    std::swap(e, next);
  }
  return e;
}

int signOf(double v, double zero) {
  return v > zero ? 1 : (v < -zero ? -1 : 0);
}

/// Root of a Bernstein polynomial on its local [0, 1] known to have exactly one sign change between the
/// ends, by the Illinois variant of regula falsi (bracketing, so it cannot leave the interval).
double bracketedRoot(const std::vector<double>& c) {
  double a = 0.0, b = 1.0, fa = c.front(), fb = c.back();
  int side = 0;
  for (int it = 0; it < 200 && b - a > 1e-17; ++it) {
    const double m = std::clamp((a * fb - b * fa) / (fb - fa), a, b);
    const double fm = evaluateCoefficients(c, m);
    if (fm == 0.0) return m;
    if ((fm > 0) == (fa > 0)) {
      a = m;
      fa = fm;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = m;
      fb = fm;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
    if (it > 60) {  // Fall back to bisection steps if regula falsi stalls.
      const double h = 0.5 * (a + b), fh = evaluateCoefficients(c, h);
      if (fh == 0.0) return h;
      if ((fh > 0) == (fa > 0)) {
        a = h;
        fa = fh;
      } else {
        b = h;
        fb = fh;
      }
    }
  }
  return 0.5 * (a + b);
}

void rootsRecursive(const std::vector<double>& c, double a, double b, double zero, int depth,
                    std::vector<double>& out) {
  int changes = 0, last = 0;
  bool allZero = true;
  for (double v : c) {
    const int s = signOf(v, zero);
    if (s == 0) continue;
    allZero = false;
    if (last != 0 && s != last) ++changes;
    last = s;
  }
  if (allZero || changes == 0) return;  // Negligible here, or no root (convex hull property).
  const int s0 = signOf(c.front(), zero), s1 = signOf(c.back(), zero);
  if (changes == 1 && s0 != 0 && s1 != 0 && s0 != s1) {
    out.push_back(a + (b - a) * bracketedRoot(c));
    return;
  }
  if (depth >= 48 || b - a < 1e-14) {
    out.push_back(0.5 * (a + b));
    return;
  }
  std::vector<double> left, right;
  splitHalf(c, left, right);
  const double mid = 0.5 * (a + b);
  // A root exactly at the split point shows as a zero end coefficient in both halves; record it here (the
  // halves may find it again near their boundary; the caller removes duplicates).
  if (signOf(left.back(), zero) == 0) out.push_back(mid);
  rootsRecursive(left, a, mid, zero, depth + 1, out);
  rootsRecursive(right, mid, b, zero, depth + 1, out);
}

}  // namespace

// ---- Curves ----

template <int D>
Vec<D> evaluate(const Bezier<D>& b, double u) {
  assert(!b.p.empty());
  const size_t n = b.p.size();
  if (n <= kStackPoints) {
    StackPoints<D> w;
    std::copy(b.p.begin(), b.p.end(), w.begin());
    return casteljauInPlace(std::span<Vec<D>>(w).first(n), u);
  }
  std::vector<Vec<D>> w(b.p);
  return casteljauInPlace(std::span<Vec<D>>(w), u);
}

template <int D>
Bezier<D> hodograph(const Bezier<D>& b) {
  const int d = b.degree();
  if (d <= 0) return Bezier<D>{{Vec<D>(0.0)}};
  Bezier<D> h = b;
  hodographInPlace(std::span<Vec<D>>(h.p));
  h.p.pop_back();
  return h;
}

template <int D>
Vec<D> derivative(const Bezier<D>& b, double u, int r) {
  assert(r >= 0);
  if (r > b.degree()) return Vec<D>(0.0);
  const size_t n = b.p.size();
  if (n <= kStackPoints) {
    // The hodograph r times and de Casteljau in place, in the same order of operations as hodograph() and
    // evaluate() (so the same bits), without allocating: curvature plots and combs call this per sample.
    StackPoints<D> w;
    std::copy(b.p.begin(), b.p.end(), w.begin());
    size_t m = n;  // Points of the current hodograph.
    for (int i = 0; i < r; ++i, --m) hodographInPlace(std::span<Vec<D>>(w).first(m));
    return casteljauInPlace(std::span<Vec<D>>(w).first(m), u);
  }
  Bezier<D> h = b;
  for (int i = 0; i < r; ++i) h = hodograph(h);
  return evaluate(h, u);
}

template <int D>
std::pair<Bezier<D>, Bezier<D>> split(const Bezier<D>& b, double u) {
  const size_t n = b.p.size();
  std::vector<Vec<D>> w(n);
  Bezier<D> left, right;
  left.p.resize(n);
  right.p.resize(n);
  casteljauSplit(std::span<const Vec<D>>(b.p), u, std::span<Vec<D>>(w), std::span<Vec<D>>(left.p),
                 std::span<Vec<D>>(right.p));
  return {std::move(left), std::move(right)};
}

template <int D>
Bezier<D> portion(const Bezier<D>& b, double u0, double u1) {
  assert(u0 < u1);
  Bezier<D> head = split(b, u1).first;
  return split(head, u0 / u1).second;
}

template <int D>
Bezier<D> elevateTo(const Bezier<D>& b, int degree) {
  return Bezier<D>{elevatedTo(b.p, degree)};
}

template <int D>
Box<D> controlBounds(const Bezier<D>& b) {
  Box<D> box;
  for (const auto& q : b.p) box.add(q);
  return box;
}

template <int D>
Box<D> bounds(const Bezier<D>& b) {
  Box<D> box;
  box.add(b.p.front());
  box.add(b.p.back());
  if (b.degree() < 2) return box;
  const Bezier<D> h = hodograph(b);
  for (int k = 0; k < D; ++k)
    for (double u : roots(coordinate(h, k))) box.add(evaluate(b, u));
  return box;
}

template <int D>
double arcLength(const Bezier<D>& b, double tolerance, double u0, double u1) {
  assert(tolerance > 0.0);
  const Bezier<D> h = hodograph(b);
  return adaptiveLength(h, u0, u1, gaussSpeed(h, u0, u1), tolerance, 0);
}

template <int D>
NearestPoint nearestPoint(const Bezier<D>& b, const Vec<D>& q) {
  NearestPoint best{0.0, glm::length(b.p.front() - q)};
  const double endDistance = glm::length(b.p.back() - q);
  if (endDistance < best.distance) best = {1.0, endDistance};
  if (b.degree() < 1) return best;
  Bezier<D> shifted = b;
  for (auto& p : shifted.p) p -= q;
  for (double u : roots(dot(shifted, hodograph(b)))) {
    const double dist = glm::length(evaluate(b, u) - q);
    if (dist < best.distance) best = {u, dist};
  }
  return best;
}

// ---- Scalar Bernstein polynomials ----

double evaluate(const Bernstein& f, double u) {
  return evaluateCoefficients(f.c, u);
}

Bernstein derivative(const Bernstein& f) {
  const int n = f.degree();
  if (n <= 0) return Bernstein{{0.0}};
  Bernstein g = f;
  hodographInPlace(std::span<double>(g.c));
  g.c.pop_back();
  return g;
}

Bernstein multiply(const Bernstein& f, const Bernstein& g) {
  const int m = f.degree(), n = g.degree();
  Bernstein h;
  h.c.assign(m + n + 1, 0.0);
  for (int i = 0; i <= m; ++i) {
    const double bi = binomial(m, i) * f.c[i];
    for (int j = 0; j <= n; ++j) h.c[i + j] += bi * binomial(n, j) * g.c[j];
  }
  for (int k = 0; k <= m + n; ++k) h.c[k] /= binomial(m + n, k);
  return h;
}

Bernstein elevateTo(const Bernstein& f, int degree) {
  return Bernstein{elevatedTo(f.c, degree)};
}

Bernstein addScaled(const Bernstein& f, double s, const Bernstein& g) {
  const int n = std::max(f.degree(), g.degree());
  Bernstein a = elevateTo(f, n), b = elevateTo(g, n);
  for (int j = 0; j <= n; ++j) a.c[j] += s * b.c[j];
  return a;
}

template <int D>
Bernstein coordinate(const Bezier<D>& b, int k) {
  Bernstein f;
  f.c.reserve(b.p.size());
  for (const auto& p : b.p) f.c.push_back(p[k]);
  return f;
}

template <int D>
Bernstein dot(const Bezier<D>& a, const Bezier<D>& b) {
  Bernstein sum = multiply(coordinate(a, 0), coordinate(b, 0));
  for (int k = 1; k < D; ++k) sum = addScaled(sum, 1.0, multiply(coordinate(a, k), coordinate(b, k)));
  return sum;
}

std::vector<double> roots(const Bernstein& f, double zeroTolerance) {
  std::vector<double> c = f.c;
  double scale = 0.0;
  for (double v : c) scale = std::max(scale, std::abs(v));
  if (scale == 0.0 || scale <= zeroTolerance) return {};
  const double zero = std::max(zeroTolerance, 1e-15 * scale);
  // Deflate roots exactly at the ends, which lie outside the open interval: f = u g or f = (1 - u) g.
  while (c.size() > 1 && std::abs(c.front()) <= zero) {
    const int n = static_cast<int>(c.size()) - 1;
    std::vector<double> g(n);
    for (int j = 1; j <= n; ++j) g[j - 1] = c[j] * n / j;
    c = std::move(g);
  }
  while (c.size() > 1 && std::abs(c.back()) <= zero) {
    const int n = static_cast<int>(c.size()) - 1;
    std::vector<double> g(n);
    for (int j = 0; j < n; ++j) g[j] = c[j] * n / (n - j);
    c = std::move(g);
  }
  std::vector<double> out;
  if (c.size() < 2) return out;
  rootsRecursive(c, 0.0, 1.0, zero, 0, out);
  std::sort(out.begin(), out.end());
  std::vector<double> unique;
  for (double r : out) {
    if (r <= 0.0 || r >= 1.0) continue;
    if (unique.empty() || r - unique.back() > 1e-12) unique.push_back(r);
  }
  return unique;
}

#define CONTINUUM_INSTANTIATE_BEZIER(D)                                     \
  template Vec<D> evaluate(const Bezier<D>&, double);                       \
  template Bezier<D> hodograph(const Bezier<D>&);                           \
  template Vec<D> derivative(const Bezier<D>&, double, int);                \
  template std::pair<Bezier<D>, Bezier<D>> split(const Bezier<D>&, double); \
  template Bezier<D> portion(const Bezier<D>&, double, double);             \
  template Bezier<D> elevateTo(const Bezier<D>&, int);                      \
  template Box<D> bounds(const Bezier<D>&);                                 \
  template Box<D> controlBounds(const Bezier<D>&);                          \
  template double arcLength(const Bezier<D>&, double, double, double);      \
  template NearestPoint nearestPoint(const Bezier<D>&, const Vec<D>&);      \
  template Bernstein coordinate(const Bezier<D>&, int);                     \
  template Bernstein dot(const Bezier<D>&, const Bezier<D>&);

CONTINUUM_INSTANTIATE_BEZIER(2)
CONTINUUM_INSTANTIATE_BEZIER(3)

}  // namespace continuum::core
