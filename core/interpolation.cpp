#include "core/interpolation.hpp"

#include "core/detail/velocity_system.hpp"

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

using detail::Row;

}  // namespace

namespace detail {

template <int D>
void solveOpen(std::span<const Vec<D>> k, std::span<const double> delta, const EndSpec<D>& start, const EndSpec<D>& end,
               InterpolationWorkspace<D>& w, Vec<D>* out) {
  const int n = static_cast<int>(k.size()) - 1;
  w.cprime.resize(n + 1);
  w.rhs.resize(n + 1);
  w.velocity.resize(n + 1);
  Vec<D>* m = w.velocity.data();
  if (n == 2 && start.condition == EndCondition::NotAKnot && end.condition == EndCondition::NotAKnot) {
    // Singular system; by convention (as scipy) the parabola through the three points.
    const double t[3] = {0.0, delta[0], delta[0] + delta[1]};
    for (int i = 0; i <= 2; ++i) m[i] = parabolaVelocity(t[0], t[1], t[2], k[0], k[1], k[2], t[i]);
    if (out == nullptr) return;
    for (int i = 0; i < n; ++i) writeSegment(out, i, k[i], k[i + 1], delta[i], m[i], m[i + 1]);
    out[3 * n] = k[n];
    return;
  }
  // Interior rows are strictly diagonally dominant; the end rows keep the first pivots positive. The whole
  // system in one sweep: the end rows from startRow / endRow, the interior rows inline with the recurrence
  // (c', d') carried in registers (reading c'_{i-1} back from memory would add a store-to-load forward to
  // the loop-carried chain), one reciprocal per interval and one per row; the back substitution writes the
  // velocities and the Bezier points in the same pass.
  double* cp = w.cprime.data();
  Vec<D>* dp = w.rhs.data();
  const Row<D> r0 = startRow(start, k.data(), delta.data(), n);
  double inv = 1.0 / r0.diag;
  double cPrev = r0.upper * inv;
  Vec<D> dPrevRhs = r0.rhs * inv;
  cp[0] = cPrev;
  dp[0] = dPrevRhs;
  double hPrev = delta[0];
  Vec<D> sPrev = (k[1] - k[0]) * (1.0 / hPrev);
  for (int i = 1; i < n; ++i) {
    // Delta_i m_{i-1} + 2 (Delta_{i-1} + Delta_i) m_i + Delta_{i-1} m_{i+1} = 3 (Delta_i s_{i-1} + Delta_{i-1} s_i)
    const double h = delta[i];
    const Vec<D> s = (k[i + 1] - k[i]) * (1.0 / h);
    inv = 1.0 / (2.0 * (hPrev + h) - h * cPrev);
    cPrev = hPrev * inv;
    dPrevRhs = (3.0 * (h * sPrev + hPrev * s) - h * dPrevRhs) * inv;
    cp[i] = cPrev;
    dp[i] = dPrevRhs;
    hPrev = h;
    sPrev = s;
  }
  const Row<D> rn = endRow(end, k.data(), delta.data(), n);
  Vec<D> next = (rn.rhs - rn.lower * dPrevRhs) / (rn.diag - rn.lower * cPrev);
  m[n] = next;
  if (out == nullptr) {
    for (int i = n - 1; i >= 0; --i) m[i] = next = dp[i] - cp[i] * next;
    return;
  }
  out[3 * n] = k[n];
  for (int i = n - 1; i >= 0; --i) {
    const Vec<D> mi = dp[i] - cp[i] * next;
    m[i] = mi;
    writeSegment(out, i, k[i], k[i + 1], delta[i], mi, next);
    next = mi;
  }
}

template <int D>
void solveClosed(std::span<const Vec<D>> k, std::span<const double> delta, InterpolationWorkspace<D>& w, Vec<D>* out) {
  const int n = static_cast<int>(k.size());  // Segments = points.
  // Row i is the C² condition at k_i with indices mod n. The corners are A[0][n-1] = beta = Delta_0 and
  // A[n-1][0] = alpha = Delta_{n-2}. Sherman-Morrison: solve the tridiagonal T (corners removed, diagonal
  // corrected by gamma) for the right-hand side x and for u = (gamma, 0, ..., 0, alpha) as z.
  const double beta = delta[0], alpha = delta[n - 2];
  const double gamma = -2.0 * (delta[n - 1] + delta[0]);
  double* cp = (w.cprime.resize(n), w.cprime.data());
  Vec<D>* x = (w.rhs.resize(n), w.rhs.data());  // d', then the solution of T x = rhs in place
  double* z = (w.z.resize(n), w.z.data());
  w.velocity.resize(n);
  Vec<D>* m = w.velocity.data();
  // Row 0 (lower moved to the corner, diagonal - gamma, u_0 = gamma).
  double hPrev = delta[n - 1], h = delta[0];
  Vec<D> sPrev = (k[0] - k[n - 1]) * (1.0 / hPrev), s = (k[1] - k[0]) * (1.0 / h);
  double inv = 1.0 / (2.0 * (hPrev + h) - gamma);
  double cPrev = hPrev * inv, zPrev = gamma * inv;
  Vec<D> xPrev = 3.0 * (h * sPrev + hPrev * s) * inv;
  cp[0] = cPrev;
  x[0] = xPrev;
  z[0] = zPrev;
  hPrev = h;
  sPrev = s;
  for (int i = 1; i < n - 1; ++i) {
    h = delta[i];
    s = (k[i + 1] - k[i]) * (1.0 / h);
    inv = 1.0 / (2.0 * (hPrev + h) - h * cPrev);
    cPrev = hPrev * inv;
    xPrev = (3.0 * (h * sPrev + hPrev * s) - h * xPrev) * inv;
    zPrev = -h * zPrev * inv;
    cp[i] = cPrev;
    x[i] = xPrev;
    z[i] = zPrev;
    hPrev = h;
    sPrev = s;
  }
  {  // Row n-1 (upper moved to the corner, diagonal - alpha beta / gamma, u_{n-1} = alpha).
    h = delta[n - 1];
    s = (k[0] - k[n - 1]) * (1.0 / h);
    inv = 1.0 / (2.0 * (hPrev + h) - alpha * beta / gamma - h * cPrev);
    cp[n - 1] = 0.0;
    x[n - 1] = (3.0 * (h * sPrev + hPrev * s) - h * xPrev) * inv;
    z[n - 1] = (alpha - h * zPrev) * inv;
  }
  Vec<D> xn = x[n - 1];
  double zn = z[n - 1];
  for (int i = n - 2; i >= 0; --i) {
    x[i] = xn = x[i] - cp[i] * xn;
    z[i] = zn = z[i] - cp[i] * zn;
  }
  const Vec<D> factor = (x[0] + (beta / gamma) * x[n - 1]) / (1.0 + z[0] + (beta / gamma) * z[n - 1]);
  for (int i = 0; i < n; ++i) m[i] = x[i] - z[i] * factor;
  if (out == nullptr) return;
  for (int i = 0; i + 1 < n; ++i) writeSegment(out, i, k[i], k[i + 1], delta[i], m[i], m[i + 1]);
  writeSegment(out, n - 1, k[n - 1], k[0], delta[n - 1], m[n - 1], m[0]);
  out[3 * n] = k[0];
}

template void solveOpen(std::span<const Vec2>, std::span<const double>, const EndSpec<2>&, const EndSpec<2>&,
                        InterpolationWorkspace<2>&, Vec2*);
template void solveOpen(std::span<const Vec3>, std::span<const double>, const EndSpec<3>&, const EndSpec<3>&,
                        InterpolationWorkspace<3>&, Vec3*);
template void solveClosed(std::span<const Vec2>, std::span<const double>, InterpolationWorkspace<2>&, Vec2*);
template void solveClosed(std::span<const Vec3>, std::span<const double>, InterpolationWorkspace<3>&, Vec3*);

}  // namespace detail

