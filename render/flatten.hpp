// The renderer's CPU geometry: world -> framebuffer pixels, adaptive screen-space flattening of cubic Bezier
// runs and polylines (culled to the viewport, sub-pixel pieces merged), and stroke tessellation into
// triangles whose vertices carry distances for analytic anti-aliasing (shaders in assets/shaders/). Pure CPU:
// includes no GL header, so tests check every piece directly.
//
// Spaces. Inputs are in world units (y up). Everything produced is in framebuffer pixels: the View's screen
// coordinates times the pixel ratio, y down, pixel (c, r) covering [c, c + 1) x [r, r + 1), so its centre is
// (c + 0.5, r + 0.5).
//
// The stroke contract (FORMAT.md `render`): every inked pixel of a stroke of width w lies within w/2 + 1 px
// of the true curve, and every pixel within w/2 - 1 px of it is fully inked. The budget of that 1 px:
//   0.5  the coverage ramp of the fragment shader (coverage = clamp(w/2 + 0.5 - d, 0, 1));
//   0.2  kFlattenTolerancePx, the distance between the curve and its polyline, both ways;
//   0.2  kMiterExcessPx, how far a miter corner may reach beyond the round join it stands in for.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/types.hpp"
#include "render/scene.hpp"
#include "render/view.hpp"

namespace continuum::render {

/// Bound on the distance between a curve and its flattened polyline, framebuffer pixels, both ways (every
/// curve point lies this close to the polyline and every polyline point this close to the curve). Below
/// what anti-aliasing can show, and inside the 1 px slack of the stroke contract.
inline constexpr double kFlattenTolerancePx = 0.2;
/// The part of the tolerance spent on subdividing the curve; the rest is spent on merging sub-pixel pieces.
inline constexpr double kSubdivisionShare = 0.5;
/// Geometry reaches this far beyond a stroke's half width, pixels: the coverage ramp ends 0.5 px outside
/// the edge, so fragments further out would all be discarded.
inline constexpr double kAaFringePx = 0.5;
/// A miter join whose corner would stand further than this outside the round join it replaces becomes a
/// round join, pixels (about 30 degrees of turn for a 12 px stroke, 55 degrees for a 2 px one).
inline constexpr double kMiterExcessPx = 0.2;
/// Segments of a SegmentSet (comb teeth, ticks) whose both ends lie closer than this to those of the last
/// drawn segment are skipped, pixels. Teeth 1 px wide with 2 px between them still read as a comb, as its
/// teeth, and the tip envelope (a polyline through every tooth) keeps the comb's shape whatever the spacing;
/// denser teeth fill the band in and cost far more than their pixels: llvmpipe rasterizes a thin triangle
/// a 4 × 4 block at a time, so a 1 px wide tooth shades several times its area (docs/performance.md, "Editor
/// frame time": a comb of teeth 1 px apart was the largest part of a dense frame). Density and scale stay the
/// scene's; this only takes effect where a zoomed-out comb has teeth closer than 3 px.
inline constexpr double kSegmentSpacingPx = 3.0;
/// Strokes thinner than this are drawn this wide with their alpha scaled by width / kMinDrawnWidthPx, pixels.
inline constexpr double kMinDrawnWidthPx = 1.0;

/// World units -> framebuffer pixels: the View's screen mapping times the pixel ratio.
class PixelMap {
 public:
  /// `pixelRatio` > 0 framebuffer pixels per screen coordinate (1, or 2 on a high-DPI display).
  PixelMap(const View& view, double pixelRatio);

  /// World point (world units) -> framebuffer pixels.
  core::Vec2 toPixels(core::Vec2 world) const {
    return {pixelCentre_.x + (world.x - worldCentre_.x) * scale_, pixelCentre_.y - (world.y - worldCentre_.y) * scale_};
  }
  /// Framebuffer pixels -> world point (toPixels undone up to rounding).
  core::Vec2 toWorld(core::Vec2 pixels) const {
    return {worldCentre_.x + (pixels.x - pixelCentre_.x) / scale_,
            worldCentre_.y - (pixels.y - pixelCentre_.y) / scale_};
  }
  /// Framebuffer pixels per world unit.
  double pixelsPerUnit() const { return scale_; }
  double pixelRatio() const { return ratio_; }
  /// The View's canvas in framebuffer pixels.
  const ScreenRect& canvas() const { return canvas_; }

