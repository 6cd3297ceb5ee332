// Document -> Scene: the pure function that decides what a frame shows (curves, control polygons and
// handles, knot glyphs by mode, curvature combs, the grid), shared by the editor's canvas and the `render`
// verb. CPU only: includes no GL, GLFW or ImGui header, and tests check its output directly.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "core/document.hpp"
#include "render/flatten.hpp"
#include "render/scene.hpp"
#include "render/view.hpp"

namespace continuum::app {

/// The knot glyph of each handle mode: shape and colour tell the mode (UX.md), in one legend-ready palette.
struct ModeStyle {
  const char* symbol;  ///< "C⁰", "G¹", ...
  const char* label;   ///< The maths' name, then the designer's word: "C⁰ corner".
  render::GlyphShape shape;
  render::Rgba fill;
};
ModeStyle modeStyle(core::KnotMode mode);

/// What every knot glyph shares: its size (render::Glyph::sizePx, times SceneOptions::uiScale) and its
/// outline. The editor's legend draws its icons with these too.
inline constexpr float kKnotGlyphSizePx = 11.0f;
inline constexpr render::Rgba kKnotGlyphOutline{20 / 255.0f, 20 / 255.0f, 20 / 255.0f, 1.0f};

/// What a scene is going to be drawn through: the View and the pixel ratio of the frame (framebuffer pixels
/// per screen coordinate, as render::Renderer::draw takes it). The canvas is taken to lie within the
/// framebuffer.
struct SceneView {
  render::View view;
  double pixelRatio = 1.0;
};

struct SceneOptions {
  bool grid = false;
  bool knots = false;    ///< Knot glyphs.
  bool polygon = false;  ///< Control polygons and handles.
  bool comb = false;     ///< Curvature combs of every curve (besides those the document turns on, in editor style).
  std::optional<double> combScale;  ///< World units²; none = each curve's own setting, else auto.
  float strokeWidthPx = 2.0f;       ///< Used unless editor style.
  /// Draw as the editor's canvas does: the document's colours, widths and comb settings, knots, handles
  /// and grid. Without it only the flags above decide, with dark strokes on white (FORMAT.md `render`).
  bool editorStyle = false;
  bool editorGrid = true;  ///< In editor style, the grid (the editor's `#` turns it off).
  /// The editor's UI scale (a high-dpi screen, a lecture hall): knot and handle glyph sizes are multiplied by
  /// it, and in editor style every stroke width too (curves, handle lines, combs), so that the canvas grows
  /// with its text. Positions do not change.
  float uiScale = 1.0f;
  /// What stroke widths are multiplied by: the UI scale in editor style, else 1.
  float widthScale() const { return editorStyle ? uiScale : 1.0f; }
  std::set<std::int64_t> selected;  ///< Knot ids drawn selected.
  std::optional<std::int64_t> hovered;
  /// The view the scene is going to be drawn through, if known. Then the scene costs memory in proportion to
  /// the pixels it covers, not to the segments behind it: what lies off the canvas (beyond the reach of its
  /// strokes and glyphs) is left out, and what is finer than a pixel is merged:
  ///  - runs of curve segments smaller than kMergePx are flattened with half the renderer's tolerance and
  ///    stored as the straight pieces that come out (the renderer spends the other half), a stroke ending
  ///    where such a run leaves the canvas;
  ///  - comb teeth and joint ticks are left out where the renderer would skip them (render::SegmentThinner);
  ///    where more than kTeethPerPixel teeth start within kMergePx of one another, or whole segments are
  ///    that small, only the teeth of the greatest and of the least curvature among them are kept (the
  ///    longest on either side), and of the ticks the longest; the tip envelope then runs through the
  ///    teeth kept;
  ///  - of the knot glyphs of one mode whose centres fall in one cell of kGlyphCellFraction of the glyph's
  ///    size (a square on a grid through the pixel origin, at least a pixel) only the first is kept (selected
  ///    and hovered ones are always kept); the same for handle dots in cells of their size; of handle lines
  ///    shorter than a pixel, one per pixel;
  ///  - a handle that lies within the knot glyph's radius of its knot (kKnotGlyphSizePx / 2 times the UI
  ///    scale) is not drawn, neither its dot nor its half of the handle line, unless the knot is selected:
  ///    it would sit on the knot glyph, and a press there picks the knot.
  /// Where nothing is finer than that, the scene draws through the view exactly as the scene built
  /// without it.
  std::optional<SceneView> view;
};

/// Glyphs merge in square cells of this fraction of their size: of the glyphs of one shape (one knot mode, or
/// handle dots) whose centres fall in one cell only the first is drawn. Two centres in one cell are less than
/// half the glyph's size apart (the cell's diagonal, 0.35 √2 = 0.495), so glyphs that overlap by less than
/// half are never merged, and a knot never hides a knot of another mode. The crowd still shows as a crowd of
/// glyphs, of its modes' shapes and colours, and each glyph kept is drawn where its knot is; drawing every one
/// of 10⁴ knots 2 px apart would shade each pixel there many times over for a picture that shows the same
/// (docs/performance.md, "Editor frame time").
inline constexpr double kGlyphCellFraction = 0.35;

/// Base points of teeth (and joints of ticks) within this many pixels of the first of a group count as one
/// place on screen.
inline constexpr double kMergePx = 1.0;
/// More teeth than this in one place (kMergePx) are merged; so are ticks.
inline constexpr int kTeethPerPixel = 8;

// ---- The parts of a scene, shared by SceneBuilder (a whole document) and SceneCache (chunks of curves) ----

/// Whether knot i of `c` has a used `in` (`out`) handle: every knot but an open curve's first (last), whose
/// handle on that side belongs to no segment.
bool hasIn(const core::Curve& c, std::size_t i);
bool hasOut(const core::Curve& c, std::size_t i);
/// Segment j of a curve (knot j to knot j + 1, wrapping) as core::toSpline makes it, into `out`, reusing its
/// storage: what a loop over many segments calls instead of core::segmentOf, which allocates a new one.
void segmentOf(const core::Curve& c, std::size_t j, core::Bezier2& out);

/// One segment's comb curvature, compactly: the extremes at its teeth with the index of the first tooth
/// that has each, and the curvature at its ends (what merging teeth needs without computing them).
struct SegmentCurvature {
  double min = 0.0, max = 0.0;
  float first = 0.0f, last = 0.0f;
  std::uint16_t argMin = 0, argMax = 0;
};
/// core::combToothCurvatures of segment j of `curve` (from knot j to knot j + 1), compactly.
SegmentCurvature segmentCurvature(const core::Curve& curve, std::size_t j, int density);

/// What a picture of one curve's comb needs, whatever the view: whether it is drawn, its scale and density,
/// and the curvature of every segment.
struct CurveComb {
  bool on = false;
  double scale = 0.0;  ///< World units² (a tooth is scale x curvature long).
  int density = 16;
  std::vector<SegmentCurvature> segments;

