// A piecewise Bezier curve over a global knot sequence t_0 < ... < t_n: segment i lives on [t_i, t_{i+1}]
// with local parameter u = (t - t_i) / Delta_i, and derivatives in t are y^(r)(u) / Delta_i^r (MATH.md §2).
// This general form allows pieces of different degree and pieces that do not meet, because `check` must
// report such joints; the editable, contiguous-by-construction form is the document's curve of knots with
// handles. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <vector>

#include "core/bezier.hpp"
#include "core/result.hpp"

namespace continuum::core {

/// A parameter on a spline: the segment index and the local parameter u in [0, 1] within it.
struct SplineParam {
  int segment = 0;
  double u = 0.0;
};

template <int D>
struct BezierSpline {
  std::vector<Bezier<D>> segments;
  /// Global knots, segments.size() + 1 of them, strictly increasing. When closed, knots.back() is the
  /// parameter at which the start is reached again (t_close), and the closing joint joins the end of the
  /// last segment to the start of the first.
  std::vector<double> knots;
  bool closed = false;

  int segmentCount() const { return static_cast<int>(segments.size()); }
  double delta(int i) const { return knots[i + 1] - knots[i]; }
};

using BezierSpline2 = BezierSpline<2>;
using BezierSpline3 = BezierSpline<3>;

/// Checks the invariants a spline built from input must hold: at least one segment, one more knot than
/// segments, finite strictly increasing knots, every segment of degree >= 1 with finite points.
template <int D>
Status validate(const BezierSpline<D>& s);

/// The spline whose segments share end points: degree d, control points b_0 ... b_{nd}.
template <int D>
BezierSpline<D> fromControlPoints(int degree, std::span<const Vec<D>> points, std::vector<double> knots, bool closed);

/// The segment containing global t: [t_i, t_{i+1}) with the last segment closed at t_n. t outside
/// [t_0, t_n] is clamped (open) or wrapped periodically (closed).
template <int D>
SplineParam locate(const BezierSpline<D>& s, double t);

/// The global parameter of a (segment, u) pair.
template <int D>
double globalParameter(const BezierSpline<D>& s, SplineParam p);

/// The r-th derivative with respect to global t at (segment, u): y^(r)(u) / Delta^r. r = 0 is the point.
template <int D>
Vec<D> derivative(const BezierSpline<D>& s, SplineParam p, int r);

/// The r-th derivative with respect to global t at global t (segment chosen by `locate`).
template <int D>
Vec<D> derivative(const BezierSpline<D>& s, double t, int r);

/// The point at global t.
template <int D>
Vec<D> evaluate(const BezierSpline<D>& s, double t);

/// Bounds of all control points.
template <int D>
Box<D> controlBounds(const BezierSpline<D>& s);

}  // namespace continuum::core
