// Scenes and geometric oracles shared by the render tests and render_bench: a 10^4-segment spline with its
// curvature comb, a circle of four cubic arcs, and exact distances to cubic curves (core::nearestPoint).
// World units unless a name says pixels.
#pragma once

#include <span>
#include <vector>

#include "core/spline.hpp"
#include "render/context.hpp"
#include "render/scene.hpp"
#include "render/view.hpp"

namespace continuum::render::testing {

/// An open wave y = 2.5 sin(0.9 x) + sin(2.3 x + 1) on x in [-7.5, 7.5] as `segments` cubic Hermite pieces
/// (C¹, knots t = x). At 100 px per unit it spans about 1500 x 700 px.
core::BezierSpline2 waveSpline(int segments);

/// The spline's points b_0 ... b_{3n} (segments share their end points).
std::vector<core::Vec2> flatBezier(const core::BezierSpline2& spline);

/// A circle of four cubic arcs (the usual 0.5523 handle ratio), closed, b_0 ... b_12.
std::vector<core::Vec2> circleBezier(core::Vec2 centre, double radius);

/// A straight cubic from a to b (control points at thirds).
std::vector<core::Vec2> lineBezier(core::Vec2 a, core::Vec2 b);

struct CombSceneOptions {
  bool comb = true;
  bool knotGlyphs = false;  ///< One C¹ circle per knot.
  int density = 16;         ///< Teeth intervals per segment.
};

/// The curve drawn as the editor will (2 px dark blue) with its comb as app/scene_builder.cpp builds one:
/// teeth, one tip envelope per segment, a tick across every joint.
Scene combScene(const core::BezierSpline2& spline, const CombSceneOptions& options = {});

/// `perSegment` + 1 points uniform in u on each cubic of b_0 ... b_{3n}.
std::vector<core::Vec2> samplesOfCubics(std::span<const core::Vec2> bezier, int perSegment);

/// Exact distance (world units) from q to the piecewise cubic b_0 ... b_{3n}.
double distanceToCubics(std::span<const core::Vec2> bezier, core::Vec2 q);

/// A view of `size` pixels (canvas at the origin) centred on `centre` at `scale` px per unit.
View makeView(Size size, core::Vec2 centre, double scale);

}  // namespace continuum::render::testing
