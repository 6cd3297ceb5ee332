// The C² run solver of the editor (MATH.md §4): a maximal run of consecutive C² knots is the C² cubic
// interpolating spline through those knots, clamped at each end by the handle of the nearest non-C² knot
// (or by the curve's end condition at an end of an open curve), and periodic when the run is the whole of a
// closed curve. The handles inside a run are derived; C² is never propagated knot to knot (that recurrence
// multiplies errors by 2 + sqrt(3) per segment). Knot parameters are the stored t, never re-derived.
// Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <vector>

#include "core/document.hpp"
#include "core/result.hpp"

namespace continuum::core {

/// A run of C² knots: indices first ... first + count - 1 (mod the knot count when the curve is closed).
struct C2Run {
  int first = 0;
  int count = 0;
  bool wholeClosedCurve = false;
};

/// The maximal runs of C² knots of a `handles` curve, in order.
std::vector<C2Run> findC2Runs(const Curve& c);

/// Re-derives the handles of the knots of one run (in and out of each C² knot; nothing else moves).
/// Errors (nothing changed): a clamped curve end without its tangent, non-increasing t.
Status solveC2Run(Curve& c, const C2Run& run);

/// solveC2Run for every run of the curve.
Status solveC2Runs(Curve& c);

}  // namespace continuum::core
