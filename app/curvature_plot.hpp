// The editor's curve plots (MATH.md §7, issues 12 and 13): a quantity of one curve, its signed curvature κ or
// its speed ‖x′(t)‖, against its global parameter t or against its arc length s; its joints marked with their
// measured (C, G), a jump of the quantity drawn as a vertical step at its joint, and a cursor linked both ways
// to a marker on the canvas. Three parts, each usable alone:
//  - PlotSeries: κ and the speed sampled along the curve (once, for every plot of it), its joints with their
//    one-sided values κ⁻, κ⁺ and ‖x′⁻‖, ‖x′⁺‖ and their (C, G) (core::classifyJoint), and the maps between an
//    abscissa of the plot and a place on the curve (segment and u, the point). update() follows the
//    document's curve and resamples (and classifies) only the segments (joints) that changed, so that it can
//    run every frame, a drag included;
//  - layoutPlot: what is drawn, in screen pixels, for one frame rectangle and quantity: the polyline reduced
//    to at most four vertices per pixel column (so that drawing costs the plot's width, not the curve's
//    length), the joint marks, the ticks;
//  - drawCurvaturePlot: the ImGui widget, which draws a PlotPicture and reports what the pointer did.
//
// Units and spaces: t is the knots' own parameter (core::Knot::t, then Curve::tClose); s is arc length from
// the curve's first knot in world units; κ is in 1 / world units, positive where the curve turns left; the
// speed ‖x′(t)‖ is in world units per unit of t (‖y′(u)‖ / Δ of the segment, MATH.md §2). Screen pixels are
// ImGui's (y down). A place on the curve is a core::SplineParam of core::toSpline's segments: segment j runs
// from knot j to knot j + 1 (a closed curve's last one back to knot 0).
//
// Each frame the plot is shown, the editor
//   series.update(curve, state.widthPx);  // compares the knots (O(n)), resamples what changed
//   input.marker = <the canvas's hit on this curve: segment and u>;  input.holdRange = <a drag is on>;
//   const PlotResult r = drawCurvaturePlot("curvature plot", series, state, input, width, height);
//   if (r.hovered) <mark series.point(*r.hovered) on the canvas>;
// Several plots of one series (speed against t, κ against t, κ against s, stacked) are several calls in one
// window, each with its own id and PlotState (PlotState::quantity, PlotState::axis), the same series and the
// same marker; PlotState::widthPx of any of them (they share a width) is what update() wants.
// (docs/performance.md, "Curvature plot", has what each step costs on a 10⁴-knot curve.)
//
// Includes no GL, GLFW or ImGui header (only curvature_plot.cpp includes ImGui).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/ui_style.hpp"
#include "core/bezier.hpp"
#include "core/document.hpp"
#include "core/spline.hpp"
#include "render/image.hpp"

