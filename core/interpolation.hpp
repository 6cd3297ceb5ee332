// C² piecewise cubic interpolation through knots k_0 ... k_n at parameters t_0 < ... < t_n (MATH.md §5), in
// Bezier form: b_{3i} = k_i, b_{3i+1} = k_i + Delta_i m_i / 3, b_{3i+2} = k_{i+1} - Delta_i m_{i+1} / 3, with the
// velocities m_i = dx/dt(t_i) solved from a tridiagonal (open) or cyclic tridiagonal (closed) system in O(n)
// time and memory. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "core/document.hpp"
#include "core/result.hpp"
#include "core/spline.hpp"

namespace continuum::core {

/// The condition at one end of an open curve; `tangent` (dx/dt) is used only when clamped.
template <int D>
struct EndSpec {
  EndCondition condition = EndCondition::Natural;
  std::optional<Vec<D>> tangent;
};

/// A C² cubic spline in flat Bezier form: 3n + 1 control points for n segments (closed: b_{3n} = b_0).
template <int D>
struct CubicSpline {
  std::vector<double> knots;
  std::vector<Vec<D>> points;
  bool closed = false;

  int segmentCount() const { return static_cast<int>(knots.size()) - 1; }
};

/// Scratch memory of the solver, reusable between solves so that repeated solves allocate nothing.
template <int D>
struct InterpolationWorkspace {
  std::vector<double> delta, cprime, z;  ///< Intervals, Thomas factors, Sherman-Morrison vector.
  std::vector<Vec<D>> rhs, velocity;     ///< Thomas right-hand sides, the velocities m_i.
};

/// Interpolates `points` at `knots` (knots.size() == points.size() open, points.size() + 1 closed, finite,
/// strictly increasing). Open curves need >= 2 points, closed ones >= 3 (each knot listed once; the closing
/// segment returns to points[0]). Few-point conventions of MATH.md §5 apply before the solver: with 2 points
/// every end that is not clamped acts as natural (a straight segment when neither is clamped; the Hermite
/// cubic when both are); with 3 points not-a-knot at both ends gives the parabola. Errors: counts, knots,
/// a missing clamped tangent, non-finite input.
template <int D>
Result<CubicSpline<D>> interpolateCubic(std::span<const Vec<D>> points, std::span<const double> knots,
                                        const EndSpec<D>& start, const EndSpec<D>& end, bool closed);

/// The same from the intervals Delta_i (n of them) instead of knots; the result's knots are the prefix sums
/// from t_0 = 0. Prefer this whenever the intervals are what is known (a parameterization): differences of
/// large t lose the digits of short intervals, the intervals themselves do not.
template <int D>
Result<CubicSpline<D>> interpolateCubicIntervals(std::span<const Vec<D>> points, std::span<const double> delta,
                                                 const EndSpec<D>& start, const EndSpec<D>& end, bool closed);

/// The solve from intervals into `out` (3n + 1 points, preallocated), with scratch in `work`: no allocation
/// once the workspace has grown to size. Inputs are assumed valid (the functions above check them).
template <int D>
void interpolateCubicInto(std::span<const Vec<D>> points, std::span<const double> delta, const EndSpec<D>& start,
                          const EndSpec<D>& end, bool closed, InterpolationWorkspace<D>& work, std::span<Vec<D>> out);

/// The general spline form of a cubic spline (for classification and curvature).
template <int D>
BezierSpline<D> toBezierSpline(const CubicSpline<D>& c);

}  // namespace continuum::core
