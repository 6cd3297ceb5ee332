// Curves for the curvature plot's tests and benchmark: the spiral of tests/scripts/make_edit_bench_inputs.py as
// a C² interpolating curve (chordal, natural ends), which has realistic curvature and no jumps.
#pragma once

#include <cmath>
#include <vector>

#include "core/document.hpp"
#include "core/interpolation.hpp"
#include "core/parameterization.hpp"

namespace continuum::app::plot_curves {

/// Point i of n at radius 1 + i / n and angle i / 100 (16 turns for n = 10^4).
inline std::vector<core::Vec2> spiralPoints(int n) {
  std::vector<core::Vec2> points;
  for (int i = 0; i < n; ++i) {
    const double r = 1.0 + static_cast<double>(i) / n, a = 0.01 * i;
    points.push_back({r * std::cos(a), r * std::sin(a)});
  }
  return points;
}

/// The handle curve (id 11) whose Bezier points are the C² interpolant of `points` (at least 2, distinct
/// neighbours), knots at the chordal parameters.
inline core::Curve interpolatedCurve(const std::vector<core::Vec2>& points) {
  const auto knots = core::parameterize<2>(points, core::Parameterization::Chordal, false);
  const auto spline = core::interpolateCubic<2>(points, *knots, {}, {}, false);
  core::Curve c;
  c.id = 11;
  const std::vector<core::Vec2>& b = spline->points;
  for (std::size_t i = 0; i < points.size(); ++i) {
    core::Knot k;
    k.id = 100 + static_cast<std::int64_t>(i);
    k.p = b[3 * i];
    k.in = i > 0 ? b[3 * i - 1] : k.p;
    k.out = 3 * i + 1 < b.size() ? b[3 * i + 1] : k.p;
    k.t = (*knots)[i];
    c.knots.push_back(k);
  }
  return c;
}

}  // namespace continuum::app::plot_curves
