// A curve as the path of a particle (MATH.md §1–3, §7): position, velocity and acceleration in the global
// parameter t, speed, signed curvature and the osculating circle at a parameter, both one-sided values at a
// joint; de Casteljau's intermediate polygons and the hodograph of a segment; and the numbers of the joint
// constructions (C¹ handle ratio, C² A-frame, G² triangles) at a knot of a document curve. 2D, world units:
// velocities in world units per unit t, accelerations per unit t². Must never include GL, GLFW, glad or ImGui
// headers.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "core/document.hpp"
#include "core/spline.hpp"

namespace continuum::core {

/// A parameter within kJointRelative * max(|t_0|, |t_n|, t_n - t_0) of an interior knot (or of either end of a
/// closed curve) is at that joint: ten times the relative rounding of a knot value that went through a few
/// operations, far below any step a slider or a script makes.
inline constexpr double kJointRelative = 1e-12;

/// One-sided kinematics: the values of one segment at its local parameter u.
struct Kinematics {
  int segment = 0;
  double u = 0.0;
  Vec2 position{0.0};
  Vec2 velocity{0.0};      ///< x′(t) = y′(u) / Δ.
  Vec2 acceleration{0.0};  ///< x″(t) = y″(u) / Δ².
  double speed = 0.0;      ///< ‖x′(t)‖.
  /// Signed curvature (x′ × x″) / ‖x′‖³, 1 / world units (positive turning left); none where x′ = 0.
  std::optional<double> curvature;
  /// The osculating circle: centre x + n / κ with n the left unit normal, radius 1 / |κ|; none where κ = 0
  /// or x′ = 0.
  std::optional<Vec2> centre;
  std::optional<double> radius;
};

/// The values of segment p.segment of `s` at p.u (any degree >= 1).
Kinematics kinematicsAt(const BezierSpline2& s, SplineParam p);

/// The kinematics at a global parameter. Away from a joint `before` and `after` are the same values. At a
/// joint (an interior knot, or t_0 / t_close of a closed curve) `before` is the left segment at u = 1 and
/// `after` the right one at u = 0. t outside [t_0, t_n] is clamped (open) or wrapped (closed), as `locate`
/// does.
struct CursorKinematics {
  double t = 0.0;  ///< The parameter asked for, after clamping or wrapping.
  bool atJoint = false;
  int joint = -1;  ///< The knot index of the joint (0 for the closing joint), -1 when not at one.
  Kinematics before, after;
  /// ‖x′⁺‖ / ‖x′⁻‖ (1 away from a joint); none where ‖x′⁻‖ = 0.
  std::optional<double> speedRatio;
};
/// Precondition: s has at least one segment.
CursorKinematics cursorKinematics(const BezierSpline2& s, double t);

/// De Casteljau's algorithm at u on one Bezier segment: levels[0] is the control polygon, levels[r] the r-th
/// intermediate polygon (one point fewer each), levels[degree] the single point y(u).
struct DeCasteljau {
  std::vector<std::vector<Vec2>> levels;
  Vec2 point() const { return levels.back().front(); }
};
DeCasteljau deCasteljau(const Bezier2& b, double u);

/// The hodograph of segment i of `s` in the global parameter: the control polygon of x′(t) on that segment,
/// d (b_{k+1} - b_k) / Δ_i for k = 0 .. d - 1 (vectors, world units per unit t).
std::vector<Vec2> hodographPolygon(const BezierSpline2& s, int segment);

/// Signed area of the triangle (a, b, c): positive when counter-clockwise. World units².
double signedArea(Vec2 a, Vec2 b, Vec2 c);

/// The joint rules of MATH.md §3 measured at knot j of a curve (its handles as they are, whatever the curve's
/// kind): b⁻ is the segment ending at k_j over [t_{j-1}, t_j], b⁺ the one starting there over [t_j, t_{j+1}]
/// (the closing segment over [t_{n-1}, t_close] for a closed curve's knot 0 or n - 1).
struct JointConstruction {
  std::size_t knot = 0;
  Vec2 k{0.0};
  Vec2 before1{0.0}, before2{0.0};             ///< b⁻₁, b⁻₂ (b⁻₂ is k_j's in handle).
  Vec2 after1{0.0}, after2{0.0};               ///< b⁺₁, b⁺₂ (b⁺₁ is k_j's out handle).
  double deltaBefore = 0.0, deltaAfter = 0.0;  ///< Δⱼ₋₁, Δⱼ.
  // C¹: the handles collinear with kⱼ between them and a : b = Δⱼ₋₁ : Δⱼ.
  double handleBefore = 0.0;          ///< a = ‖kⱼ − b⁻₂‖.
  double handleAfter = 0.0;           ///< b = ‖b⁺₁ − kⱼ‖.
  double intervalRatio = 0.0;         ///< Δⱼ₋₁ / Δⱼ.
  std::optional<double> lengthRatio;  ///< a / b; none when b = 0.
  // C²: C¹ and d⁻ = d⁺ (the A-frame).
  Vec2 dBefore{0.0};  ///< d⁻ = b⁻₂ + (Δⱼ / Δⱼ₋₁)(b⁻₂ − b⁻₁).
  Vec2 dAfter{0.0};   ///< d⁺ = b⁺₁ − (Δⱼ₋₁ / Δⱼ)(b⁺₂ − b⁺₁).
  double dGap = 0.0;  ///< ‖d⁻ − d⁺‖, world units.
  // G²: G¹ and area(b⁻₁, b⁻₂, kⱼ) / area(kⱼ, b⁺₁, b⁺₂) = a³ / b³ (signed areas).
  double areaBefore = 0.0, areaAfter = 0.0;  ///< World units².
  std::optional<double> areaRatio;           ///< areaBefore / areaAfter; none when areaAfter = 0.
  std::optional<double> cubeRatio;           ///< a³ / b³; none when b = 0.
};
/// None for the end knots of an open curve and for an index out of range.
std::optional<JointConstruction> jointConstruction(const Curve& c, std::size_t knot);

}  // namespace continuum::core
