// The plain scene the renderer draws: arrays of curves, polylines, glyphs, combs and a grid, in world units,
// built by a pure function from document + view + style (app/scene_builder.hpp) and consumed by the
// Renderer (render/renderer.hpp). The renderer never sees the document or ImGui state; the scene never
// holds GL objects. Includes no GL header.
#pragma once

#include <cstdint>
#include <vector>

#include "core/types.hpp"

namespace continuum::render {

/// Straight (not premultiplied) sRGB colour with alpha, each channel in [0, 1].
struct Rgba {
  float r = 0.0f, g = 0.0f, b = 0.0f, a = 1.0f;
  bool operator==(const Rgba&) const = default;
};

/// "#rrggbb" -> colour (alpha 1), "#rrggbbaa" -> colour with alpha (hex digits of either case); opaque
/// black for anything else, including a null pointer.
Rgba parseHexColour(const char* hex);

/// A piecewise cubic Bezier stroke: points b_0 ... b_{3n} in world units (closed: b_{3n} == b_0). The
/// renderer flattens it adaptively in screen space (sub-pixel tolerance) and draws only what is visible.
struct CurveStroke {
  std::vector<core::Vec2> bezier;
  float widthPx = 2.0f;  ///< Stroke width in pixels, any value > 0 (anti-aliased).
  Rgba colour{0.12f, 0.23f, 0.58f, 1.0f};
  bool closed = false;
};

/// A polyline in world units (control polygons, handle lines, comb envelopes), anti-aliased, joined.
struct Polyline {
  std::vector<core::Vec2> points;
  float widthPx = 1.0f;
  Rgba colour{0.5f, 0.5f, 0.5f, 1.0f};
  bool closed = false;
};

/// Knot glyph shapes: one per handle mode, so shape and colour tell the mode (C⁰ square, G¹ diamond,
/// C¹ circle, G² triangle, C² ring), and a small disc for handles.
enum class GlyphShape : std::uint8_t { Square, Diamond, Circle, Triangle, Ring, HandleDot };

struct Glyph {
  core::Vec2 position{0.0};  ///< World units.
  GlyphShape shape = GlyphShape::Circle;
  float sizePx = 9.0f;  ///< Diameter-like size in pixels.
  Rgba fill{1.0f, 1.0f, 1.0f, 1.0f};
  Rgba outline{0.1f, 0.1f, 0.1f, 1.0f};
  bool selected = false;  ///< Drawn with a solid ring in Scene::selection around the shape.
  bool hovered = false;   ///< Drawn with a soft ring in Scene::hover (outside the selection ring if both).
};

/// Straight segments from a to b (comb teeth, joint ticks) in world units, all of one width and colour.
struct SegmentSet {
  std::vector<core::Vec2> a, b;
  float widthPx = 1.0f;
  Rgba colour{0.8f, 0.3f, 0.3f, 0.8f};
};

/// A background grid with adaptive spacing (about `targetSpacingPx` between minor lines, major every 5th
/// or 10th line at a power-of-ten step) and the world axes.
struct Grid {
  bool on = false;
  float targetSpacingPx = 25.0f;
  Rgba minor{0.92f, 0.93f, 0.95f, 1.0f};
  Rgba major{0.82f, 0.84f, 0.88f, 1.0f};
  Rgba axes{0.55f, 0.58f, 0.65f, 1.0f};
};

/// Everything one frame draws, in this order: background, grid, comb teeth and envelopes, control
/// polygons and handle lines, curves, glyphs.
struct Scene {
  Rgba background{1.0f, 1.0f, 1.0f, 1.0f};    ///< Fills the View's canvas (not the rest of the framebuffer).
  Rgba selection{0.09f, 0.09f, 0.11f, 1.0f};  ///< Ring around selected glyphs.
  Rgba hover{1.0f, 0.74f, 0.0f, 0.8f};        ///< Ring around the hovered glyph.
  Grid grid;
  std::vector<SegmentSet> combTeeth;
  std::vector<Polyline> polylines;  ///< Comb envelopes, control polygons, handle lines (under the curves).
  std::vector<CurveStroke> curves;
  std::vector<SegmentSet> ticks;  ///< Joint ticks (over the curves).
  std::vector<Glyph> glyphs;
};

}  // namespace continuum::render
