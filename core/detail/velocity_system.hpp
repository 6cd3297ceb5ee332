// Internal to core/interpolation.cpp and core/incremental_spline.cpp: the rows of the C² velocity system
// (MATH.md §5) in terms of the intervals Delta_i, and a Thomas sweep over any range of rows. Not a public
// header. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include "core/interpolation.hpp"

namespace continuum::core::detail {

/// lower * m_{i-1} + diag * m_i + upper * m_{i+1} = rhs.
template <int D>
struct Row {
  double lower = 0.0, diag = 1.0, upper = 0.0;
  Vec<D> rhs{0.0};
};

/// The C² condition at an interior knot i: Delta_i m_{i-1} + 2 (Delta_{i-1} + Delta_i) m_i + Delta_{i-1} m_{i+1}
/// = 3 (Delta_i s_{i-1} + Delta_{i-1} s_i), s_i = (k_{i+1} - k_i) / Delta_i.
template <int D>
inline Row<D> interiorRow(const Vec<D>& kPrev, const Vec<D>& k, const Vec<D>& kNext, double dPrev, double d) {
  const Vec<D> sPrev = (k - kPrev) / dPrev, s = (kNext - k) / d;
  return {d, 2.0 * (dPrev + d), dPrev, 3.0 * (d * sPrev + dPrev * s)};
}

/// Derivative at t of the parabola through (t0, k0), (t1, k1), (t2, k2), by divided differences.
template <int D>
inline Vec<D> parabolaVelocity(double t0, double t1, double t2, const Vec<D>& k0, const Vec<D>& k1, const Vec<D>& k2,
                               double t) {
  const Vec<D> s0 = (k1 - k0) / (t1 - t0), s1 = (k2 - k1) / (t2 - t1);
  return s0 + (s1 - s0) / (t2 - t0) * (2.0 * t - t0 - t1);
}

/// The end condition as used with n segments: with one segment every end that is not clamped acts as
/// natural (MATH.md §5: the straight segment, or the Hermite cubic when both are clamped).
inline EndCondition effectiveCondition(EndCondition c, int n) {
  return n == 1 && c != EndCondition::Clamped ? EndCondition::Natural : c;
}

/// Row 0 of an open curve. k has n + 1 points, delta n entries.
template <int D>
Row<D> startRow(const EndSpec<D>& e, const Vec<D>* k, const double* delta, int n) {
  const double d0 = delta[0];
  const Vec<D> s0 = (k[1] - k[0]) / d0;
  switch (effectiveCondition(e.condition, n)) {
    case EndCondition::Clamped:
      return {0.0, 1.0, 0.0, *e.tangent};
    case EndCondition::Natural:  // x''(t0) = 0  <=>  2 m0 + m1 = 3 s0.
      return {0.0, 2.0, 1.0, 3.0 * s0};
    case EndCondition::Bessel:
      return {0.0, 1.0, 0.0, parabolaVelocity(0.0, d0, d0 + delta[1], k[0], k[1], k[2], 0.0)};
    case EndCondition::Quadratic:  // x''' = 0 on the first segment  <=>  m0 + m1 = 2 s0.
      return {0.0, 1.0, 1.0, 2.0 * s0};
    case EndCondition::NotAKnot: {
      // x''' continuous at t1, with m2 eliminated through the C² row at t1.
      const double d1 = delta[1];
      const Vec<D> s1 = (k[2] - k[1]) / d1;
      return {0.0, d1, d0 + d1, (d1 * (3.0 * d0 + 2.0 * d1) * s0 + d0 * d0 * s1) / (d0 + d1)};
    }
  }
  return {};
}

/// Row n of an open curve, the mirror image of startRow.
template <int D>
Row<D> endRow(const EndSpec<D>& e, const Vec<D>* k, const double* delta, int n) {
  const double dl = delta[n - 1];
  const Vec<D> sl = (k[n] - k[n - 1]) / dl;
  switch (effectiveCondition(e.condition, n)) {
    case EndCondition::Clamped:
      return {0.0, 1.0, 0.0, *e.tangent};
    case EndCondition::Natural:  // x''(tn) = 0  <=>  m_{n-1} + 2 m_n = 3 s_{n-1}.
      return {1.0, 2.0, 0.0, 3.0 * sl};
    case EndCondition::Bessel: {
      const double dp = delta[n - 2];
      return {0.0, 1.0, 0.0, parabolaVelocity(0.0, dp, dp + dl, k[n - 2], k[n - 1], k[n], dp + dl)};
    }
    case EndCondition::Quadratic:
      return {1.0, 1.0, 0.0, 2.0 * sl};
    case EndCondition::NotAKnot: {
      const double dp = delta[n - 2];
      const Vec<D> sp = (k[n - 1] - k[n - 2]) / dp;
      return {dp + dl, dp, 0.0, (dl * dl * sp + (2.0 * dp + 3.0 * dl) * dp * sl) / (dp + dl)};
    }
  }
  return {};
}

/// Row i of an open curve (0 <= i <= n).
template <int D>
inline Row<D> openRow(const Vec<D>* k, const double* delta, int n, const EndSpec<D>& start, const EndSpec<D>& end,
                      int i) {
  if (i == 0) return startRow(start, k, delta, n);
  if (i == n) return endRow(end, k, delta, n);
  return interiorRow(k[i - 1], k[i], k[i + 1], delta[i - 1], delta[i]);
}

/// Thomas sweep over rows lo..hi. row(i) gives row i; m(i) is a reference to the unknown m_i. The values
/// m(lo - 1) and m(hi + 1) are read when rows lo / hi reference them (a window with fixed ends); for a
/// whole open system the end rows have lower = 0 / upper = 0 and nothing outside is read. cp and dp hold
/// at least hi - lo + 1 entries.
template <int D, class RowFn, class MFn>
void thomasSweep(RowFn&& row, MFn&& m, int lo, int hi, double* cp, Vec<D>* dp) {
  for (int i = lo; i <= hi; ++i) {
    Row<D> r = row(i);
    if (i == lo && r.lower != 0.0) r.rhs -= r.lower * m(lo - 1);
    if (i == hi && r.upper != 0.0) r.rhs -= r.upper * m(hi + 1);
    const int j = i - lo;
    const double lower = i == lo ? 0.0 : r.lower;
    const double denom = r.diag - (j > 0 ? lower * cp[j - 1] : 0.0);
    cp[j] = i == hi ? 0.0 : r.upper / denom;
    dp[j] = (r.rhs - (j > 0 ? lower * dp[j - 1] : Vec<D>(0.0))) / denom;
  }
  m(hi) = dp[hi - lo];
  for (int i = hi - 1; i >= lo; --i) m(i) = dp[i - lo] - cp[i - lo] * m(i + 1);
}

/// Writes the Bezier points of segment i from its end knots, its interval and the velocities at its ends.
template <int D>
inline void writeSegment(Vec<D>* out, int i, const Vec<D>& k0, const Vec<D>& k1, double delta, const Vec<D>& m0,
                         const Vec<D>& m1) {
  out[3 * i] = k0;
  out[3 * i + 1] = k0 + (delta / 3.0) * m0;
  out[3 * i + 2] = k1 - (delta / 3.0) * m1;
}

/// Whole solves from the intervals (defined in interpolation.cpp). The velocities are left in w.velocity
/// (n + 1 of them open, n closed); the 3n + 1 Bezier points are written to out unless it is null.
template <int D>
void solveOpen(std::span<const Vec<D>> k, std::span<const double> delta, const EndSpec<D>& start, const EndSpec<D>& end,
               InterpolationWorkspace<D>& w, Vec<D>* out);
template <int D>
void solveClosed(std::span<const Vec<D>> k, std::span<const double> delta, InterpolationWorkspace<D>& w, Vec<D>* out);

}  // namespace continuum::core::detail
