// The View (render/view.hpp): world <-> screen for the editor's canvas and `render`, fitting a rectangle,
// zooming at the cursor, panning, resizing the canvas. Expected values by hand from FORMAT.md's pixel
// convention (x0 -> column 0, y1 -> row 0, one scale for both axes).
#include <cmath>

#include <gtest/gtest.h>

#include "render/view.hpp"

namespace continuum {
namespace {

using core::Vec2;
using render::ScreenRect;
using render::View;

core::Box<2> box(double x0, double y0, double x1, double y1) {
  core::Box<2> b;
  b.add(Vec2{x0, y0});
  b.add(Vec2{x1, y1});
  return b;
}

// ---- View ----

TEST(View, FittingMapsTheRectangleOntoTheCanvasExactly) {
  // Same aspect ratio: world x0 -> screen 0, x1 -> W, y1 -> top, y0 -> bottom (FORMAT.md's pixel convention).
  const View v = View::fitting(box(-1.5, -1.0, 1.5, 1.0), ScreenRect{0, 0, 1200, 800});
  EXPECT_DOUBLE_EQ(v.scale(), 400.0);
  EXPECT_DOUBLE_EQ(v.toScreen({-1.5, 1.0}).x, 0.0);
  EXPECT_DOUBLE_EQ(v.toScreen({-1.5, 1.0}).y, 0.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.5, -1.0}).x, 1200.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.5, -1.0}).y, 800.0);
  // Pixel column c covers x in [x0 + c (x1 - x0) / W, ...]: its centre maps to c + 0.5.
  const double c = 37.0;
  EXPECT_NEAR(v.toScreen({-1.5 + (c + 0.5) * 3.0 / 1200.0, 0.0}).x, c + 0.5, 1e-9);
}

TEST(View, FittingEnlargesOneAxisAboutTheCentre) {
  // A square world rectangle on a wide canvas: y fills, x is enlarged about the centre.
  const ScreenRect canvas{100, 50, 800, 400};
  const View v = View::fitting(box(0.0, 0.0, 2.0, 2.0), canvas);
  EXPECT_DOUBLE_EQ(v.scale(), 200.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.0, 1.0}).x, 500.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.0, 1.0}).y, 250.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.0, 2.0}).y, 50.0);   // top edge of the canvas
  EXPECT_DOUBLE_EQ(v.toScreen({1.0, 0.0}).y, 450.0);  // bottom edge
  const core::Box<2> visible = v.visibleWorld();
  EXPECT_DOUBLE_EQ(visible.lo.x, -1.0);
  EXPECT_DOUBLE_EQ(visible.hi.x, 3.0);
  EXPECT_DOUBLE_EQ(visible.lo.y, 0.0);
  EXPECT_DOUBLE_EQ(visible.hi.y, 2.0);
}

TEST(View, DegenerateBoxesKeepAFiniteScale) {
  const ScreenRect canvas{0, 0, 400, 300};
  EXPECT_DOUBLE_EQ(View::fitting(box(0.0, 1.0, 4.0, 1.0), canvas).scale(), 100.0);  // a horizontal segment
  EXPECT_DOUBLE_EQ(View::fitting(box(2.0, 2.0, 2.0, 2.0), canvas).scale(), View::kPixelsPerUnitAt100);
  EXPECT_DOUBLE_EQ(View::fitting(core::Box<2>{}, canvas).scale(), View::kPixelsPerUnitAt100);
}

TEST(View, ScreenAndWorldRoundTrip) {
  const View v(ScreenRect{10, 20, 640, 480}, {3.25, -7.5}, 123.0);
  for (const Vec2 w : {Vec2{0, 0}, Vec2{3.25, -7.5}, Vec2{-100.125, 42.5}}) {
    const Vec2 back = v.toWorld(v.toScreen(w));
    EXPECT_NEAR(back.x, w.x, 1e-12 * (1 + std::abs(w.x)));
    EXPECT_NEAR(back.y, w.y, 1e-12 * (1 + std::abs(w.y)));
  }
  // y up in the world is y down on screen.
  EXPECT_LT(v.toScreen({3.25, 0.0}).y, v.toScreen({3.25, -1.0}).y);
}

TEST(View, ZoomAtKeepsThePointUnderTheCursor) {
  View v(ScreenRect{0, 0, 800, 600}, {0.0, 0.0}, 100.0);
  const Vec2 cursor{612.0, 77.0};
  const Vec2 before = v.toWorld(cursor);
  v.zoomAt(cursor, 1.2);
  EXPECT_DOUBLE_EQ(v.scale(), 120.0);
  const Vec2 after = v.toWorld(cursor);
  EXPECT_NEAR(after.x, before.x, 1e-12);
  EXPECT_NEAR(after.y, before.y, 1e-12);
  v.zoomAt(cursor, 1e30);
  EXPECT_DOUBLE_EQ(v.scale(), View::kMaxScale);
  v.zoomAt(cursor, 1e-40);
  EXPECT_DOUBLE_EQ(v.scale(), View::kMinScale);
}

TEST(View, PanMovesThePictureWithTheDrag) {
  View v(ScreenRect{0, 0, 800, 600}, {1.0, 1.0}, 50.0);
  const Vec2 p = v.toScreen({2.0, 3.0});
  v.panBy({30.0, -20.0});
  const Vec2 q = v.toScreen({2.0, 3.0});
  EXPECT_NEAR(q.x - p.x, 30.0, 1e-12);
  EXPECT_NEAR(q.y - p.y, -20.0, 1e-12);
}

TEST(View, SetCanvasKeepsCentreAndScale) {
  View v(ScreenRect{0, 0, 800, 600}, {1.0, 2.0}, 50.0);
  v.setCanvas(ScreenRect{0, 0, 1200, 800});
  EXPECT_EQ(v.centre(), (Vec2{1.0, 2.0}));
  EXPECT_DOUBLE_EQ(v.scale(), 50.0);
  EXPECT_DOUBLE_EQ(v.toScreen({1.0, 2.0}).x, 600.0);
}

}  // namespace
}  // namespace continuum
