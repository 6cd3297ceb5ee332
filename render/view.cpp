#include "render/view.hpp"

#include <algorithm>
#include <cassert>
#include <limits>

namespace continuum::render {

namespace {

double clampScale(double s) {
  return std::clamp(s, View::kMinScale, View::kMaxScale);
}

}  // namespace

View::View(ScreenRect canvas, core::Vec2 centre, double scale)
    : canvas_(canvas), centre_(centre), scale_(clampScale(scale)) {}

double View::scaleToFit(const core::Box<2>& world, ScreenRect canvas) {
  if (world.empty()) return kPixelsPerUnitAt100;
  const core::Vec2 size = world.hi - world.lo;
  const double inf = std::numeric_limits<double>::infinity();
  const double sx = size.x > 0.0 ? canvas.width / size.x : inf;
  const double sy = size.y > 0.0 ? canvas.height / size.y : inf;
  return std::min(sx, sy);
}

bool View::canFit(const core::Box<2>& world, ScreenRect canvas) {
  const double scale = scaleToFit(world, canvas);
  return scale >= kMinScale && scale <= kMaxScale;
}

View View::fitting(const core::Box<2>& world, ScreenRect canvas) {
  if (world.empty()) return View(canvas, {0.0, 0.0}, kPixelsPerUnitAt100);
  double scale = scaleToFit(world, canvas);
  if (!(scale < std::numeric_limits<double>::infinity()) || !(scale > 0.0)) scale = kPixelsPerUnitAt100;
  return View(canvas, 0.5 * (world.lo + world.hi), scale);
}

core::Vec2 View::toScreen(core::Vec2 world) const {
  return {canvas_.x + 0.5 * canvas_.width + (world.x - centre_.x) * scale_,
          canvas_.y + 0.5 * canvas_.height - (world.y - centre_.y) * scale_};
}

core::Vec2 View::toWorld(core::Vec2 screen) const {
  return {centre_.x + (screen.x - canvas_.x - 0.5 * canvas_.width) / scale_,
          centre_.y - (screen.y - canvas_.y - 0.5 * canvas_.height) / scale_};
}

core::Box<2> View::visibleWorld() const {
  core::Box<2> box;
  box.add(toWorld({canvas_.x, canvas_.y}));
  box.add(toWorld({canvas_.x + canvas_.width, canvas_.y + canvas_.height}));
  return box;
}

void View::panBy(core::Vec2 delta) {
  centre_.x -= delta.x / scale_;
  centre_.y += delta.y / scale_;
}

void View::zoomAt(core::Vec2 screenPoint, double factor) {
  assert(factor > 0.0);
  setScaleAt(screenPoint, scale_ * factor);
}

void View::setScaleAt(core::Vec2 screenPoint, double scale) {
  const core::Vec2 anchor = toWorld(screenPoint);
  scale_ = clampScale(scale);
  // Move the centre so that `anchor` maps to `screenPoint` again.
  const core::Vec2 moved = toScreen(anchor);
  panBy(screenPoint - moved);
}

}  // namespace continuum::render
