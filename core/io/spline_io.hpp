// The spline JSON of `check` (input) and `fit` (output), and `check`'s report (FORMAT.md). 2D or 3D points.
// Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <string>
#include <string_view>
#include <variant>

#include "core/continuity.hpp"
#include "core/result.hpp"

namespace continuum::core {

/// A parsed spline: 2D or 3D.
using AnySpline = std::variant<BezierSpline2, BezierSpline3>;

/// Parse `{"degree", "knots", "control_points", "closed"}` (n = knots - 1 segments need n * degree + 1
/// points, degree an integer >= 1) or `{"knots", "segments", "closed"}` (one knot more than segments, each
/// segment >= 2 points, degrees may differ, pieces need not meet). Points all 2D or all 3D; `closed`
/// optional, default false; knots strictly increasing; every number finite with |x| <= 1e15 (FORMAT.md
/// "Numbers"; null, strings and 1e400 are refused). Unknown fields are ignored.
/// Closed splines of either form get their closing joint between the end of the last segment and the start
/// of the first (for control_points: the last point and the first); a gap there is reported by `check`,
/// not refused. Errors name the offending field and index ("knots[2] = 1 does not increase (after 1.5)",
/// "control_points[4] has 3 coordinates but control_points[0] has 2 ..."); they never begin with the verb.
Result<AnySpline> parseSpline(std::string_view json);

/// `check`'s output object for these joints: `{"tolerance": T, "joints": [{"index", "C", "G", "position_gap",
/// "tangent_angle", "speed_ratio", "curvature_jump"}, ...]}` in the given order, one joint per line, without
/// a final newline. Shortest round-trip numbers; `null` for an absent optional and for any non-finite value.
std::string checkReportJson(double tolerance, const std::vector<JointReport>& joints);

}  // namespace continuum::core
