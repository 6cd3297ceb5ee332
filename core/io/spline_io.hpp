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

/// Parse `{"degree", "knots", "control_points", "closed"}` or `{"knots", "segments", "closed"}`.
/// Closed splines of either form get their closing joint between the end of the last segment and the start
/// of the first (for control_points: the last point and the first); a gap there is reported by `check`,
/// not refused. Errors name the offending field and index.
Result<AnySpline> parseSpline(std::string_view json);

/// `check`'s output object for these joints.
std::string checkReportJson(double tolerance, const std::vector<JointReport>& joints);

}  // namespace continuum::core