namespace continuum::app {

enum class PlotAxis { T, ArcLength };

/// What a plot shows against its axis: the signed curvature κ, or the speed ‖x′(t)‖ in the global t.
enum class PlotQuantity { Curvature, Speed };

/// A joint's κ⁻ and κ⁺ count as different (a jump, drawn in the jump colour) when they differ by more than
/// this times max(|κ⁻|, |κ⁺|, 1 / e), e the larger extent of the two segments' control points (the floor keeps
/// a rounding difference of two values near zero from counting). A correct C² fit's relative curvature residuals
/// are a few 1e-8 (core/tolerances.hpp), far below it; a step of 1e-4 of the larger |κ| is less than a pixel
/// on any plot whose range holds that κ, so every jump that can be seen is marked, and some that cannot.
inline constexpr double kPlotJumpRelative = 1e-4;
/// The speed's rule is the same with the floor e / Δ, Δ the longer of the two segments' intervals (the speed
/// that crosses the segments' extent in one interval): ‖x′⁻‖ and ‖x′⁺‖ differ when they differ by more than
/// kPlotJumpRelative times max(‖x′⁻‖, ‖x′⁺‖, e / Δ). A C¹ joint's speeds agree to rounding; a G¹ joint whose
/// handle lengths are not in the ratio of the intervals jumps. A retracted handle's side is 0 exactly.

/// A κ range narrower than this over the curve's extent is rounding (κ of a straight curve comes out as
/// about 1e-16 / extent): the plot shows it flat at 0 rather than magnify the noise to its full height.
inline constexpr double kPlotFlatRelative = 1e-9;

/// Samples are spaced about this many pixels apart where a segment is wide enough: κ of a cubic is smooth
/// within a segment, and straight pieces this short follow it within a pixel.
inline constexpr double kPlotPixelsPerInterval = 2.0;
/// At most this many sample intervals in one segment (a curve of one segment on a very wide plot).
inline constexpr int kPlotMaxIntervals = 256;

/// κ and the speed at one place on the curve.
struct PlotSample {
  int segment = 0;
  double u = 0.0;  ///< Local parameter in the segment.
  double t = 0.0;  ///< Global parameter (exactly the knot's t at u = 0 and u = 1).
  double s = 0.0;  ///< Arc length from the curve's start, world units.
  /// None where κ is undefined even after moving inside: a segment whose control points all coincide.
  std::optional<double> kappa;
  /// ‖x′(t)‖ at u (world units per unit of t): ‖y′(u)‖ / Δ, 0 exactly at the end of a retracted handle. None
  /// only where that quotient is not a finite number.
  std::optional<double> speed;
  /// Moved core::kRetractedEndInset inside from an end where a retracted handle leaves κ undefined (MATH.md
  /// §2: plots stop just inside the segment there). Its κ is large (κ grows like 1/u towards such an end); the
  /// κ range leaves it out, so that it is drawn running off the plot. Its speed is the speed at its u (small:
  /// the speed goes to 0 like u there).
  bool inset = false;

  double abscissa(PlotAxis axis) const { return axis == PlotAxis::T ? t : s; }
  const std::optional<double>& value(PlotQuantity q) const { return q == PlotQuantity::Curvature ? kappa : speed; }
};

/// A joint: where two segments meet at a knot.
struct PlotJoint {
  int knot = 0;          ///< The knot (index in Curve::knots); 0 for the closing joint.
  bool closing = false;  ///< The closing joint of a closed curve: at the end of the plot (t = tClose, s = the
                         ///< curve's length) and, the curve being periodic, at its start too.
  double t = 0.0;
  double s = 0.0;
  std::optional<double> before;  ///< κ⁻, at the end of the segment ending here; none at a retracted handle.
  std::optional<double> after;   ///< κ⁺, at the start of the segment starting here; none at a retracted handle.
  bool jump = false;             ///< κ⁻ and κ⁺ differ (kPlotJumpRelative), or one of them is undefined.
  /// ‖x′⁻‖ = ‖y′₋(1)‖ / Δ₋ at the end of the segment ending here and ‖x′⁺‖ = ‖y′₊(0)‖ / Δ₊ at the start of the
  /// one starting here (exact end derivatives, MATH.md §2); 0 exactly at a retracted handle. None only where
  /// the quotient is not finite.
  std::optional<double> speedBefore, speedAfter;
  bool speedJump = false;  ///< ‖x′⁻‖ and ‖x′⁺‖ differ (kPlotJumpRelative, the speed's floor), or one is undefined.
  /// The joint's measured (C, G), core::classifyJoint of its two segments at kDefaultJointTolerance (the
  /// inspector's and `check`'s numbers); -1 for a gap. None when the series does not classify its joints.
  std::optional<int> C, G;

  double abscissa(PlotAxis axis) const { return axis == PlotAxis::T ? t : s; }
  const std::optional<double>& valueBefore(PlotQuantity q) const {
    return q == PlotQuantity::Curvature ? before : speedBefore;
  }
  const std::optional<double>& valueAfter(PlotQuantity q) const {
    return q == PlotQuantity::Curvature ? after : speedAfter;
  }
  bool jumps(PlotQuantity q) const { return q == PlotQuantity::Curvature ? jump : speedJump; }
};

/// "C¹G²" for a joint's (C, G) (superscripts 0, 1, 2; "gap" for -1); empty when it has none.
std::string continuityLabel(const PlotJoint& joint);

/// A range of the plotted quantity (κ in 1 / world units, or the speed), lo < hi.
struct KappaRange {
  double lo = -1.0;
  double hi = 1.0;
  bool operator==(const KappaRange&) const = default;
};

/// κ sampled along one curve of a document, kept up to date by update().
class PlotSeries {
 public:
  /// What an update did.
  struct Update {
    bool rebuilt = false;       ///< Everything was sampled again.
    int segmentsResampled = 0;  ///< Segments sampled again (all of them when rebuilt).
  };

