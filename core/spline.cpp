#include "core/spline.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

namespace continuum::core {

template <int D>
Status validate(const BezierSpline<D>& s) {
  if (s.segments.empty()) return Error{"a spline needs at least one segment"};
  if (s.knots.size() != s.segments.size() + 1)
    return Error{std::to_string(s.segments.size()) + " segments need " + std::to_string(s.segments.size() + 1) +
                 " knots, got " + std::to_string(s.knots.size())};
  for (size_t i = 0; i < s.knots.size(); ++i) {
    if (!std::isfinite(s.knots[i])) return Error{"knot " + std::to_string(i) + " is not finite"};
    if (i > 0 && !(s.knots[i] > s.knots[i - 1]))
      return Error{"knots must increase strictly: knot " + std::to_string(i) + " is not greater than knot " +
                   std::to_string(i - 1)};
  }
  for (size_t i = 0; i < s.segments.size(); ++i) {
    if (s.segments[i].degree() < 1) return Error{"segment " + std::to_string(i) + " needs at least 2 points"};
    for (const auto& p : s.segments[i].p)
      for (int k = 0; k < D; ++k)
        if (!std::isfinite(p[k])) return Error{"segment " + std::to_string(i) + " has a non-finite coordinate"};
  }
  return Ok{};
}

template <int D>
BezierSpline<D> fromControlPoints(int degree, std::span<const Vec<D>> points, std::vector<double> knots, bool closed) {
  assert(degree >= 1 && !knots.empty());
  const size_t n = knots.size() - 1;
  assert(points.size() == n * degree + 1);
  BezierSpline<D> s;
  s.knots = std::move(knots);
  s.closed = closed;
  s.segments.resize(n);
  for (size_t i = 0; i < n; ++i)
    s.segments[i].p.assign(points.begin() + i * degree, points.begin() + i * degree + degree + 1);
  return s;
}

template <int D>
SplineParam locate(const BezierSpline<D>& s, double t) {
  const double t0 = s.knots.front(), tn = s.knots.back();
  if (s.closed && (t < t0 || t > tn)) {
    const double period = tn - t0;
    t = t0 + std::fmod(std::fmod(t - t0, period) + period, period);
  }
  t = std::clamp(t, t0, tn);
  // upper_bound finds the first knot > t; the segment starts one before it. t_n belongs to the last segment.
  auto it = std::upper_bound(s.knots.begin(), s.knots.end(), t);
  int i = static_cast<int>(it - s.knots.begin()) - 1;
  i = std::clamp(i, 0, s.segmentCount() - 1);
  const double u = (t - s.knots[i]) / s.delta(i);
  return {i, std::clamp(u, 0.0, 1.0)};
}

template <int D>
double globalParameter(const BezierSpline<D>& s, SplineParam p) {
  return s.knots[p.segment] + p.u * s.delta(p.segment);
}

template <int D>
Vec<D> derivative(const BezierSpline<D>& s, SplineParam p, int r) {
  const Vec<D> y = derivative(s.segments[p.segment], p.u, r);
  return r == 0 ? y : y / std::pow(s.delta(p.segment), r);
}

template <int D>
Vec<D> derivative(const BezierSpline<D>& s, double t, int r) {
  return derivative(s, locate(s, t), r);
}

template <int D>
Vec<D> evaluate(const BezierSpline<D>& s, double t) {
  const SplineParam p = locate(s, t);
  return evaluate(s.segments[p.segment], p.u);
}

template <int D>
Box<D> controlBounds(const BezierSpline<D>& s) {
  Box<D> box;
  for (const auto& seg : s.segments) box.add(controlBounds(seg));
  return box;
}

#define CONTINUUM_INSTANTIATE_SPLINE(D)                                                                \
  template Status validate(const BezierSpline<D>&);                                                    \
  template BezierSpline<D> fromControlPoints(int, std::span<const Vec<D>>, std::vector<double>, bool); \
  template SplineParam locate(const BezierSpline<D>&, double);                                         \
  template double globalParameter(const BezierSpline<D>&, SplineParam);                                \
  template Vec<D> derivative(const BezierSpline<D>&, SplineParam, int);                                \
  template Vec<D> derivative(const BezierSpline<D>&, double, int);                                     \
  template Vec<D> evaluate(const BezierSpline<D>&, double);                                            \
  template Box<D> controlBounds(const BezierSpline<D>&);

CONTINUUM_INSTANTIATE_SPLINE(2)
CONTINUUM_INSTANTIATE_SPLINE(3)

}  // namespace continuum::core