  /// World units: the longest tooth of segment s.
  double longestTooth(std::size_t s) const { return scale * std::max(segments[s].max, -segments[s].min); }
};
/// The comb of `curve` under `options`: drawn with SceneOptions::comb or, in editor style, when the curve
/// turns it on (and the curve has a segment); scale options.combScale, else the curve's, else the automatic
/// scale of the whole curve (its longest tooth 15 % of its control extent).
CurveComb curveComb(const core::Curve& curve, const SceneOptions& options);

/// Segments of a curve: knots - 1, or knots when closed (none without knots). Segment j runs from knot j to
/// knot j + 1 (the last of a closed curve back to knot 0).
std::size_t segmentCount(const core::Curve& curve);

/// What a run of one curve draws, kind by kind, each in the order a scene holds it: among the polylines the
/// tip envelopes, then the handle lines; among the glyphs the handle dots, then the knot glyphs.
struct CurvePart {
  std::vector<render::Polyline> polylines;
  std::size_t handleLinesFrom = 0;           ///< polylines[handleLinesFrom ...] are handle lines.
  std::vector<std::size_t> handleLineKnots;  ///< The knot (index in the curve) of each handle line.
  render::SegmentSet teeth, ticks;
  std::vector<render::Glyph> glyphs;
  std::size_t knotGlyphsFrom = 0;  ///< glyphs[knotGlyphsFrom ...] are knot glyphs.
  /// Through a view, where the tip envelope meets the run's ends: `open` when it reaches the run's first
  /// (head) or last (tail) segment unbroken, `tip` its point there, `exact` whether that tip is a tooth kept
  /// as it is (not one merged into a place). A whole build would join the tail of one run to the head of the
  /// next unless both are exact.
  struct EnvelopeEnd {
    bool open = false, exact = true;
    core::Vec2 tip{0.0};
  };
  EnvelopeEnd head, tail;
};

/// Emits the parts of curves for a scene through a view (SceneOptions::view) or without one, with the
/// culling and merging that SceneOptions::view describes. Knot glyphs, handle dots and sub-pixel handle lines
/// are merged across everything one emitter emits (one per cell: the first one it is given); comb teeth and
/// ticks are merged within one call of comb(). Holds a reference to `options`.
class PartEmitter {
 public:
  /// `cellArea` (framebuffer pixels), if given, bounds the pixels that glyph merging tracks: an emitter of a
  /// small part of a curve whose glyphs all lie within it keeps its memory small.
  PartEmitter(const SceneOptions& options, const std::optional<SceneView>& view,
              const std::optional<render::ScreenRect>& cellArea = std::nullopt);
  ~PartEmitter();
  PartEmitter(const PartEmitter&) = delete;
  PartEmitter& operator=(const PartEmitter&) = delete;