 private:
  core::Vec2 worldCentre_;
  core::Vec2 pixelCentre_;
  double scale_ = 1.0;
  double ratio_ = 1.0;
  ScreenRect canvas_;
};

struct FlattenOptions {
  /// Framebuffer pixels; see kFlattenTolerancePx.
  double tolerancePx = kFlattenTolerancePx;
  /// Framebuffer pixels: what is drawn. A piece whose control polygon's bounding box misses `clip` grown by
  /// `marginPx` on every side is dropped, and the run is broken there.
  ScreenRect clip;
  /// Pixels: at least what a stroke reaches beyond its centre line (half width + fringe), so that nothing
  /// dropped could have inked a pixel of `clip`.
  double marginPx = 0.0;
};

/// Polylines in framebuffer pixels: each run is points[first, first + count). A closed run joins its last
/// point back to its first (which is not repeated). A run of one point is a dot (a piece shorter than the
/// tolerance); it is drawn as a disc of the stroke width.
struct FlatPath {
  struct Run {
    std::uint32_t first = 0;
    std::uint32_t count = 0;
    bool closed = false;
  };
  std::vector<core::Vec2> points;
  std::vector<Run> runs;

  void clear() {
    points.clear();
    runs.clear();
  }
};

/// Appends the visible part of the piecewise cubic b_0 ... b_{3n} (world units; n >= 1, so 3n + 1 points;
/// when `closed`, b_{3n} == b_0) to `out` as runs. Each cubic is mapped to pixels, split in halves while
/// Wang's bound asks for more than a few chords or it spans more than kMaxPieceSpanPx, and cut into the
/// uniform chords that bound asks for; consecutive points are merged while every dropped point stays within
/// the merge share of the tolerance of the chord that replaces it. Every point written is an end point of a
/// piece or a point of it by core's de Casteljau (evaluate(CubicBezier)), so it lies on the curve up to
/// rounding. A closed curve that is entirely kept gives one closed run; when culling cut it, the
/// pieces through b_0 are joined into one open run.
void flattenCubics(std::span<const core::Vec2> bezier, bool closed, const PixelMap& map, const FlattenOptions& options,
                   FlatPath& out);

/// Appends the visible part of a polyline (world units) to `out`: segments are clipped to the grown clip
/// rectangle (exactly: clipped ends lie on the segment) and sub-pixel pieces merged as above, to
/// options.tolerancePx. With `continueLastRun`, an open polyline whose first point is kept continues the
/// last run of `out` (a chord joins that run's last point to it): for polylines that meet, which the caller
/// checks.
void flattenPolyline(std::span<const core::Vec2> points, bool closed, const PixelMap& map,
                     const FlattenOptions& options, FlatPath& out, bool continueLastRun = false);

/// Scene polylines are exact, so they spend the tolerance on merging sub-pixel pieces (half) and on joining
/// polylines of one style whose ends lie this close (the other half), pixels.
inline constexpr double kPolylineMergePx = 0.5 * kFlattenTolerancePx;
inline constexpr double kPolylineJoinGapPx = 0.5 * kFlattenTolerancePx;

/// Pieces wider than this (pixels) are split before flattening, so that what lies outside the clip is culled
/// and the float vertices the GPU sees stay near the viewport (float spacing there < 0.001 px).
inline constexpr double kMaxPieceSpanPx = 4096.0;

/// Clips the segment a-b (pixels) to `rect` (Liang-Barsky). Returns false when nothing is left; otherwise
/// t0 <= t1 in [0, 1] are the parameters of the kept part, a + t (b - a).
bool clipSegment(core::Vec2 a, core::Vec2 b, const ScreenRect& rect, double& t0, double& t1);

// ---- Stroke tessellation ----

/// One vertex of a stroke triangle (28 bytes, the layout of assets/shaders/stroke.vert.glsl). The fragment
/// shader measures the distance of the pixel centre to the stroke's centre line as
///   d = length(max(-along, along - length, 0), across)
/// which the tessellator makes exact: across is the signed distance from the piece's centre-line segment
/// (linear over each quad, including miter quads), along the position past a cap's end.
struct StrokeVertex {
  float x = 0.0f, y = 0.0f;           ///< Framebuffer pixels.
  float along = 0.0f, across = 0.0f;  ///< Pixels, see above.
  float length = 0.0f;                ///< Pixels: the length of a capped segment, 0 for joined pieces.
  float halfWidth = 0.0f;             ///< Pixels: half the stroke width as the scene asked for it.
  std::uint32_t colour = 0;           ///< RGBA8, straight alpha, red in the lowest byte.
};
static_assert(sizeof(StrokeVertex) == 28);

/// Indexed triangles (three indices each) over `vertices`. Triangles are drawn in order, so the mesh keeps
/// the scene's draw order however many strokes it holds.
struct StrokeMesh {
  std::vector<StrokeVertex> vertices;
  std::vector<std::uint32_t> indices;

