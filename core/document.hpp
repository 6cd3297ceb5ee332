// The editable model: a document of curves made of knots with two handles and a mode each (FORMAT.md,
// document version 1). A plain value: copyable, comparable, with stable ids. 2D, world units.
// Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/spline.hpp"

namespace continuum::core {

/// The largest id: 2^53, the largest integer below which a JSON number (a double) holds every integer exactly.
inline constexpr std::int64_t kMaxId = std::int64_t{1} << 53;

/// Per-knot handle mode (MATH.md §4). Break and join are actions, not modes.
enum class KnotMode { C0, G1, C1, G2, C2 };
enum class CurveKind { Handles, Interpolate };
enum class Parameterization { Uniform, Chordal, Centripetal, Foley, Affine };
enum class EndCondition { Natural, Bessel, Clamped, NotAKnot, Quadratic };

/// File names of the enums ("c0", "handles", "chordal", "not-a-knot", ...).
const char* name(KnotMode m);
const char* name(CurveKind k);
const char* name(Parameterization p);
const char* name(EndCondition e);
/// Parse a file name; accepts the aliases of FORMAT.md ("nielson", "not_a_knot").
std::optional<KnotMode> parseKnotMode(std::string_view s);
std::optional<CurveKind> parseCurveKind(std::string_view s);
std::optional<Parameterization> parseParameterization(std::string_view s);
std::optional<EndCondition> parseEndCondition(std::string_view s);

/// A knot k_j with its handles: `in` is b-_2 of the segment ending here, `out` is b+_1 of the segment
/// starting here (absolute world positions). t is the knot's global parameter.
struct Knot {
  std::int64_t id = 0;
  Vec2 p{0.0};
  Vec2 in{0.0};
  Vec2 out{0.0};
  double t = 0.0;
  KnotMode mode = KnotMode::C1;
  bool operator==(const Knot&) const = default;
};

struct InterpolationSettings {
  Parameterization parameterization = Parameterization::Chordal;
  EndCondition end[2] = {EndCondition::Natural, EndCondition::Natural};
  std::optional<Vec2> startTangent;
  std::optional<Vec2> endTangent;
  bool operator==(const InterpolationSettings&) const = default;
};

struct CombSettings {
  bool on = false;
  std::optional<double> scale;  ///< World units^2, > 0; none means "auto".
  int density = 16;             ///< Teeth intervals per segment.
  bool operator==(const CombSettings&) const = default;
};

struct CurveStyle {
  double width = 2.0;             ///< Stroke width in screen pixels.
  std::string color = "#1f3a93";  ///< "#rrggbb".
  bool operator==(const CurveStyle&) const = default;
};

struct Curve {
  std::int64_t id = 0;
  bool closed = false;
  CurveKind kind = CurveKind::Handles;
  std::vector<Knot> knots;
  /// Parameter of the closing knot (k_0 reached again); meaningful only when closed, > knots.back().t.
  double tClose = 0.0;
  InterpolationSettings interpolation;
  CombSettings comb;
  CurveStyle style;
  bool operator==(const Curve&) const = default;
};

/// The world rectangle the editor shows (x0 < x1, y0 < y1).
struct WorldRect {
  double x0 = -1.5, y0 = -1.0, x1 = 1.5, y1 = 1.0;
  bool operator==(const WorldRect&) const = default;
};

/// The longest caption a document may carry, in bytes of UTF-8: a sentence, not a text (FORMAT.md extension
/// of version 1, docs/cli.md).
inline constexpr std::size_t kMaxCaptionBytes = 500;

/// Which curves of a time-series plot the editor shows under the canvas (the overlays' `plots`).
struct OverlayPlots {
  bool speed = false;      ///< ‖x′(t)‖ against t.
  bool curvature = false;  ///< κ(t) against t.
  bool arcLength = false;  ///< κ against arc length.
  bool operator==(const OverlayPlots&) const = default;
};

/// What the canvas draws over the curves to show their continuity (FORMAT.md extension of version 1,
/// docs/cli.md `overlays`), and where the parameter cursor is. Ids that name no curve or knot are kept as they
/// are and draw nothing. Not part of any curve: editing and undo leave it as it is, like the view.
struct OverlaySettings {
  std::optional<std::int64_t> curve;  ///< The curve the cursor runs on.
  double t = 0.0;                     ///< The cursor, a global parameter of that curve.
  bool particle = false;     ///< The particle at x(t), its velocity and acceleration arrows, the osculating circle.
  bool decasteljau = false;  ///< De Casteljau's polygons at the cursor, on the segment under it.
  bool hodograph = false;    ///< The hodograph of that segment in an inset.
  std::optional<std::int64_t> construction;  ///< The knot whose joint constructions are drawn.
  bool parameterizations = false;            ///< An interpolate curve under the other four parameterizations too.
  /// Which of them are drawn while `parameterizations` is on, indexed by core::Parameterization (the curve's
  /// own is the curve itself, drawn whatever its flag says). Written only while on and not all true.
  std::array<bool, 5> parameterizationShown = {true, true, true, true, true};
  bool parameterizationCombs = false;  ///< Each of those shown with its curvature comb, in its colour.
  bool influence = false;              ///< Segments tinted by how far a drag moved them.
  OverlayPlots plots;
  std::optional<double> velocityScale;      ///< World units per (world units per unit t), > 0; none = auto.
  std::optional<double> accelerationScale;  ///< The same per unit t²; none = auto.
  bool operator==(const OverlaySettings&) const = default;
};

struct Document {
  WorldRect view;
  /// One line the editor shows with the document (what an example shows); empty when there is none. At most
  /// kMaxCaptionBytes of UTF-8, without control characters or line breaks. Not part of any curve: editing
  /// and undo leave it as it is.
  std::string caption;
  /// The continuity overlays and the parameter cursor; the defaults (all off) are not written.
  OverlaySettings overlays;
  std::vector<Curve> curves;
  bool operator==(const Document&) const = default;

  /// One more than the largest id in use (knots and curves share one id space).
  std::int64_t nextId() const;
};

/// The cubic Bezier spline of a curve: segment j runs k_j, out_j, in_{j+1}, k_{j+1} over [t_j, t_{j+1}]; a
/// closed curve adds the closing segment k_{n-1}, out_{n-1}, in_0, k_0 over [t_{n-1}, tClose]. Knots are the
/// knots' t (then tClose when closed). A curve with fewer knots than a segment needs gives no segments.
BezierSpline2 toSpline(const Curve& c);

}  // namespace continuum::core