  /// The view's pixel map, or null without a view.
  const render::PixelMap* map() const { return map_ ? &*map_ : nullptr; }
  /// The canvas in framebuffer pixels, and framebuffer pixels per screen coordinate (with a view).
  const render::ScreenRect& clip() const { return clip_; }
  double ratio() const { return ratio_; }
  /// The comb of segments [first, last) of `curve` (teeth, ticks at the joints where they start, tip
  /// envelopes), before marks(). Without a view only the whole curve (0, segmentCount).
  void comb(const core::Curve& curve, const CurveComb& comb, std::size_t first, std::size_t last, CurvePart& out);
  /// Handle lines and dots (with the control polygon) and knot glyphs (with knots) of knots [first, last).
  void marks(const core::Curve& curve, std::size_t first, std::size_t last, CurvePart& out);
  /// The stroke of `count` segments from segment `first` on (wrapping past the end of a closed curve),
  /// closed when it is a whole closed curve; none through a view it does not reach.
  std::optional<render::CurveStroke> stroke(const core::Curve& curve, std::size_t first, std::size_t count) const;
  /// The same into `out` (whose storage it reuses); false, with `out` unspecified, when there is none.
  bool stroke(const core::Curve& curve, std::size_t first, std::size_t count, render::CurveStroke& out) const;

  /// Whether a knot glyph, a handle dot or a handle line (of the knot at `knot`) that marks() emitted is kept
  /// among what this emitter has kept: marks() asks these of everything it emits, and an emitter that merges
  /// the output of several others asks them again of theirs, in the scene's order.
  bool keepKnotGlyph(const render::Glyph& g);
  bool keepHandleDot(const render::Glyph& dot);
  bool keepHandleLine(const render::Polyline& line, core::Vec2 knot);

  /// Framebuffer pixels beyond the canvas within which a curve's marks (its stroke, handle lines and glyphs;
  /// not its comb) may still ink the canvas, for a curve whose stroke is `strokeWidthPx` wide.
  double marksReachPx(float strokeWidthPx) const;
  /// The same for comb teeth, ticks and envelopes beyond their segments' control points grown by their
  /// longest tooth.
  double combReachPx() const;
  /// The stroke width of a curve in this scene (the document's in editor style).
  float strokeWidthOf(const core::Curve& curve) const;

  /// Removes from `part` the tip envelopes of which no piece reaches the canvas, which the renderer would
  /// not draw and a whole build keeps: what keeps parts for one view (SceneCache) need not hold them.
  void dropHiddenEnvelopes(CurvePart& part) const;
  /// The piece of tip envelope a whole build draws between two runs of one curve's segments, `after` right
  /// after `before`: from the tail of one to the head of the other when both reach the joint between them
  /// and not both tips there are kept exactly (CurvePart::EnvelopeEnd). Its width is scaled by `widthScale`
  /// (SceneOptions::widthScale).
  static std::optional<render::Polyline> envelopeJoin(const CurvePart& before, const CurvePart& after,
                                                      float widthScale);
  /// The scene without parts (background, grid).
  render::Scene emptyScene() const;
  /// Appends a whole curve's part to `scene`, each kind after what is there. (A part whose polylines and
  /// glyphs were the scene's, moved in before emitting, gives them back.)
  static void append(CurvePart&& part, render::Scene& scene);

 private:
  class CellSet;
  static constexpr int kKnotShapes = 5;  ///< render::GlyphShape Square ... Ring: one cell set each.
  /// Whether the handle at `handle` of knot `k` is drawn (its dot and its half of the handle line): through a
  /// view, not when it lies within the knot glyph's radius of the knot, unless the knot is selected.
  bool handleShown(const core::Knot& k, core::Vec2 handle) const;

  const SceneOptions& options_;
  std::optional<render::PixelMap> map_;
  render::ScreenRect clip_;
  double ratio_ = 1.0;
  std::unique_ptr<CellSet> knotCells_[kKnotShapes], dotCells_, lineCells_;
};

/// Builds scenes of one document, in two steps for a caller whose view depends on what is drawn (render's
/// automatic view): the construction computes what every picture of the document needs once (each comb's
/// scale and the curvature at its teeth, segment by segment), bounds() the extent of the scene, build() the
/// scene through a view. Holds a reference to the document, which must outlive it.
class SceneBuilder {
 public:
  SceneBuilder(const core::Document& doc, const SceneOptions& options);

  /// sceneBounds(build(std::nullopt)) without building it: the curves' tight bounds, handle and knot
  /// positions, comb bases and tips. Where a segment cannot reach beyond what is already known (the bounds
  /// of its control points grown by its longest tooth lie inside), it is not looked at closer.
  core::Box<2> bounds() const;
  /// The scene through `view` (SceneOptions::view); without a view, everything.
  render::Scene build(const std::optional<SceneView>& view) const;
  render::Scene build() const { return build(options_.view); }
  /// The comb of each curve (CurveComb::on false where none is drawn).
  const std::vector<CurveComb>& combs() const { return combs_; }

 private:
  const core::Document& doc_;
  SceneOptions options_;
  std::vector<CurveComb> combs_;  ///< One per curve of the document.
};

/// The scene of a document (SceneBuilder(doc, options).build()). Every number is in world units or pixels
/// as render/scene.hpp says.
render::Scene buildScene(const core::Document& doc, const SceneOptions& options);

/// Bounds of everything the scene draws, in world units (the curves' tight bounds, polylines, comb teeth
/// and ticks, glyph positions); empty for an empty scene.
core::Box<2> sceneBounds(const render::Scene& scene);

}  // namespace continuum::app
