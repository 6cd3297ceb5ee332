// Document -> Scene: the pure function that decides what a frame shows (curves, control polygons and
// handles, knot glyphs by mode, curvature combs, the grid), shared by the editor's canvas and the `render`
// verb. CPU only: includes no GL, GLFW or ImGui header, and tests check its output directly.
#pragma once

#include <cstdint>
#include <optional>
#include <set>

#include <vector>

#include "core/document.hpp"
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

/// What every knot glyph shares: its size (render::Glyph::sizePx, times SceneOptions::glyphScale) and its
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
  /// Knot and handle glyph sizes are multiplied by this: the editor's UI scale, so that glyphs grow with its
  /// text on a high-dpi screen or in a lecture hall. Stroke widths stay as the document says.
  float glyphScale = 1.0f;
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
  ///  - of the knot glyphs whose centres fall in one pixel only the first is kept (selected and hovered
  ///    ones are always kept); the same for handle dots, and for handle lines shorter than a pixel.
  /// Where nothing is finer than that, the scene draws through the view exactly as the scene built
  /// without it.
  std::optional<SceneView> view;
};

/// Base points of teeth (and joints of ticks) within this many pixels of the first of a group count as one
/// place on screen.
inline constexpr double kMergePx = 1.0;
/// More teeth than this in one place (kMergePx) are merged; so are ticks.
inline constexpr int kTeethPerPixel = 8;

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

 private:
  /// A comb's per-segment curvature, compactly (the index of the extreme teeth and the ends' curvature
  /// as the merging needs them).
  struct SegmentCurvature {
    double min = 0.0, max = 0.0;
    float first = 0.0f, last = 0.0f;
    std::uint16_t argMin = 0, argMax = 0;
  };
  struct CurveComb {
    bool on = false;
    double scale = 0.0;
    int density = 16;
    std::vector<SegmentCurvature> segments;
  };

  const core::Document& doc_;
  SceneOptions options_;
  std::vector<CurveComb> combs_;  ///< One per curve of the document.

  friend class CombEmitter;
};

/// The scene of a document (SceneBuilder(doc, options).build()). Every number is in world units or pixels
/// as render/scene.hpp says.
render::Scene buildScene(const core::Document& doc, const SceneOptions& options);

/// Bounds of everything the scene draws, in world units (the curves' tight bounds, polylines, comb teeth
/// and ticks, glyph positions); empty for an empty scene.
core::Box<2> sceneBounds(const render::Scene& scene);

}  // namespace continuum::app
