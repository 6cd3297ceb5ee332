// The parameterizations overlay (app/overlay_scene.hpp) keeps the other parameterizations' curves from one
// scene to the next while the curve holds still: after any change of what they depend on (a knot moved, an
// end condition, closed, another curve) its strokes must be those of a fresh re-interpolation, done here
// with core's own calls on a copy of the curve, and they must follow the change.
#include <cmath>
#include <cstddef>
#include <vector>

#include <gtest/gtest.h>

#include "app/overlay_scene.hpp"
#include "core/edit.hpp"

namespace continuum {
namespace {

using core::Vec2;

core::Curve interpolate(std::int64_t firstId, const std::vector<Vec2>& points) {
  core::Curve c;
  c.id = firstId++;
  c.kind = core::CurveKind::Interpolate;
  for (const Vec2& p : points) {
    core::Knot& k = c.knots.emplace_back();
    k.id = firstId++;
    k.p = p;
  }
  EXPECT_TRUE(core::deriveInterpolation(c));
  return c;
}

/// The strokes the overlay should draw for `curve`, in core::Parameterization's order but its own: the curve
/// re-interpolated under each, its Bezier points joined.
std::vector<std::vector<Vec2>> expectedStrokes(const core::Curve& curve) {
  std::vector<std::vector<Vec2>> out;
  for (int p = 0; p < 5; ++p) {
    if (static_cast<core::Parameterization>(p) == curve.interpolation.parameterization) continue;
    core::Curve other = curve;
    other.interpolation.parameterization = static_cast<core::Parameterization>(p);
    EXPECT_TRUE(core::deriveInterpolation(other));
    std::vector<Vec2>& points = out.emplace_back();
    const std::size_t n = other.knots.size(), segments = other.closed ? n : n - 1;
    for (std::size_t j = 0; j < segments; ++j) {
      const core::Knot &a = other.knots[j], &b = other.knots[(j + 1) % n];
      if (points.empty()) points.push_back(a.p);
      points.push_back(a.out), points.push_back(b.in), points.push_back(b.p);
    }
  }
  return out;
}

/// The overlay's strokes for the document's curve `index`: the scene's first curves, before the curves.
std::vector<std::vector<Vec2>> drawnStrokes(core::Document doc, std::size_t index) {
  doc.overlays = {};
  doc.overlays.curve = doc.curves[index].id;
  doc.overlays.parameterizations = true;
  app::SceneOptions options;
  options.editorStyle = true;
  render::Scene scene;
  app::appendOverlays(doc, options, std::nullopt, scene);
  std::vector<std::vector<Vec2>> out;
  for (const render::CurveStroke& s : scene.curves) {
    out.push_back(s.bezier);
    EXPECT_EQ(s.closed, doc.curves[index].closed);
  }
  return out;
}

TEST(OverlayParameterizations, FollowEveryChangeOfTheCurve) {
  core::Document doc;
  doc.curves.push_back(interpolate(1, {{0.0, 0.0}, {1.0, 0.2}, {1.3, 1.5}, {3.0, 1.0}, {3.2, -0.5}, {5.0, 0.0}}));
  doc.curves.push_back(interpolate(20, {{0.0, 3.0}, {2.0, 4.0}, {2.5, 3.1}, {4.0, 3.3}}));
  const std::vector<std::vector<Vec2>> first = drawnStrokes(doc, 0);
  ASSERT_EQ(first.size(), 4u);
  EXPECT_EQ(first, expectedStrokes(doc.curves[0]));
  EXPECT_EQ(drawnStrokes(doc, 0), first);  // Asked again, unchanged.

  // A knot moved (and the curve re-interpolated, as the controller does): the strokes follow.
  core::Curve& c = doc.curves[0];
  c.knots[2].p += Vec2{0.25, -0.4};
  ASSERT_TRUE(core::deriveInterpolation(c));
  const std::vector<std::vector<Vec2>> moved = drawnStrokes(doc, 0);
  EXPECT_EQ(moved, expectedStrokes(c));
  EXPECT_NE(moved, first);

  // The smallest move a double can make.
  c.knots[4].p.x = std::nextafter(c.knots[4].p.x, 10.0);
  ASSERT_TRUE(core::deriveInterpolation(c));
  EXPECT_EQ(drawnStrokes(doc, 0), expectedStrokes(c));

  // An end condition, the curve's own parameterization, closed.
  c.interpolation.end[0] = core::EndCondition::NotAKnot;
  ASSERT_TRUE(core::deriveInterpolation(c));
  EXPECT_EQ(drawnStrokes(doc, 0), expectedStrokes(c));
  c.interpolation.parameterization = core::Parameterization::Uniform;
  ASSERT_TRUE(core::deriveInterpolation(c));
  EXPECT_EQ(drawnStrokes(doc, 0), expectedStrokes(c));
  c.closed = true;
  ASSERT_TRUE(core::deriveInterpolation(c));
  EXPECT_EQ(drawnStrokes(doc, 0), expectedStrokes(c));

  // A knot added; then another curve, and back.
  c.knots.push_back(core::Knot{100, {6.0, 1.0}, {}, {}, 0.0, core::KnotMode::C2});
  ASSERT_TRUE(core::deriveInterpolation(c));
  EXPECT_EQ(drawnStrokes(doc, 0), expectedStrokes(c));
  EXPECT_EQ(drawnStrokes(doc, 1), expectedStrokes(doc.curves[1]));
  EXPECT_EQ(drawnStrokes(doc, 0), expectedStrokes(c));
}

}  // namespace
}  // namespace continuum
