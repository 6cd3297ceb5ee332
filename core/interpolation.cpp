#include "core/interpolation.hpp"

#include <cassert>
#include <cmath>
#include <string>

namespace continuum::core {
namespace {

template <int D>
bool finite(const Vec<D>& v) {
  for (int k = 0; k < D; ++k)
    if (!std::isfinite(v[k])) return false;
  return true;
}

/// One row of the tridiagonal system for the velocities: lower * m_{i-1} + diag * m_i + upper * m_{i+1} = rhs.
template <int D>
struct Row {
  double lower = 0.0, diag = 1.0, upper = 0.0;
  Vec<D> rhs{0.0};
};

/// Derivative at t of the parabola through (t0, k0), (t1, k1), (t2, k2), by divided differences.
template <int D>
Vec<D> parabolaVelocity(double t0, double t1, double t2, const Vec<D>& k0, const Vec<D>& k1, const Vec<D>& k2,
                        double t) {
  const Vec<D> s0 = (k1 - k0) / (t1 - t0), s1 = (k2 - k1) / (t2 - t1);
  const Vec<D> f012 = (s1 - s0) / (t2 - t0);
  return s0 + f012 * (2.0 * t - t0 - t1);
}

/// The first row (start of an open curve) for condition c; n is the number of segments.
template <int D>
Row<D> startRow(const EndSpec<D>& e, std::span<const Vec<D>> k, std::span<const double> t) {
  const int n = static_cast<int>(k.size()) - 1;
  EndCondition c = e.condition;
  if (n == 1 && c != EndCondition::Clamped) c = EndCondition::Natural;  // MATH.md §5: 2-point conventions.
  const double d0 = t[1] - t[0];
  const Vec<D> s0 = (k[1] - k[0]) / d0;
  switch (c) {
    case EndCondition::Clamped:
      return {0.0, 1.0, 0.0, *e.tangent};
    case EndCondition::Natural:  // x''(t0) = 0  <=>  2 m0 + m1 = 3 s0.
      return {0.0, 2.0, 1.0, 3.0 * s0};
    case EndCondition::Bessel:
      return {0.0, 1.0, 0.0, parabolaVelocity(t[0], t[1], t[2], k[0], k[1], k[2], t[0])};
    case EndCondition::Quadratic:  // x''' = 0 on the first segment  <=>  m0 + m1 = 2 s0.
      return {0.0, 1.0, 1.0, 2.0 * s0};
    case EndCondition::NotAKnot: {
      // x''' continuous at t1, with m2 eliminated through the C² row at t1.
      const double d1 = t[2] - t[1];
      const Vec<D> s1 = (k[2] - k[1]) / d1;
      return {0.0, d1, d0 + d1, (d1 * (3.0 * d0 + 2.0 * d1) * s0 + d0 * d0 * s1) / (d0 + d1)};
    }
  }
  return {};
}

/// The last row (end of an open curve), the mirror image of startRow.
template <int D>
Row<D> endRow(const EndSpec<D>& e, std::span<const Vec<D>> k, std::span<const double> t) {
  const int n = static_cast<int>(k.size()) - 1;
  EndCondition c = e.condition;
  if (n == 1 && c != EndCondition::Clamped) c = EndCondition::Natural;
  const double dl = t[n] - t[n - 1];
  const Vec<D> sl = (k[n] - k[n - 1]) / dl;
  switch (c) {
    case EndCondition::Clamped:
      return {0.0, 1.0, 0.0, *e.tangent};
    case EndCondition::Natural:  // x''(tn) = 0  <=>  m_{n-1} + 2 m_n = 3 s_{n-1}.
      return {1.0, 2.0, 0.0, 3.0 * sl};
    case EndCondition::Bessel:
      return {0.0, 1.0, 0.0, parabolaVelocity(t[n - 2], t[n - 1], t[n], k[n - 2], k[n - 1], k[n], t[n])};
    case EndCondition::Quadratic:
      return {1.0, 1.0, 0.0, 2.0 * sl};
    case EndCondition::NotAKnot: {
      const double dp = t[n - 1] - t[n - 2];
      const Vec<D> sp = (k[n - 1] - k[n - 2]) / dp;
      return {dp + dl, dp, 0.0, (dl * dl * sp + (2.0 * dp + 3.0 * dl) * dp * sl) / (dp + dl)};
    }
  }
  return {};
}

/// Writes the Bezier points of segment i from the knots and the velocities at its ends.
template <int D>
inline void writeSegment(std::span<Vec<D>> out, int i, const Vec<D>& k0, const Vec<D>& k1, double delta,
                         const Vec<D>& m0, const Vec<D>& m1) {
  out[3 * i] = k0;
  out[3 * i + 1] = k0 + (delta / 3.0) * m0;
  out[3 * i + 2] = k1 - (delta / 3.0) * m1;
}

template <int D>
void solveOpen(std::span<const Vec<D>> k, std::span<const double> t, const EndSpec<D>& start, const EndSpec<D>& end,
               InterpolationWorkspace<D>& w, std::span<Vec<D>> out) {
  const int n = static_cast<int>(k.size()) - 1;
  auto& cp = w.cprime;
  auto& dp = w.rhs;
  auto& m = w.velocity;
  cp.resize(n + 1);
  dp.resize(n + 1);
  m.resize(n + 1);
  if (n == 2 && start.condition == EndCondition::NotAKnot && end.condition == EndCondition::NotAKnot) {
    // Singular system; by convention (as scipy) the parabola through the three points.
    for (int i = 0; i <= 2; ++i) m[i] = parabolaVelocity(t[0], t[1], t[2], k[0], k[1], k[2], t[i]);
  } else {
    // Forward sweep of the Thomas algorithm; interior rows are strictly diagonally dominant.
    const Row<D> first = startRow(start, k, t);
    cp[0] = first.upper / first.diag;
    dp[0] = first.rhs / first.diag;
    double dPrev = t[1] - t[0];
    Vec<D> sPrev = (k[1] - k[0]) / dPrev;
    for (int i = 1; i < n; ++i) {
      const double d = t[i + 1] - t[i];
      const Vec<D> s = (k[i + 1] - k[i]) / d;
      // C² at t_i: Delta_i m_{i-1} + 2 (Delta_{i-1} + Delta_i) m_i + Delta_{i-1} m_{i+1} = 3 (Delta_i s_{i-1} + Delta_{i-1} s_i).
      const double lower = d, diag = 2.0 * (dPrev + d), upper = dPrev;
      const double denom = diag - lower * cp[i - 1];
      cp[i] = upper / denom;
      dp[i] = (3.0 * (d * sPrev + dPrev * s) - lower * dp[i - 1]) / denom;
      dPrev = d;
      sPrev = s;
    }
    const Row<D> last = endRow(end, k, t);
    const double denom = last.diag - last.lower * cp[n - 1];
    m[n] = (last.rhs - last.lower * dp[n - 1]) / denom;
    for (int i = n - 1; i >= 0; --i) m[i] = dp[i] - cp[i] * m[i + 1];
  }
  for (int i = 0; i < n; ++i) writeSegment(out, i, k[i], k[i + 1], t[i + 1] - t[i], m[i], m[i + 1]);
  out[3 * n] = k[n];
}

template <int D>
void solveClosed(std::span<const Vec<D>> k, std::span<const double> t, InterpolationWorkspace<D>& w,
                 std::span<Vec<D>> out) {
  const int n = static_cast<int>(k.size());  // Segments = points.
  auto delta = [&](int i) { return t[i + 1] - t[i]; };
  auto slope = [&](int i) { return (k[(i + 1) % n] - k[i]) / delta(i); };
  // Row i: Delta_i m_{i-1} + 2 (Delta_{i-1} + Delta_i) m_i + Delta_{i-1} m_{i+1} = rhs_i, indices mod n.
  // Cyclic: A[0][n-1] = beta = Delta_0, A[n-1][0] = alpha = Delta_{n-2}. Sherman-Morrison: solve the
  // tridiagonal T (diagonal corrected by gamma) for the right-hand side and for u = (gamma, 0, ..., alpha).
  const double beta = delta(0), alpha = delta(n - 2);
  const double diag0 = 2.0 * (delta(n - 1) + delta(0));
  const double gamma = -diag0;
  auto& cp = w.cprime;
  auto& dp = w.rhs;
  auto& z = w.diag;
  auto& x = w.velocity;
  cp.resize(n);
  dp.resize(n);
  z.resize(n);
  x.resize(n);
  double zPrev = 0.0;
  for (int i = 0; i < n; ++i) {
    const int ip = (i + n - 1) % n;
    const double dPrev = delta(ip), d = delta(i);
    const double lower = i == 0 ? 0.0 : d, upper = i == n - 1 ? 0.0 : dPrev;
    double diag = 2.0 * (dPrev + d);
    if (i == 0) diag -= gamma;
    if (i == n - 1) diag -= alpha * beta / gamma;
    const Vec<D> rhs = 3.0 * (d * slope(ip) + dPrev * slope(i));
    const double u = i == 0 ? gamma : (i == n - 1 ? alpha : 0.0);
    const double denom = diag - (i == 0 ? 0.0 : lower * cp[i - 1]);
    cp[i] = upper / denom;
    dp[i] = (rhs - (i == 0 ? Vec<D>(0.0) : lower * dp[i - 1])) / denom;
    z[i] = (u - (i == 0 ? 0.0 : lower * zPrev)) / denom;
    zPrev = z[i];
  }
  x[n - 1] = dp[n - 1];
  for (int i = n - 2; i >= 0; --i) {
    x[i] = dp[i] - cp[i] * x[i + 1];
    z[i] = z[i] - cp[i] * z[i + 1];
  }
  const Vec<D> factor = (x[0] + (beta / gamma) * x[n - 1]) / (1.0 + z[0] + (beta / gamma) * z[n - 1]);
  for (int i = 0; i < n; ++i) x[i] -= z[i] * factor;
  for (int i = 0; i < n; ++i) writeSegment(out, i, k[i], k[(i + 1) % n], delta(i), x[i], x[(i + 1) % n]);
  out[3 * n] = k[0];
}

}  // namespace

template <int D>
void interpolateCubicInto(std::span<const Vec<D>> points, std::span<const double> knots, const EndSpec<D>& start,
                          const EndSpec<D>& end, bool closed, InterpolationWorkspace<D>& work, std::span<Vec<D>> out) {
  if (closed) {
    solveClosed(points, knots, work, out);
  } else {
    solveOpen(points, knots, start, end, work, out);
  }
}

template <int D>
Result<CubicSpline<D>> interpolateCubic(std::span<const Vec<D>> points, std::span<const double> knots,
                                        const EndSpec<D>& start, const EndSpec<D>& end, bool closed) {
  const size_t m = points.size();
  if (closed && m < 3) return Error{"a closed curve needs at least 3 points, got " + std::to_string(m)};
  if (!closed && m < 2) return Error{"at least 2 points are needed, got " + std::to_string(m)};
  const size_t expected = closed ? m + 1 : m;
  if (knots.size() != expected)
    return Error{"knots has " + std::to_string(knots.size()) + " entries; " + std::to_string(m) +
                 (closed ? " points of a closed curve need " : " points need ") + std::to_string(expected)};
  for (size_t i = 0; i < m; ++i)
    if (!finite(points[i])) return Error{"point " + std::to_string(i) + " is not finite"};
  for (size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) return Error{"knot " + std::to_string(i) + " is not finite"};
    if (i > 0 && !(knots[i] > knots[i - 1]))
      return Error{"knots must increase strictly: knot " + std::to_string(i) + " is not greater than knot " +
                   std::to_string(i - 1)};
  }
  if (!closed) {
    const EndSpec<D>* ends[2] = {&start, &end};
    const char* names[2] = {"start", "end"};
    for (int e = 0; e < 2; ++e) {
      if (ends[e]->condition != EndCondition::Clamped) continue;
      if (!ends[e]->tangent) return Error{std::string("a clamped ") + names[e] + " needs " + names[e] + "_tangent"};
      if (!finite(*ends[e]->tangent)) return Error{std::string(names[e]) + "_tangent is not finite"};
    }
  }
  CubicSpline<D> c;
  c.knots.assign(knots.begin(), knots.end());
  c.closed = closed;
  const int n = static_cast<int>(knots.size()) - 1;
  c.points.resize(3 * n + 1);
  InterpolationWorkspace<D> work;
  interpolateCubicInto(points, knots, start, end, closed, work, std::span<Vec<D>>(c.points));
  for (const auto& p : c.points)
    if (!finite(p)) return Error{"the interpolation overflowed (input too large or too badly spaced)"};
  return c;
}

template <int D>
BezierSpline<D> toBezierSpline(const CubicSpline<D>& c) {
  return fromControlPoints<D>(3, std::span<const Vec<D>>(c.points), c.knots, c.closed);
}

#define CONTINUUM_INSTANTIATE_INTERPOLATION(D)                                                                   \
  template Result<CubicSpline<D>> interpolateCubic(std::span<const Vec<D>>, std::span<const double>,              \
                                                   const EndSpec<D>&, const EndSpec<D>&, bool);                  \
  template void interpolateCubicInto(std::span<const Vec<D>>, std::span<const double>, const EndSpec<D>&,         \
                                     const EndSpec<D>&, bool, InterpolationWorkspace<D>&, std::span<Vec<D>>);    \
  template BezierSpline<D> toBezierSpline(const CubicSpline<D>&);

CONTINUUM_INSTANTIATE_INTERPOLATION(2)
CONTINUUM_INSTANTIATE_INTERPOLATION(3)

}  // namespace continuum::core