  /// `classifyJoints`: fill PlotJoint::C and G (about 1 µs a joint, only for the joints whose segments
  /// changed); without it they stay none.
  explicit PlotSeries(bool classifyJoints = true) : classify_(classifyJoints) {}

  /// Follows `curve`. `widthPx` (>= 1) is the width of the plot in pixels; the sample density follows it,
  /// rounded up to a power of two so that a plot resized by a few pixels keeps its samples. Samples everything
  /// again on the first call, for another curve (by id), another segment count, a change of `closed` or of
  /// the rounded width; otherwise only the segments whose Bezier points or knot parameters changed (compared
  /// bit for bit with the knots, without building the spline), and the joints at their ends, each with as
  /// many samples as its share of
  /// the plot wants. A segment gets ceil(share * rounded width / kPlotPixelsPerInterval) intervals, 1 ...
  /// kPlotMaxIntervals, where share is the larger of its shares of t and of the arc length; so a curve of n
  /// segments has at most 2n + (rounded width) samples.
  Update update(const core::Curve& curve, int widthPx);

  /// No segments (no curve yet, or fewer knots than a segment needs).
  bool empty() const { return segments_.empty(); }
  std::int64_t curveId() const { return curveId_; }
  bool closed() const { return closed_; }
  int segmentCount() const { return static_cast<int>(segments_.size()); }
  /// In order along the curve; segment i's are samples()[firstSample(i) ... firstSample(i + 1)), the first at
  /// u = 0 and the last at u = 1 (or moved inside, PlotSample::inset). Where two segments meet, both have a
  /// sample at the joint's abscissa: a jump is a vertical step.
  const std::vector<PlotSample>& samples() const { return samples_; }
  int firstSample(int segment) const { return first_[segment]; }
  /// Interior joints in order (knots 1 ... n - 1), then the closing joint of a closed curve.
  const std::vector<PlotJoint>& joints() const { return joints_; }
  /// The abscissae the plot spans: [t_0, t_n] (t_n = tClose when closed) or [0, length]. [0, 0] when empty.
  std::pair<double, double> domain(PlotAxis axis) const;
  double length() const { return empty() ? 0.0 : s0_.back(); }
  /// The κ range of the plot: from the least to the greatest κ of the samples that are neither undefined nor
  /// inset, always including 0, widened by 5 % of its span on each side. When that span is at most
  /// kPlotFlatRelative / e, e the extent of the curve's control points (a straight curve, whose κ is rounding),
  /// [-1 / e, 1 / e] instead (the κ of a circle as large as the curve); [-1, 1] without samples or extent.
  KappaRange kappaRange() const { return range_; }
  /// The speed range of the plot: [0, 1.05 × the greatest speed of the samples]; [0, 1] when that is 0 (every
  /// control point coincides) or there are no samples.
  KappaRange speedRange() const { return speedRange_; }
  KappaRange range(PlotQuantity q) const { return q == PlotQuantity::Curvature ? range_ : speedRange_; }
  /// The range is a stand-in: κ is flat (the [-1 / e, 1 / e] above) or every speed is 0 (or there are no
  /// samples). Such a range says nothing of the values: a plot of several curves leaves it out of their
  /// sharedRange.
  bool flat(PlotQuantity q) const { return q == PlotQuantity::Curvature ? flatKappa_ : flatSpeed_; }

  // ---- Between the plot and the canvas. A SplineParam is clamped to the curve (segment to 0 ... n - 1, u to
  // [0, 1]); an abscissa to the domain. ----

