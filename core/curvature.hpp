// Curvature of Bezier curves and splines (MATH.md §7): kappa = |x' x x''| / |x'|^3, signed in 2D (positive
// turning left), unsigned in 3D; the curvature vector K = (x'' - (x''.T)T) / |x'|^2; samples for plots;
// comb teeth; inflections and curvature extrema. Curvature does not depend on the parameterization, so
// local u serves as well as global t. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <optional>
#include <vector>

#include "core/spline.hpp"

namespace continuum::core {

/// Curvature at u: signed in 2D, unsigned (>= 0) in 3D, in 1 / world units. Where the velocity vanishes
/// the curvature is undefined and this returns std::nullopt.
template <int D>
std::optional<double> curvature(const Bezier<D>& b, double u);

/// Curvature vector K = (x'' - (x''.T) T) / |x'|^2 = kappa N (N the principal normal), 1 / world units; none
/// where x' = 0. In 2D K = kappa_signed * (-T_y, T_x), so a comb tooth, which runs from x to x - s kappa n
/// (MATH.md §7), is x - s K in 2D and 3D alike.
template <int D>
std::optional<Vec<D>> curvatureVector(const Bezier<D>& b, double u);

template <int D>
struct CurvatureSample {
  int segment = 0;
  double u = 0.0;          ///< Local parameter.
  double t = 0.0;          ///< Global parameter.
  double arcLength = 0.0;  ///< Arc length from the start of the spline, world units.
  double kappa = 0.0;      ///< Signed (2D) or unsigned (3D) curvature.
  Vec<D> point{0.0};
};

/// Samples uniform in u, `perSegment` intervals per segment (perSegment + 1 samples on each segment; both
/// ends of every segment are included so a plot shows jumps at joints). Where a retracted handle makes the
/// curvature unbounded the end sample moves just inside the segment (u = 1e-3 from the end).
template <int D>
std::vector<CurvatureSample<D>> sampleCurvatureUniform(const BezierSpline<D>& s, int perSegment);

/// `count` >= 2 samples equally spaced in arc length along the whole spline (to 1e-9 of the length).
template <int D>
std::vector<CurvatureSample<D>> sampleCurvatureByArcLength(const BezierSpline<D>& s, int count);

/// How far inside a segment (in u) samples, plots and combs move from an end where a retracted handle makes
/// the curvature undefined (MATH.md §2: it grows like 1 / u there): close enough that the curve is seen to
/// rise towards the end, far enough that the value stays within a few thousand times the segment's scale.
inline constexpr double kRetractedEndInset = 1e-3;

/// The parameter u in [0, 1] at which the arc length of b from u = 0 is `length` (world units), given the
/// curve's whole length `total` = arcLength(b, tolerance): safeguarded Newton on arcLength(b, tolerance, 0, u),
/// which stops within `tolerance` world units of `length` (or, after 60 steps, where its bracket has shrunk
/// to). `length` outside [0, total] gives 0 or 1; a curve of length 0 gives 0.
template <int D>
double parameterAtArcLength(const Bezier<D>& b, double length, double total, double tolerance);

/// A curvature comb: teeth from base[i] to tip[i] (world units); tips are joined per segment in order;
/// a tick at every joint (index into teeth of the first tooth of each segment after the first, plus the
/// closing one).
template <int D>
struct Comb {
  std::vector<Vec<D>> base;
  std::vector<Vec<D>> tip;
  std::vector<int> segmentStart;   ///< segmentStart[i] = index of segment i's first tooth; size n + 1.
  std::vector<Vec<D>> jointTicks;  ///< The joint positions (interior joints, and the closing one).
};

/// Comb with `density` intervals per segment (density + 1 teeth on each segment), scale s in world units^2.
template <int D>
Comb<D> curvatureComb(const BezierSpline<D>& s, double scale, int density);

/// A scale that makes the longest tooth `fraction` of the spline's control extent (the "auto" scale).
template <int D>
double autoCombScale(const BezierSpline<D>& s, int density, double fraction = 0.15);

// ---- A comb one segment at a time (for callers that keep only some teeth, such as a renderer's scene) ----

/// One tooth of a comb, from base to tip (world units), with the curvature at its parameter (signed in 2D,
/// 0 where undefined).
template <int D>
struct CombTooth {
  Vec<D> base{0.0};
  Vec<D> tip{0.0};
  double kappa = 0.0;
};

/// The density + 1 teeth of one segment, appended to `out`: the same values curvatureComb gives that segment.
template <int D>
void appendCombTeeth(const Bezier<D>& segment, double scale, int density, std::vector<CombTooth<D>>& out);

/// Tooth j (0 ... density) of one segment, as appendCombTeeth gives it.
template <int D>
CombTooth<D> combTooth(const Bezier<D>& segment, double scale, int density, int j);

/// The curvature at one segment's density + 1 teeth, as autoCombScale reads it (signed in 2D, 0 where
/// undefined): the least and the greatest with the index of the first tooth that has it, and the curvature
/// at the first and at the last tooth.
struct ToothCurvatures {
  double min = 0.0;
  double max = 0.0;
  double first = 0.0;
  double last = 0.0;
  int argMin = 0;
  int argMax = 0;
};
template <int D>
ToothCurvatures combToothCurvatures(const Bezier<D>& segment, int density);

/// autoCombScale from its parts: the spline's control extent and the largest |kappa| at its teeth (the
/// largest max(-min, max) of combToothCurvatures over its segments).
double autoCombScaleOf(double controlExtent, double maxKappa, double fraction = 0.15);

/// Inflection points of a 2D curve: parameters u in (0, 1) where the signed curvature changes sign
/// (roots of x' x x'' of odd multiplicity). A straight segment has none.
std::vector<double> inflections(const Bezier<2>& b);

/// Parameters u in (0, 1) where the curvature has a local extremum (roots of d kappa / du; in 3D of
/// d kappa^2 / du), in ascending order.
template <int D>
std::vector<double> curvatureExtrema(const Bezier<D>& b);

}  // namespace continuum::core