  void clear() {
    vertices.clear();
    indices.clear();
  }
  std::size_t triangleCount() const { return indices.size() / 3; }
};

struct StrokeStyle {
  double widthPx = 1.0;  ///< Framebuffer pixels, > 0.
  Rgba colour;
};

/// RGBA8 of a colour, red in the lowest byte (each channel clamped to [0, 1] and rounded).
std::uint32_t packColour(Rgba colour);

/// Tessellates every run of `path`, two triangles per piece: round caps at the ends of open runs (drawn by
/// the end pieces' own quads, extended by the reach), a miter join where it stays within kMiterExcessPx of a
/// round join and the pieces are long enough for it not to fold, otherwise a round join (a disc, two more
/// triangles; the pieces meet it with butt ends). A run of one point is a disc.
void strokePath(const FlatPath& path, const StrokeStyle& style, StrokeMesh& out);

/// One straight segment a-b (pixels) with round caps: one quad.
void strokeSegment(core::Vec2 a, core::Vec2 b, const StrokeStyle& style, StrokeMesh& out);

/// How far a stroke of `widthPx` (framebuffer pixels) reaches from its centre line: half the drawn width
/// (at least kMinDrawnWidthPx) plus the anti-aliasing fringe, pixels.
double strokeReach(double widthPx);

/// The culling and thinning of strokeSegments, one segment at a time, for a caller that must know which
/// segments of a sequence are drawn without drawing them (the scene builder leaves the others out of the
/// scene). A segment is skipped when both its ends lie within kSegmentSpacingPx of those of the last drawn
/// one, or when nothing of it is left after clipping to `clip` grown by the stroke's reach; skipped segments
/// do not count as the last drawn.
class SegmentThinner {
 public:
  /// `widthPx` framebuffer pixels (the scene's width times the pixel ratio); `clip` framebuffer pixels.
  SegmentThinner(const PixelMap& map, double widthPx, const ScreenRect& clip);
  /// Whether the segment a-b (world units) is drawn; if so, `pa` and `pb` are its ends clipped, in pixels.
  bool take(core::Vec2 a, core::Vec2 b, core::Vec2& pa, core::Vec2& pb);
  bool take(core::Vec2 a, core::Vec2 b) {
    core::Vec2 pa, pb;
    return take(a, b, pa, pb);
  }

