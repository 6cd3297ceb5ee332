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
  } else {
    // Interior rows are strictly diagonally dominant; the end rows keep the first pivots positive.
    thomasSweep<D>([&](int i) { return openRow<D>(k.data(), delta.data(), n, start, end, i); },
                   [&](int i) -> Vec<D>& { return m[i]; }, 0, n, w.cprime.data(), w.rhs.data());
  }
  if (out == nullptr) return;
  for (int i = 0; i < n; ++i) writeSegment(out, i, k[i], k[i + 1], delta[i], m[i], m[i + 1]);
  out[3 * n] = k[n];
}

template <int D>
void solveClosed(std::span<const Vec<D>> k, std::span<const double> delta, InterpolationWorkspace<D>& w, Vec<D>* out) {
  const int n = static_cast<int>(k.size());  // Segments = points.
  // Row i is the C² condition at k_i with indices mod n. The corners are A[0][n-1] = beta = Delta_0 and
  // A[n-1][0] = alpha = Delta_{n-2}. Sherman-Morrison: solve the tridiagonal T (corners removed, diagonal
  // corrected by gamma) for the right-hand side x and for u = (gamma, 0, ..., 0, alpha) as z.
  const double beta = delta[0], alpha = delta[n - 2];
  const double gamma = -2.0 * (delta[n - 1] + delta[0]);
  auto& cp = w.cprime;
  auto& dp = w.rhs;
  auto& z = w.z;
  auto& x = w.velocity;
  cp.resize(n);
  dp.resize(n);
  z.resize(n);
  x.resize(n);
  for (int i = 0; i < n; ++i) {
    const int ip = (i + n - 1) % n;
    Row<D> r = interiorRow(k[ip], k[i], k[(i + 1) % n], delta[ip], delta[i]);
    if (i == 0) {
      r.lower = 0.0;
      r.diag -= gamma;
    }
    if (i == n - 1) {
      r.upper = 0.0;
      r.diag -= alpha * beta / gamma;
    }
    const double u = i == 0 ? gamma : (i == n - 1 ? alpha : 0.0);
    const double denom = r.diag - (i == 0 ? 0.0 : r.lower * cp[i - 1]);
    cp[i] = r.upper / denom;
    dp[i] = (r.rhs - (i == 0 ? Vec<D>(0.0) : r.lower * dp[i - 1])) / denom;
    z[i] = (u - (i == 0 ? 0.0 : r.lower * z[i - 1])) / denom;
  }
  x[n - 1] = dp[n - 1];
  for (int i = n - 2; i >= 0; --i) {
    x[i] = dp[i] - cp[i] * x[i + 1];
    z[i] = z[i] - cp[i] * z[i + 1];
  }
  const Vec<D> factor = (x[0] + (beta / gamma) * x[n - 1]) / (1.0 + z[0] + (beta / gamma) * z[n - 1]);
  for (int i = 0; i < n; ++i) x[i] -= z[i] * factor;
  if (out == nullptr) return;
  for (int i = 0; i < n; ++i) writeSegment(out, i, k[i], k[(i + 1) % n], delta[i], x[i], x[(i + 1) % n]);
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
