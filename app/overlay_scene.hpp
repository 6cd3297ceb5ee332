// The continuity overlays of a document (core::OverlaySettings, docs/cli.md `overlays`) as render primitives:
// the particle at the parameter cursor with its velocity and acceleration arrows and osculating circle (both
// one-sided sets at a joint), de Casteljau's polygons, the joint constructions at a knot (C¹ handles, the C²
// A-frame, the G² triangles), and an interpolate curve under the other parameterizations. Appended to the
// scene in editor style by SceneBuilder and SceneCache alike, so that `render --editor-style` draws what the
// canvas draws. The numbers box and the hodograph inset are not drawn here: ImGui draws them over the scene
// (app/overlay_panels.hpp), in the editor and in `render --editor-style` alike. CPU only: includes no GL, GLFW
// or ImGui header.
//
// Units: positions in world units; sizes and widths in screen pixels (times SceneOptions::uiScale, as the
// knot glyphs and strokes are). Arrow heads need the view's scale; without a view a head is a fifth of its
// arrow.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/scene_builder.hpp"
#include "core/document.hpp"
#include "core/kinematics.hpp"
#include "render/scene.hpp"

namespace continuum::app {

/// The automatic arrow scales: kAutoArrowFraction of the diagonal of the curve's control bounds divided by
/// the largest one-sided speed (resp. acceleration magnitude) at its knots (every segment's two ends), so that
/// the longest arrow at a knot is that fraction of the curve's size. O(segments); 0 when every value is 0.
inline constexpr double kAutoArrowFraction = 0.25;
double autoVelocityScale(const core::BezierSpline2& s);
double autoAccelerationScale(const core::BezierSpline2& s);

/// The colours of the overlays, for the canvas and the legend. Index 0 is the one-sided value before a joint
/// (t⁻) and the value away from joints, index 1 the value after a joint (t⁺).
namespace overlay_colours {
inline constexpr render::Rgba kParticle{0.85f, 0.10f, 0.10f, 1.0f};
inline constexpr render::Rgba kVelocity[2] = {{0.10f, 0.32f, 0.85f, 1.0f}, {0.00f, 0.66f, 0.80f, 1.0f}};
inline constexpr render::Rgba kAcceleration[2] = {{0.92f, 0.45f, 0.05f, 1.0f}, {0.62f, 0.18f, 0.08f, 1.0f}};
inline constexpr render::Rgba kCircle[2] = {{0.45f, 0.28f, 0.68f, 1.0f}, {0.78f, 0.40f, 0.78f, 1.0f}};
/// De Casteljau levels 0 (the control polygon), 1, 2, ... (repeating past the last) and the point.
inline constexpr render::Rgba kDeCasteljau[3] = {
    {0.55f, 0.56f, 0.62f, 1.0f}, {0.00f, 0.55f, 0.50f, 1.0f}, {0.60f, 0.25f, 0.75f, 1.0f}};
inline constexpr render::Rgba kDeCasteljauPoint{0.10f, 0.10f, 0.10f, 1.0f};
inline constexpr render::Rgba kC1Handles{0.15f, 0.62f, 0.20f, 1.0f};
inline constexpr render::Rgba kAFrame{0.85f, 0.42f, 0.00f, 1.0f};
inline constexpr render::Rgba kDBefore{0.85f, 0.10f, 0.45f, 1.0f};  ///< The disc at d⁻.
inline constexpr render::Rgba kDAfter{0.10f, 0.32f, 0.85f, 1.0f};   ///< The ring at d⁺ (around the disc when equal).
inline constexpr render::Rgba kTriangles{0.55f, 0.20f, 0.70f, 1.0f};
/// Uniform, chordal, centripetal, Foley, affine (core::Parameterization's order).
inline constexpr render::Rgba kParameterization[5] = {{0.85f, 0.15f, 0.15f, 1.0f},
                                                      {0.10f, 0.55f, 0.20f, 1.0f},
                                                      {0.10f, 0.35f, 0.85f, 1.0f},
                                                      {0.88f, 0.55f, 0.00f, 1.0f},
                                                      {0.60f, 0.20f, 0.70f, 1.0f}};
}  // namespace overlay_colours

/// Sizes in screen pixels, before the UI scale.
inline constexpr float kParticleSizePx = 12.0f;
inline constexpr float kArrowWidthPx = 2.0f;
inline constexpr double kArrowHeadPx = 10.0;
inline constexpr double kArrowHeadHalfAngle = 0.45;  ///< Radians (about 26°).
inline constexpr float kCircleWidthPx = 1.5f;
inline constexpr float kConstructionWidthPx = 1.5f;
inline constexpr float kParameterizationWidthPx = 1.5f;

/// What the panel shows at the cursor: the kinematics of the overlay's curve at its t, the arrow scales as
/// drawn, and the joint construction at the `construction` knot (on whichever curve holds it).
struct OverlayReadout {
  std::optional<std::size_t> curve;              ///< Index of the overlay's curve; none when it names none.
  std::optional<core::CursorKinematics> cursor;  ///< None without a curve (or one with no segment).
  double velocityScale = 0.0, accelerationScale = 0.0;
  std::optional<std::size_t> constructionCurve;         ///< Index of the curve holding the construction knot.
  std::optional<core::JointConstruction> construction;  ///< None at an open end or an unknown id.
};
OverlayReadout overlayReadout(const core::Document& doc);

/// Appends the overlays the document turns on to `scene`: arrows and the A-frame lines to scene.ticks (over
/// the curves), circles, de Casteljau polygons and triangles to scene.polylines, the particle, centres and
/// marked points to scene.glyphs (over everything), the other parameterizations' strokes (those that
/// overlays.parameterizationShown keeps) to the front of scene.curves (under the curves). `view` gives arrow heads
/// their size in pixels and circles their number of sides; none is needed.
void appendOverlays(const core::Document& doc, const SceneOptions& options, const std::optional<SceneView>& view,
                    render::Scene& scene);

/// One row of the parameterizations overlay's table: a parameterization of the overlay's interpolate curve,
/// its colour and its knot sequence t_0 ... (with t_close last when closed), from core::parameterize, the
/// call the overlay's curves are interpolated with.
/// An interpolate curve under another parameterization: the same curve with its handles derived again.
struct OtherParameterization {
  core::Parameterization parameterization = core::Parameterization::Uniform;
  core::Curve curve;
};
/// `curve` under each parameterization but its own, in core::Parameterization's order; one under which it
/// cannot be interpolated (coincident points under a metric that needs distances) is left out. Five O(n)
/// solves: callers keep the result while the knots hold still.
std::vector<OtherParameterization> otherParameterizations(const core::Curve& curve);

/// What the parameterizations overlay draws of an interpolate curve: otherParameterizations(curve) but those
/// with no segment, each with its Bezier points (3 per segment + 1, as render::CurveStroke::bezier).
struct AlternativeCurve {
  OtherParameterization other;
  std::vector<core::Vec2> bezier;
};
/// The same, kept for the last curve asked for (per thread: `render --jobs` builds scenes on several); the
/// canvas's overlay and the plots of the editor ask for the same curve, so its alternatives are derived once.
/// What they depend on is compared with the curve each time (O(n), no solve): the knots' positions and t bit
/// for bit, `closed` and the interpolation settings. Valid until the next call on this thread.
const std::vector<AlternativeCurve>& alternativeCurves(const core::Curve& curve);

struct ParameterizationRow {
  core::Parameterization parameterization = core::Parameterization::Uniform;
  bool own = false;           ///< The curve's own parameterization: the curve itself, in its style colour.
  render::Rgba colour;        ///< The overlay's colour, or the curve's style colour on its own row.
  std::vector<double> knots;  ///< Empty when `error` says why there are none.
  std::string error;          ///< Why this parameterization gives no knots (e.g. coincident points).
};
/// Five rows in core::Parameterization's order. O(5 n).
std::vector<ParameterizationRow> parameterizationRows(const core::Curve& curve);

/// A knot sequence as the table shows it: each number with 4 significant digits, separated by ", "; beyond
/// `maxShown` numbers (at least 2), the first and last halves of them with " … " between.
std::string knotSequenceText(const std::vector<double>& knots, std::size_t maxShown);
/// The full sequence in shortest round-trip numbers (the tooltip's text).
std::string knotSequenceFullText(const std::vector<double>& knots);

}  // namespace continuum::app