  /// The abscissa of a place on the curve (arc length: to core::arcLength's tolerance, 1e-12 of the segment's
  /// extent).
  double abscissa(PlotAxis axis, core::SplineParam p) const;
  /// The place on the curve at an abscissa: the segment whose interval holds it ([t_i, t_{i+1}), the last one
  /// closed; segments of length 0 are never chosen along the arc length) and its u (along the arc length by
  /// core::parameterAtArcLength). abscissa(axis, locate(axis, x)) = x to within that tolerance.
  core::SplineParam locate(PlotAxis axis, double x) const;
  /// The point of the curve at p (world units).
  core::Vec2 point(core::SplineParam p) const;
  /// κ at p; none where undefined (core::curvature).
  std::optional<double> kappa(core::SplineParam p) const;
  /// ‖x′(t)‖ at p; none where not finite.
  std::optional<double> speed(core::SplineParam p) const;
  std::optional<double> value(PlotQuantity q, core::SplineParam p) const {
    return q == PlotQuantity::Curvature ? kappa(p) : speed(p);
  }

 private:
  struct Segment {
    core::CubicBezier2 bezier;
    double t0 = 0.0, t1 = 0.0;
    core::Vec2 lo{0.0}, hi{0.0};                 ///< Bounds of the control points.
    double extent = 0.0;                         ///< |hi - lo|.
    double tolerance = 0.0;                      ///< core::arcLength's: kArcLengthRelative (1e-12) of the extent.
    double length = 0.0;                         ///< Arc length, the sum of its sample intervals' lengths.
    std::optional<double> kappaStart, kappaEnd;  ///< Exact one-sided κ at u = 0 and 1.
    double kappaLo = 0.0, kappaHi = 0.0;         ///< Of its samples that are neither undefined nor inset, and 0.
    std::optional<double> speedStart, speedEnd;  ///< Exact one-sided speeds at u = 0 and 1.
    double speedHi = 0.0;                        ///< The greatest speed of its samples, and 0.
  };

  void rebuild(const core::Curve& curve, int density);
  /// Sets segment i's bounds and arc-length tolerance (its bezier set, b the same points) and returns its
  /// length.
  double measure(int i, const core::Bezier2& b);
  /// Appends the samples of segment i (measured; b its points, `whole` its length) to `out`, each with its arc
  /// length from the segment's start as s, as many as its share of the totals of t and arc length wants; sets
  /// its length (the sum of its intervals'), its end curvatures and its κ bounds.
  void sampleSegment(int i, const core::Bezier2& b, double whole, double totalT, double totalS,
                     std::vector<PlotSample>& out);
  /// After segments from `from` on changed: the prefix arc lengths, the samples' and joints' s, the κ range
  /// (O(segments + samples after `from`), no curve evaluated).
  void finish(int from);
  /// Joint `index` from its two segments (index j - 1 is the joint at knot j, n - 1 the closing joint).
  void setJoint(int index);

  bool classify_ = true;
  std::int64_t curveId_ = 0;
  bool closed_ = false;
  int density_ = 0;  ///< The rounded width the samples were chosen for; 0 before the first update.
  std::vector<Segment> segments_;
  std::vector<double> s0_;  ///< s0_[i] = arc length up to segment i; segmentCount() + 1 entries.
  std::vector<PlotSample> samples_;
  std::vector<double> localS_;  ///< Per sample: its arc length from its segment's start.
  std::vector<int> first_;      ///< segmentCount() + 1 entries.
  std::vector<PlotJoint> joints_;
  KappaRange range_;
  KappaRange speedRange_{0.0, 1.0};
  bool flatKappa_ = true, flatSpeed_ = true;
};

// ---- What is drawn ----

/// A rectangle in screen pixels (y down), x0 < x1 and y0 < y1.
struct PlotFrame {
  float x0 = 0.0f, y0 = 0.0f, x1 = 1.0f, y1 = 1.0f;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
};

/// Plot values to the frame's pixels and back: abscissa a0 at the left edge and a1 at the right, the range of
/// the quantity (`kappa`, whichever quantity it is) lo at the bottom and hi at the top.
struct PlotMapping {
  PlotAxis axis = PlotAxis::T;
  PlotQuantity quantity = PlotQuantity::Curvature;
  double a0 = 0.0, a1 = 1.0;
  KappaRange kappa;
  PlotFrame frame;

