// Classification of the joints of a spline by the pair (C, G) of parametric and geometric continuity
// orders, with the measured numbers behind it (MATH.md §1-3, FORMAT.md `check`). General derivative
// definitions, so any degree on either side works. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <optional>
#include <vector>

#include "core/spline.hpp"
#include "core/tolerances.hpp"

namespace continuum::core {

/// One joint: x- is the end of the left piece, x+ the start of the right piece, derivatives in global t.
struct JointReport {
  int index = 0;                        ///< 1 ... n-1 for interior joints; 0 for the closing joint of a closed spline.
  int C = -1;                           ///< Highest r in {0, 1, 2} with C^0 ... C^r; -1 for a gap.
  int G = -1;                           ///< Highest r in {0, 1, 2} with G^0 ... G^r; -1 for a gap.
  double positionGap = 0.0;             ///< |x+ - x-|, world units.
  std::optional<double> tangentAngle;   ///< Angle between one-sided unit tangents, radians in [0, pi].
  std::optional<double> speedRatio;     ///< |x'+| / |x'-|; none when |x'-| = 0.
  std::optional<double> curvatureJump;  ///< |K+ - K-| (curvature vectors); none at a retracted handle.
  bool retracted = false;               ///< A one-sided velocity is zero (handle on the knot).
};

/// The two sides of a joint: the left piece (ending at the joint) over an interval of length dtLeft and
/// the right piece (starting there) over dtRight.
template <int D>
JointReport classifyJoint(const Bezier<D>& left, double dtLeft, const Bezier<D>& right, double dtRight,
                          double tolerance = kDefaultJointTolerance);

/// Every joint in ascending index: 0 (closing joint) first when closed, then 1 ... n-1.
template <int D>
std::vector<JointReport> classifyJoints(const BezierSpline<D>& s, double tolerance = kDefaultJointTolerance);

/// The one-sided unit tangent at an end of a curve (atEnd: at u = 1, pointing along increasing u), taken
/// from the first control point that does not coincide with the end point (kCoincidentRelative of the
/// control polygon's extent). None when all control points coincide.
template <int D>
std::optional<Vec<D>> endTangent(const Bezier<D>& b, bool atEnd);

}  // namespace continuum::core