template <int D>
void interpolateCubicInto(std::span<const Vec<D>> points, std::span<const double> delta, const EndSpec<D>& start,
                          const EndSpec<D>& end, bool closed, InterpolationWorkspace<D>& work, std::span<Vec<D>> out) {
  if (closed) {
    detail::solveClosed<D>(points, delta, work, out.data());
  } else {
    detail::solveOpen<D>(points, delta, start, end, work, out.data());
  }
}

namespace {

/// The checks shared by both entry points, then the solve. `knots` become the result's knots.
template <int D>
Result<CubicSpline<D>> checkedSolve(std::span<const Vec<D>> points, std::span<const double> delta,
                                    std::vector<double> knots, const EndSpec<D>& start, const EndSpec<D>& end,
                                    bool closed) {
  const size_t m = points.size();
  for (size_t i = 0; i < m; ++i)
    if (!finite(points[i])) return Error{"point " + std::to_string(i) + " is not finite"};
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
  c.knots = std::move(knots);
  c.closed = closed;
  c.points.resize(3 * delta.size() + 1);
  InterpolationWorkspace<D> work;
  interpolateCubicInto(points, delta, start, end, closed, work, std::span<Vec<D>>(c.points));
  for (const auto& p : c.points)
    if (!finite(p)) return Error{"the interpolation overflowed (input too large or too badly spaced)"};
  return c;
}

Status checkCount(size_t points, size_t intervals, bool closed, const char* what) {
  if (closed && points < 3) return Error{"a closed curve needs at least 3 points, got " + std::to_string(points)};
  if (!closed && points < 2) return Error{"at least 2 points are needed, got " + std::to_string(points)};
  const size_t expected = closed ? points : points - 1;
  if (intervals != expected) {
    const bool knots = std::string(what) == "knots";
    return Error{std::string(what) + " has " + std::to_string(knots ? intervals + 1 : intervals) + " entries; " +
                 std::to_string(points) + (closed ? " points of a closed curve need " : " points need ") +
                 std::to_string(knots ? expected + 1 : expected)};
  }
  return Ok{};
}

}  // namespace

