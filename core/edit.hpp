// Editing operations on a Document (MATH.md §4): every change the editor makes goes through one of these.
// Each takes the document by reference and either applies the whole change and says what it did, or
// returns an error and leaves the document exactly as it was (bit for bit). Ids are stable: an operation
// never renumbers an existing curve or knot; new ones get Document::nextId() onwards.
//
// After every change of geometry the knots' modes hold again (`enforce`): G¹ and C¹ on the opposite handle,
// G² by the opposite handle's length only, maximal runs of C² knots re-solved as clamped (or periodic)
// interpolation (core/c2_runs). A mode that cannot be met degrades to the highest level that can be, keeps
// the old geometry for the rest, and is reported. No operation leaves a number that is not finite or beyond
// ±kMaxInputMagnitude; one that would is refused.
// Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/continuity.hpp"
#include "core/document.hpp"
#include "core/result.hpp"

namespace continuum::core {

/// Which point of a knot: the knot itself, its in handle (b⁻₂) or its out handle (b⁺₁).
enum class KnotPart { Point, In, Out };

/// A mode that could not be met, and what holds instead.
struct Degradation {
  std::int64_t knot = 0;
  KnotMode asked = KnotMode::C0;
  KnotMode reached = KnotMode::C0;  ///< The highest mode the knot's geometry now satisfies.
  std::string why;                  ///< One short line: "h would exceed 10x the chord", ...
  bool operator==(const Degradation&) const = default;
};

/// What an operation did.
struct EditReport {
  std::vector<Degradation> degradations;
  /// Knots whose stored mode the operation changed besides those it was asked to (dragging a derived handle
  /// of a C² knot makes it C¹; an Alt-drag makes a knot C⁰).
  std::vector<std::int64_t> modesChanged;
  /// Ids the operation created (curves and knots), in creation order.
  std::vector<std::int64_t> created;
  /// Curves whose content changed, were added or were removed.
  std::vector<std::int64_t> curvesTouched;
};

/// Restores every mode of a `handles` curve after `moved` points changed (indices into c.knots with the part
/// that moved; empty = check every knot, e.g. after a mode change). The moved points stay exactly where they
/// are. Knots next to a moved knot are restored on the side away from it. Degradations are reported, not
/// errors; the error cases (nothing changed) are a result that is not finite or beyond the magnitude limit.
/// An `interpolate` curve is re-derived instead (deriveInterpolation).
struct MovedPoint {
  int index = 0;
  KnotPart part = KnotPart::Point;
};
Result<EditReport> enforce(Curve& c, std::span<const MovedPoint> moved);

/// An `interpolate` curve's t (from its parameterization, t₀ kept) and handles (the C² interpolating spline
/// with its end conditions), derived from its knots' positions. Errors as `fit` (coincident knots, ...).
Status deriveInterpolation(Curve& c);

// ---- Curves ----------------------------------------------------------------------------------------------

/// Adds `curve` (at least 2 knots, 3 when closed; ids are assigned: curve first, then its knots in order;
/// its t must increase). The new curve is drawn on top (last).
Result<EditReport> addCurve(Document& d, Curve curve);

/// The pen: appends a knot at `p` after the last knot (`atStart`: before the first) of an open curve, with
/// t = t_prev + |p − p_prev| (before the first: t_first − chord; t may be negative). Without `handle` the knot
/// is C⁰ with both handles on the knot (a click). With it (a click-drag) the knot is C¹: its handle on the
/// side of travel (out, or in when atStart) is at `handle` and the other one is its mirror through p; the
/// handle towards the next knot, unused until one is appended, gets its C¹ length (the Δ ratio) then, so the
/// segment already drawn never changes. Refuses a point that coincides with the end knot.
Result<EditReport> appendKnot(Document& d, std::int64_t curveId, bool atStart, Vec2 p, std::optional<Vec2> handle);

/// Inserts a knot on segment `segment` of a curve at local parameter u ∈ (0, 1) by de Casteljau: the shape
/// does not change, Δ splits into uΔ and (1 − u)Δ, and every mode still holds exactly. The new knot is C²
/// when both ends of the segment are C² (it joins their run), else C¹ (the split is smooth; a C¹ knot keeps a
/// later drag local). An `interpolate` curve gains a knot at the split point and is re-derived (its shape then
/// changes a little, as any interpolation through one more point does).
Result<EditReport> insertKnot(Document& d, std::int64_t curveId, int segment, double u);

/// Deletes knots (MATH.md §4: Δ merges to Δⱼ₋₁ + Δⱼ; the kept handles scale by (Δⱼ₋₁+Δⱼ)/Δⱼ₋₁ and
/// (Δⱼ₋₁+Δⱼ)/Δⱼ, keeping the neighbours' velocities; their G²/C² are then restored). Deleting an end knot of
/// an open curve drops its segment. A curve left with fewer than 2 knots is removed; a closed curve left with 2
/// is opened.
Result<EditReport> deleteKnots(Document& d, std::span<const std::int64_t> knotIds);

/// Sets the mode of knots (of `handles` curves; knots of `interpolate` curves are refused) and enforces it.
Result<EditReport> setMode(Document& d, std::span<const std::int64_t> knotIds, KnotMode mode);

/// Break at a knot: an open curve is cut into two curves at it (the knot is duplicated, the copy gets a new
/// id and starts the second curve, which gets a new curve id); a closed curve is opened there (the knot
/// becomes both ends: it stays the first knot, a new copy is the last, at t_close). Refused at an end knot of
/// an open curve.
Result<EditReport> breakAt(Document& d, std::int64_t knotId);

/// Join two end knots: of one open curve (it closes, the two knots merge when they coincide, else a closing
/// segment joins them) or of two open curves (the second is appended to the first, reversed if needed,
/// with its t shifted to continue; coincident ends merge into one knot, else a straight segment joins them).
Result<EditReport> join(Document& d, std::int64_t knotA, std::int64_t knotB);

/// Close (a closing segment from the last knot to the first, t_close = t_last + chord) or open a curve.
Result<EditReport> setClosed(Document& d, std::int64_t curveId, bool closed);

/// Moves points. Each move puts one point exactly at `to`; moving a knot carries its two handles by the same
/// offset. Many moves at once (a selection dragged together) are applied first, then enforced once.
struct PointMove {
  std::int64_t knot = 0;
  KnotPart part = KnotPart::Point;
  Vec2 to{0.0};
};
Result<EditReport> movePoints(Document& d, std::span<const PointMove> moves);

/// Sets a knot's t; it must stay strictly between its neighbours' t (for the first knot of an open curve
/// below the second). The adjacent handles are rescaled so that the velocities stay (MATH.md §4).
Result<EditReport> setKnotT(Document& d, std::int64_t knotId, double t);

/// Sets the interval after a knot (Δ to the next knot, or to the closing knot) to delta > 0, shifting every
/// later t by the change; the adjacent handles are rescaled to keep the velocities.
Result<EditReport> setInterval(Document& d, std::int64_t knotId, double delta);

/// Switches a curve's kind. To `interpolate`: knots keep their positions, handles are derived. To `handles`:
/// the current handles are kept and every knot becomes C² (the interpolated shape is kept exactly).
Result<EditReport> setKind(Document& d, std::int64_t curveId, CurveKind kind);

/// Sets an `interpolate` curve's settings (parameterization, end conditions, clamped tangents) and
/// re-derives it.
Result<EditReport> setInterpolation(Document& d, std::int64_t curveId, const InterpolationSettings& settings);

// ---- Lookups ---------------------------------------------------------------------------------------------

/// Where a knot id lives: the curve's index in d.curves and the knot's index in its knots.
struct KnotLocation {
  int curve = -1;
  int knot = -1;
};
std::optional<KnotLocation> findKnot(const Document& d, std::int64_t knotId);
/// The index of a curve in d.curves.
std::optional<int> findCurve(const Document& d, std::int64_t curveId);

/// Every number of the document finite and within ±kMaxInputMagnitude.
bool allFinite(const Document& d);

// ---- A curve's segments and joints (what the operations and the editor's inspectors measure) --------------

/// Segments of a curve: n - 1 open, n closed (segment n - 1 is the closing one); 0 below two knots.
int segmentCount(const Curve& c);
/// Δ of segment i (t_{i+1} - t_i; the closing one t_close - t_{n-1}).
double intervalOf(const Curve& c, int i);
/// The cubic of segment i: k_i, out_i, in_{i+1}, k_{i+1} (indices mod n).
Bezier2 segmentOf(const Curve& c, int i);
/// Whether knot j joins two segments (every knot of a closed curve of 3 or more; the interior knots of an
/// open one).
bool hasJoint(const Curve& c, int j);
/// The classification of the joint at knot j (hasJoint(c, j)), default tolerance.
JointReport jointAt(const Curve& c, int j);
/// Whether a joint shows at least the orders a mode asks for (C0: C >= 0, G1: G >= 1, C1: C >= 1, G2: G >= 2,
/// C2: C >= 2).
bool meetsMode(KnotMode m, const JointReport& r);
/// The highest mode a joint satisfies (C2 if C = 2, else G2 if G = 2, else C1, G1, C0).
KnotMode reachedMode(const JointReport& r);

}  // namespace continuum::core
