// Knot parameterizations (MATH.md §6): choosing t_0 = 0 < t_1 < ... from the points to interpolate.
// Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <span>
#include <vector>

#include "core/document.hpp"
#include "core/result.hpp"

namespace continuum::core {

/// The interval lengths Delta_i for points k_0 ... k_{m-1}: m - 1 of them for an open curve, m for a closed
/// one (the last runs from k_{m-1} back to k_0). Errors: consecutive points within kFitCoincidentRelative of
/// the extent under any parameterization but uniform ("points i and i+1 coincide", 0-based indices); all
/// points coincident under the affine parameterization.
/// Affine (Nielson): the metric is the inverse of the points' covariance; eigenvalues at or below 1e-10 of
/// the largest are dropped (a pseudo-inverse), so collinear data gets the chordal metric along its line. As
/// data crosses that threshold the knots jump.
template <int D>
Result<std::vector<double>> parameterIntervals(std::span<const Vec<D>> points, Parameterization p, bool closed);

/// The same into `delta`, reusing its capacity (no allocation once it has grown): the path of `bench fit`.
template <int D>
Status parameterIntervalsInto(std::span<const Vec<D>> points, Parameterization p, bool closed,
                              std::vector<double>& delta);

/// Delta_i alone, for incremental updates (uniform, chordal, centripetal, Foley; the affine metric depends on
/// every point). No checks: the caller has refused coincident points. Moving k_j changes Delta_{j-1} and
/// Delta_j (chordal, centripetal) or Delta_{j-2} ... Delta_{j+1} (Foley).
template <int D>
double parameterInterval(std::span<const Vec<D>> points, Parameterization p, bool closed, int i);

/// The knots t_0 = 0, t_{i+1} = t_i + Delta_i from parameterIntervals.
template <int D>
Result<std::vector<double>> parameterize(std::span<const Vec<D>> points, Parameterization p, bool closed);

/// Eigenvalue floor of the affine parameterization's pseudo-inverse, relative to the largest eigenvalue.
inline constexpr double kAffineEigenFloor = 1e-10;

}  // namespace continuum::core