template <int D>
Result<CubicSpline<D>> interpolateCubic(std::span<const Vec<D>> points, std::span<const double> knots,
                                        const EndSpec<D>& start, const EndSpec<D>& end, bool closed) {
  if (knots.empty()) return Error{"knots is empty"};
  if (auto st = checkCount(points.size(), knots.size() - 1, closed, "knots"); !st) return st.error();
  for (size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i])) return Error{"knot " + std::to_string(i) + " is not finite"};
    if (i > 0 && !(knots[i] > knots[i - 1]))
      return Error{"knots must increase strictly: knot " + std::to_string(i) + " is not greater than knot " +
                   std::to_string(i - 1)};
  }
  std::vector<double> delta(knots.size() - 1);
  for (size_t i = 0; i < delta.size(); ++i) delta[i] = knots[i + 1] - knots[i];
  return checkedSolve<D>(points, delta, std::vector<double>(knots.begin(), knots.end()), start, end, closed);
}

template <int D>
Result<CubicSpline<D>> interpolateCubicIntervals(std::span<const Vec<D>> points, std::span<const double> delta,
                                                 const EndSpec<D>& start, const EndSpec<D>& end, bool closed) {
  if (auto st = checkCount(points.size(), delta.size(), closed, "intervals"); !st) return st.error();
  std::vector<double> knots(delta.size() + 1, 0.0);
  for (size_t i = 0; i < delta.size(); ++i) {
    if (!std::isfinite(delta[i]) || !(delta[i] > 0.0))
      return Error{"interval " + std::to_string(i) + " is not a positive finite number"};
    knots[i + 1] = knots[i] + delta[i];
  }
  return checkedSolve<D>(points, delta, std::move(knots), start, end, closed);
}

template <int D>
BezierSpline<D> toBezierSpline(const CubicSpline<D>& c) {
  return fromControlPoints<D>(3, std::span<const Vec<D>>(c.points), c.knots, c.closed);
}

#define CONTINUUM_INSTANTIATE_INTERPOLATION(D)                                                                \
  template Result<CubicSpline<D>> interpolateCubic(std::span<const Vec<D>>, std::span<const double>,          \
                                                   const EndSpec<D>&, const EndSpec<D>&, bool);               \
  template Result<CubicSpline<D>> interpolateCubicIntervals(std::span<const Vec<D>>, std::span<const double>, \
                                                            const EndSpec<D>&, const EndSpec<D>&, bool);      \
  template void interpolateCubicInto(std::span<const Vec<D>>, std::span<const double>, const EndSpec<D>&,     \
                                     const EndSpec<D>&, bool, InterpolationWorkspace<D>&, std::span<Vec<D>>); \
  template BezierSpline<D> toBezierSpline(const CubicSpline<D>&);

CONTINUUM_INSTANTIATE_INTERPOLATION(2)
CONTINUUM_INSTANTIATE_INTERPOLATION(3)

}  // namespace continuum::core
