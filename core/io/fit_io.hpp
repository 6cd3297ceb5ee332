// The input of `fit` and the spline JSON it writes (FORMAT.md `fit`), and the resolution of its settings
// (flag > file field > default). Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/interpolation.hpp"
#include "core/result.hpp"

namespace continuum::core {

/// What a fit input file says; absent fields stay empty.
struct FitInput {
  std::variant<std::vector<Vec2>, std::vector<Vec3>> points;
  std::optional<Parameterization> parameterization;
  std::optional<EndCondition> end[2];
  std::optional<bool> closed;
  std::optional<std::vector<double>> knots;
  std::optional<std::vector<double>> startTangent, endTangent;  ///< Raw coordinates; dimension checked later.

  int dimension() const { return points.index() == 0 ? 2 : 3; }
};

/// Parse a fit input (`points` required, all 2D or all 3D; names as FORMAT.md, aliases accepted).
Result<FitInput> parseFitInput(std::string_view json);

/// Settings after precedence: flag > file field > default (chordal, natural, open).
struct FitSettings {
  Parameterization parameterization = Parameterization::Chordal;
  EndCondition end[2] = {EndCondition::Natural, EndCondition::Natural};
  bool closed = false;
  std::optional<std::vector<double>> knots;  ///< Explicit knots (the file's, unless --param was given).
};

/// The end conditions of a fit with their clamped tangents (dx/dt) checked: required at each clamped end of
/// an open curve, of the points' dimension.
template <int D>
Result<std::array<EndSpec<D>, 2>> fitEnds(const FitInput& input, const FitSettings& settings);

/// The interpolating spline of a fit input under the given settings, with every check of FORMAT.md `fit`:
/// too few points (3 distinct when closed), a closed input repeating its first point, coincident
/// consecutive points (non-uniform), knots of the wrong count or not increasing, missing or mis-sized
/// clamped tangents.
Result<std::variant<CubicSpline<2>, CubicSpline<3>>> fit(const FitInput& input, const FitSettings& settings);

/// `{"degree": 3, "knots": [...], "control_points": [...], "closed": ...}` (shortest round-trip numbers).
template <int D>
std::string splineJson(const CubicSpline<D>& c);

}  // namespace continuum::core
