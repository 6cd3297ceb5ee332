// Internals shared by core/edit.cpp (the document operations) and core/enforce.cpp (restoring the modes):
// the geometry of a curve's segments and joints, and the general form of enforce that the operations call
// with what they changed. Not part of the editing API. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <string>
#include <vector>

#include "core/continuity.hpp"
#include "core/edit.hpp"

namespace continuum::core::detail {

// The segment and joint helpers are public (core/edit.hpp); the operations name them through detail too.
using core::hasJoint;
using core::intervalOf;
using core::jointAt;
using core::meetsMode;
using core::reachedMode;
using core::segmentCount;
using core::segmentOf;

/// What an operation changed, for enforceCurve. Indices are into c.knots (segments: segment i starts at
/// knot i).
struct EnforceRequest {
  /// Points the user put somewhere: they stay exactly; a moved knot carried its handles (the caller did it);
  /// dragging a derived handle of a C² knot makes it C¹.
  std::vector<MovedPoint> moved;
  /// Handles to keep while the opposite one is restored to the knot's mode, without any mode change: the
  /// drawn side of a knot that just got a joint (the pen's previous end knot, the ends of a closed curve).
  /// There an opposite handle of zero length gets the C¹ length (the Δ ratio) as G¹ and G² need a length.
  std::vector<MovedPoint> pinned;
  /// Knots whose mode was just set: where the mode does not hold (or a needed handle is retracted) the
  /// handles are aligned on the bisecting direction (retracted ones get a third of the chord), C¹ with the
  /// mean speed; G² then sets the out handle's length.
  std::vector<int> modeFix;
  /// modeFix only where the mode does not hold (a retracted handle that still meets it is left): for knots
  /// that just got a joint by a join, whose geometry the user drew.
  bool lenientModeFix = false;
  /// Segments whose shape changed otherwise (a merged interval, a rescaled one).
  std::vector<int> changedSegments;
  /// Check every knot (modeFix for each joint that does not hold) and re-solve every C² run.
  bool all = false;
};

/// enforce with a request; the public enforce is this with `moved` (or `all` when nothing moved).
Result<EditReport> enforceCurve(Curve& c, const EnforceRequest& request);

/// Every number of the curve finite and within ±kMaxInputMagnitude; the message names the knot.
Status checkCurveNumbers(const Curve& c);

}  // namespace continuum::core::detail
