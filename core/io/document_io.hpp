// Reading, validating and writing documents (FORMAT.md, version 1), detecting input kinds, and opening
// non-document inputs (a spline in `check` form) as documents. JSON stays inside the .cpp files.
// Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <string>
#include <string_view>

#include "core/document.hpp"
#include "core/result.hpp"

namespace continuum::core {

inline constexpr int kDocumentVersion = 1;

/// Parse and validate a document; refusals name the curve id and knot index (0-based), e.g.
/// "curve 4, knot 2: t does not increase (1.5 after 2)". Unknown fields are ignored. Required: format,
/// version, curves; per curve id, kind, knots (and t_close when closed); per knot id, p, t, and for `handles`
/// curves in, out, mode. Optional with the defaults of document.hpp: view, caption (an extension of version 1:
/// a string, refused rather than cut when it is longer than kMaxCaptionBytes or holds a control character or
/// line break: "caption must be one line without control characters (got \"a\nb\")"), overlays (an extension of
/// version 1: OverlaySettings, every field optional; "overlays: velocity_scale must be \"auto\" or positive (got
/// -1)"; ids that name nothing are kept), closed,
/// interpolation, comb, style; an `interpolate` curve's knots may omit in/out (then set to p) and mode (then
/// c2).
Result<Document> parseDocument(std::string_view json);

/// The rules parseDocument enforces beyond JSON structure, on a Document value: ids positive, at most 2^53 (kMaxId)
/// and unique (curves and knots share one space), at least 2 knots (3 when closed), t strictly increasing,
/// t_close > last t when closed, every number finite with |x| <= 1e15, view x0 < x1 and y0 < y1, comb scale
/// positive and density in [1, 4096], style width positive and color "#rrggbb", the caption valid UTF-8 of at
/// most kMaxCaptionBytes without control characters or line breaks, the overlays' ids positive and at most
/// kMaxId, their t finite and their scales positive.
Status validateDocument(const Document& d);

/// The document as JSON text (shortest round-trip numbers; parseDocument(serialize(d)) == d), one knot per
/// line. Refuses (with validateDocument's message) a document the reader would refuse, e.g. one holding a
/// non-finite number, instead of writing `null`. An open curve's t_close is written when it is not 0, the
/// caption when it is not empty (on its own line after the version), the overlays when they are not the defaults
/// (on one line after the view, every field but unset ids).
Result<std::string> serializeDocument(const Document& d);

/// Load / save a document file. loadDocument's parse errors are prefixed with the path; it reads documents
/// only (openFile opens every input kind).
Result<Document> loadDocument(const std::string& path);
Status saveDocument(const Document& d, const std::string& path);

enum class InputKind { Document, FitInput, Spline, Unknown };

/// Detect by content (FORMAT.md "Other inputs"): "format": "continuum-document" -> Document; a `points`
/// key -> FitInput; `control_points` or `segments` -> Spline; else Unknown (also for text that is not JSON
/// or not an object).
InputKind detectInputKind(std::string_view json);

/// What opening a file gives the editor or `render`: the document, and whether it was imported (then Save
/// behaves as Save As, so a script's input is never overwritten with another format).
struct OpenedInput {
  Document document;
  InputKind kind = InputKind::Document;
  bool imported = false;
};

/// Open any supported input. Errors: "unknown input kind", or the parser's message (text that is not JSON:
/// "not valid JSON: parse error at line L, column C: ...").
/// - A document opens as itself (imported = false), except that the t and handles of its `interpolate` curves
///   are derived (deriveInterpolation; parseDocument leaves them as read): its errors (coincident knots, a
///   clamped end without its tangent) refuse the document, naming the curve.
/// - A fit input opens as one `interpolate` curve through the points (2D only), with the file's
///   parameterization, end conditions, closed flag and clamped tangents; t and handles are those of `fit`;
///   modes c2.
/// - A spline (2D only, degree <= 3 per segment) opens as one `handles` curve per maximal run of segments
///   that meet (gap <= kMeetRelative * extent of all control points), lower degrees elevated exactly; each
///   joint's mode is what classifyJoints measures (C2 if C = 2, else G2 if G = 2, else C1, G1, C0); open ends
///   get c0. A closed spline whose joints all meet stays closed (t_close = its last knot; with fewer than 3
///   segments the longest is split in half until there are 3 knots).
/// Imported documents get fresh ids 1, 2, ... and view = bounding box of knots and handles + 5 % margin.
Result<OpenedInput> openInput(std::string_view json);

/// readFile + openInput; errors are prefixed with the path.
Result<OpenedInput> openFile(const std::string& path);

}  // namespace continuum::core