  double x(double abscissa) const;
  /// Not clamped: a value beyond the range lies outside the frame.
  double y(double value) const;
  double abscissaAt(double x) const;
};

/// The mapping of `series`' `quantity` along `axis` onto `frame` with value range `range` (a domain of width 0
/// is widened to [a0, a0 + 1]).
PlotMapping plotMapping(const PlotSeries& series, PlotAxis axis, KappaRange range, PlotFrame frame,
                        PlotQuantity quantity = PlotQuantity::Curvature);

struct PlotPoint {
  float x = 0.0f;
  float y = 0.0f;
};

struct PlotTick {
  double value = 0.0;
  float at = 0.0f;  ///< x (abscissa ticks) or y (value ticks), pixels.
};

/// A joint as drawn: at x, the value before it (κ⁻ or ‖x′⁻‖) at yBefore and after it at yAfter (the samples on
/// either side, as the polyline draws them, clamped like it).
struct PlotJointMark {
  int joint = 0;  ///< Index in PlotSeries::joints().
  float x = 0.0f;
  float yBefore = 0.0f;
  float yAfter = 0.0f;
  bool jump = false;       ///< The plotted quantity jumps here (PlotJoint::jumps).
  bool undefined = false;  ///< The value before or after undefined (κ at a retracted handle).
  /// Drawn as a line across the plot (with room about it: PlotLayoutOptions::jointLineSpacingPx), else as its
  /// marker on the bottom edge only.
  bool line = true;
  /// Its (C, G) label drawn at the top of its line: it has a line, a (C, G), and no other joint drawn within
  /// PlotLayoutOptions::jointLabelSpacingPx on either side.
  bool label = false;
};

struct PlotLayoutOptions {
  float jointSpacingPx = 8.0f;        ///< Joints closer than this to the last one drawn are left out, but jumps.
  float jointLineSpacingPx = 16.0f;   ///< A joint this far from the joints drawn beside it gets a line.
  float jointLabelSpacingPx = 40.0f;  ///< And a (C, G) label this far from them (the widget: the label's width).
  float xTickSpacingPx = 90.0f;       ///< About this far apart, on 1-2-5 steps.
  float yTickSpacingPx = 36.0f;
};

/// What the plot draws, in pixels. Every coordinate is finite; ys are clamped to the frame widened by its
/// height above and below (the drawing clips to the frame).
struct PlotPicture {
  /// The polyline of the quantity, in runs (a run breaks only where it is undefined): run r is points[runs[r] ...
  /// runs[r + 1]). Within a pixel column a run keeps its first, least, greatest and last points, so it has
  /// at most 4 points per column; a point equal to the one before it is left out.
  std::vector<PlotPoint> points;
  std::vector<int> runs;
  /// The joints drawn, in order; the closing joint twice, at the end of the series' domain and then at its
  /// start (the frame's right and left edges when the mapping spans that domain alone).
  std::vector<PlotJointMark> joints;
  std::vector<PlotTick> xTicks, yTicks;
  std::optional<float> zeroY;  ///< The line of value 0, when it lies in the frame.
  /// Where the polyline runs off the plot above the value range (clippedAbove) or below it: the x extents
  /// [from, to] of its runs of points beyond the frame's top (bottom) edge, in order.
  struct Span {
    float from = 0.0f, to = 0.0f;
  };
  std::vector<Span> clippedAbove, clippedBelow;
};

/// The picture of mapping.quantity along mapping.axis.
PlotPicture layoutPlot(const PlotSeries& series, const PlotMapping& mapping, const PlotLayoutOptions& options = {});

/// Values lo <= v <= hi on a step of 1, 2 or 5 times a power of ten, at most about `count` of them (count >= 1);
/// none when hi <= lo.
std::vector<double> niceTicks(double lo, double hi, int count);

// ---- The widget ----

/// Colours on the light panel (app/ui_style.hpp's high-contrast theme).
struct PlotColours {
  render::Rgb background = colours::kCanvas;
  render::Rgb frame = colours::kPanelBorder;
  render::Rgb zero = colours::kPanelBorder;
  render::Rgb grid{228, 232, 238};     ///< Tick lines: faint, under everything.
  render::Rgb joint{150, 157, 168};    ///< Joint lines and markers: between the grid and the frame.
  render::Rgb curve = colours::kText;  ///< The editor gives the series its curve's colour on the canvas.
  render::Rgb jump = colours::kError;
  render::Rgb cursor = colours::kText;  ///< Not a curve's colour: the line and dot stand out on any of them.
  render::Rgb text = colours::kText;
};

/// What the plot keeps from frame to frame (the editor owns it).
struct PlotState {
  PlotAxis axis = PlotAxis::T;                      ///< The user toggles it on the plot's first line.
  PlotQuantity quantity = PlotQuantity::Curvature;  ///< Set by the editor: which plot this is.
  int widthPx = 400;                    ///< The frame's width at the last draw: pass it to PlotSeries::update.
  std::optional<KappaRange> lastRange;  ///< The value range of the last draw,
  std::int64_t lastRangeCurve = 0;      ///< and the curve it was drawn for (a range is held only for it)
  PlotQuantity lastRangeQuantity = PlotQuantity::Curvature;  ///< and the quantity.
};

/// Another curve drawn in the same plot as the series the plot follows (issue 13: the curves a lecturer
/// compares, each in the colour it has on the canvas): under that series, thinner, its joints marked by small
/// triangles of its colour on the bottom edge. It takes no pointer: the cursor belongs to the plot's series.
struct PlotCurve {
  const PlotSeries* series = nullptr;
  render::Rgb colour{0, 0, 0};
  std::string name;  ///< In the legend.
};

/// The value range several curves share: the union of `ranges` (each a curve's own, PlotSeries::range), but
/// that one wild curve must not flatten the others. The tamer half of the curves (ceil(n / 2) by the span
/// hi - lo, the least first) set a core range (the union of theirs); the shared range goes no further than
/// kPlotWildSpans times the core's span beyond it on either side, and what lies beyond that runs off the plot
/// (marked clipped). One range is itself; none gives [-1, 1]. `whole` (the followed curve's range, the one the
/// cursor and the joints' labels belong to) is always inside the result: only the other curves run off.
inline constexpr double kPlotWildSpans = 0.5;
KappaRange sharedRange(const std::vector<KappaRange>& ranges, std::optional<KappaRange> whole = std::nullopt);

struct PlotInput {
  /// Where the canvas points on this curve (the editor's hit test: segment and u), drawn as the cursor when the
  /// pointer is not over the plot.
  std::optional<core::SplineParam> marker;
  /// Keep the last draw's value range (while a knot is dragged, so that the plot shows κ change instead of
  /// rescaling under the pointer); what leaves it runs off the plot.
  bool holdRange = false;
  float uiScale = 1.0f;
  PlotColours colours;  ///< colours.curve is the series' own (its colour on the canvas).
  /// The other curves drawn in the plot, in order (the last drawn on top of the others, all under the
  /// series). The plot's abscissa spans the union of their domains and the series', its value range is their
  /// sharedRange.
  std::vector<PlotCurve> others;
  /// The series' name in the legend. The legend (a line swatch and the name of each curve, the series' first,
  /// an arrow after the name of one that runs off the plot: ↑ above, ↓ below, ↕ both) is drawn on the axis
  /// toggle's line when `legend` is set and there are others; "+N" ends it when N names do not fit.
  std::string name;
  bool legend = false;
};

struct PlotResult {
  /// Where the pointer over the plot (or dragging on it after a press there) points on the curve, snapped to a
  /// joint within a few pixels: the canvas shows its marker there (PlotSeries::point).
  std::optional<core::SplineParam> hovered;
  bool clicked = false;  ///< The left button went down on the plot this frame (at `hovered`).
  bool axisChanged = false;
};

/// The text under the plot for a cursor at p: "t = …   s = …   κ = …"; with a joint (p at it) its "κ⁻ = …
/// κ⁺ = …" instead of κ, then its (C, G) when it has one ("   C¹G¹"). For the speed "|x′| = …", at a joint
/// "|x′⁻| = …   |x′⁺| = …   ratio = …" (‖x′⁺‖ / ‖x′⁻‖). "undefined" where a value is.
std::string plotReadout(const PlotSeries& series, core::SplineParam p, const PlotJoint* joint,
                        PlotQuantity quantity = PlotQuantity::Curvature);

/// Draws state.quantity's plot into the current ImGui window at the cursor, `width` x `height` screen pixels
/// in all: a line with the axis toggle (t / arc length), the plot, a line with the cursor's readout. Any size
/// works (a plot too small for its labels leaves them out). `id` must be unique in the window.
PlotResult drawCurvaturePlot(const char* id, const PlotSeries& series, PlotState& state, const PlotInput& input,
                             float width, float height);

}  // namespace continuum::app
