// Document -> Scene: the pure function that decides what a frame shows (curves, control polygons and
// handles, knot glyphs by mode, curvature combs, the grid), shared by the editor's canvas and the `render`
// verb. CPU only: includes no GL, GLFW or ImGui header, and tests check its output directly.
#pragma once

#include <cstdint>
#include <optional>
#include <set>

#include "core/document.hpp"
#include "render/scene.hpp"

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
};

/// The scene of a document. Every number is in world units or pixels as render/scene.hpp says.
render::Scene buildScene(const core::Document& doc, const SceneOptions& options);

/// Bounds of everything the scene draws, in world units (the curves' tight bounds, polylines, comb teeth
/// and ticks, glyph positions); empty for an empty scene.
core::Box<2> sceneBounds(const render::Scene& scene);

}  // namespace continuum::app
