// The one conversion between world and screen coordinates.
//
// World: world units, x to the right, y UP, double precision.
// Screen: window coordinates in pixels (ImGui's coordinates), origin at the window's top-left corner, y DOWN;
// pixel (c, r) covers [c, c + 1) x [r, r + 1). On high-DPI displays these are the window's screen
// coordinates, not framebuffer pixels.
// The canvas is the screen rectangle the view maps into. One uniform scale (pixels per world unit) for x and
// y; zoom 100 % is 100 pixels per world unit. The arithmetic matches FORMAT.md's `render` convention: a
// view fitted to [x0, x1] x [y0, y1] on a W x H canvas at the origin puts world x0 at screen x 0 and world x1
// at screen x W (one axis enlarged about the centre when the aspect ratios differ).
// Pure arithmetic: includes no GL, GLFW or ImGui header.
#pragma once

#include "core/types.hpp"

namespace continuum::render {

/// A rectangle in screen coordinates (pixels, y down): its top-left corner and its size.
struct ScreenRect {
  double x = 0.0;
  double y = 0.0;
  double width = 0.0;
  double height = 0.0;

  bool contains(core::Vec2 p) const { return p.x >= x && p.x < x + width && p.y >= y && p.y < y + height; }
  core::Vec2 centre() const { return {x + 0.5 * width, y + 0.5 * height}; }
  bool operator==(const ScreenRect&) const = default;
};

class View {
 public:
  /// Pixels per world unit at zoom 100 %.
  static constexpr double kPixelsPerUnitAt100 = 100.0;
  /// Scale limits (pixels per world unit) so that zooming can never reach 0 or infinity. The lower one lets a
  /// single pixel show everything a document may hold (coordinates within ±1e15, so extents up to ~2.9e15);
  /// the upper one keeps a pixel at least ~1e-12 world units wide, well above double rounding near the
  /// origin.
  static constexpr double kMinScale = 1e-16;
  static constexpr double kMaxScale = 1e12;

  /// 100 % zoom centred on the world origin, on an empty canvas.
  View() = default;
  /// `centre` in world units is drawn at the canvas centre; `scale` in pixels per world unit (clamped).
  View(ScreenRect canvas, core::Vec2 centre, double scale);

  /// The view that shows exactly `world` (lo < hi in x and y) filling `canvas`, the world box enlarged about
  /// its centre along one axis if the aspect ratios differ. A box of zero width or height is fitted by the
  /// other axis alone; a single point or an empty box keeps 100 % zoom.
  static View fitting(const core::Box<2>& world, ScreenRect canvas);
  /// The scale fitting() would use before clamping: pixels per world unit, infinite for a single point and
  /// 100 % for an empty box. A caller that must show exactly `world` compares it with the limits.
  static double scaleToFit(const core::Box<2>& world, ScreenRect canvas);
  /// Whether fitting(world, canvas) shows all of `world` at the scale it needs (no clamping).
  static bool canFit(const core::Box<2>& world, ScreenRect canvas);

  /// World point (world units) -> screen point (pixels).
  core::Vec2 toScreen(core::Vec2 world) const;
  /// Screen point (pixels) -> world point (world units).
  core::Vec2 toWorld(core::Vec2 screen) const;

  const ScreenRect& canvas() const { return canvas_; }
  /// World point at the canvas centre.
  core::Vec2 centre() const { return centre_; }
  /// Pixels per world unit.
  double scale() const { return scale_; }
  /// 1.0 at 100 %.
  double zoom() const { return scale_ / kPixelsPerUnitAt100; }
  /// The world rectangle the canvas shows.
  core::Box<2> visibleWorld() const;

  /// Moves the canvas on screen; the world point at the canvas centre and the scale stay.
  void setCanvas(ScreenRect canvas) { canvas_ = canvas; }
  /// Moves the picture by `delta` pixels on screen (a drag by delta).
  void panBy(core::Vec2 delta);
  /// Multiplies the scale by `factor` (> 0, the result clamped), keeping the world point under `screenPoint`.
  void zoomAt(core::Vec2 screenPoint, double factor);
  /// Sets the scale (pixels per world unit, clamped) keeping the world point under `screenPoint`.
  void setScaleAt(core::Vec2 screenPoint, double scale);

 private:
  ScreenRect canvas_;
  core::Vec2 centre_{0.0, 0.0};
  double scale_ = kPixelsPerUnitAt100;
};

}  // namespace continuum::render