 private:
  const PixelMap& map_;
  ScreenRect bounds_;
  core::Vec2 lastA_{0.0}, lastB_{0.0};
  bool have_ = false;
};

/// Comb teeth or ticks (world units, a[i] to b[i]): mapped to pixels, clipped to `clip` grown by the stroke's
/// reach, and thinned: a segment whose both ends lie within kSegmentSpacingPx of those of the last drawn one
/// is skipped (SegmentThinner). Returns how many were drawn.
std::size_t strokeSegments(std::span<const core::Vec2> a, std::span<const core::Vec2> b, const PixelMap& map,
                           const StrokeStyle& style, const ScreenRect& clip, StrokeMesh& out);

// ---- Grid ----

/// The grid's spacing at a zoom: minor lines every `minor` world units, of 10^k and 2·10^k the one nearest
/// (in log scale) to `targetPx` apart, so between targetPx/√5 and √5·targetPx; major lines every `major` =
/// the next power of ten (every 10th or 5th minor line).
struct GridSpacing {
  double minor = 1.0;
  double major = 10.0;
};
GridSpacing gridSpacing(double pixelsPerUnit, double targetPx);

/// Grid lines and axes over `clip` (pixels), one device pixel wide times the pixel ratio, centred on pixel
/// columns and rows so they stay crisp: minor lines, then major lines, then the two axes.
void gridMesh(const Grid& grid, const PixelMap& map, const ScreenRect& clip, StrokeMesh& out);

// ---- A whole scene ----

/// One glyph as the GPU draws it (24 bytes, the instance layout of assets/shaders/glyph.vert.glsl).
struct GlyphInstance {
  float x = 0.0f, y = 0.0f;  ///< Centre, framebuffer pixels: the pixel centre nearest the glyph's position.
  float radius = 0.0f;       ///< Half the glyph's size, framebuffer pixels.
  std::uint32_t fill = 0;    ///< RGBA8 as packColour.
  std::uint32_t outline = 0;
  std::uint32_t flags = 0;  ///< Bits 0-7 GlyphShape, bit 8 selected, bit 9 hovered.
};
static_assert(sizeof(GlyphInstance) == 24);
inline constexpr std::uint32_t kGlyphSelected = 1u << 8;
inline constexpr std::uint32_t kGlyphHovered = 1u << 9;

/// How far a glyph of radius r (pixels) reaches from its centre with its halos, pixels.
double glyphReach(double radius, double pixelRatio);

/// What one frame's geometry came to.
struct GeometryCounts {
  std::size_t curvePoints = 0;     ///< Flattened points of all curves.
  std::size_t polylinePoints = 0;  ///< Points of all polylines after clipping and merging.
  std::size_t segments = 0;        ///< Teeth and ticks drawn (after culling and thinning).
  std::size_t glyphs = 0;          ///< Glyphs drawn (after culling).
};

/// Everything the GPU draws for a scene: one stroke mesh in draw order (grid, comb teeth, polylines,
/// curves, ticks) and the glyphs.
struct SceneGeometry {
  StrokeMesh strokes;
  std::vector<GlyphInstance> glyphs;
  GeometryCounts counts;
  ScreenRect clip;  ///< Framebuffer pixels: the View's canvas within the framebuffer.
  FlatPath scratch;

  void clear() {
    strokes.clear();
    glyphs.clear();
    counts = {};
    scratch.clear();
  }
};

/// The framebuffer pixels a frame draws into: the map's canvas within a framebuffer of `framebufferWidth` x
/// `framebufferHeight` pixels (empty when they do not overlap).
ScreenRect canvasClip(const PixelMap& map, int framebufferWidth, int framebufferHeight);

/// Builds the geometry of `scene` seen through `view` on a framebuffer of `framebufferWidth` x
/// `framebufferHeight` pixels, `pixelRatio` framebuffer pixels per screen coordinate. Scene widths and sizes
/// are in screen pixels and are multiplied by the ratio. Reuses `out`'s storage.
void buildSceneGeometry(const Scene& scene, const View& view, int framebufferWidth, int framebufferHeight,
                        double pixelRatio, SceneGeometry& out);

}  // namespace continuum::render
