// The curves the editor's plots compare (issue 13: "each curve with its curvature plot"): besides the curve a
// plot follows (the parameter cursor's, else the plotted one), every other curve of the document, and, when the
// parameterizations overlay is on for an interpolate curve, that curve under each other parameterization (the
// curves the canvas draws from its knots in overlay_colours::kParameterization), each in the colour the canvas
// gives it and with a name for the legend. Each has its own PlotSeries, kept from frame to frame and updated
// as the plot's own is (PlotSeries::update resamples only what changed), so that plotting several curves costs
// their own updates and nothing when the document has one curve.
//
// Names: an interpolate curve is named by what sets it apart from the other interpolate curves plotted (its
// parameterization, its end conditions: "chordal", "Bessel ends", "uniform, natural ends"); a handle curve,
// or one that nothing sets apart, "curve N" (N its place in the document, from 1).
//
// Includes no GL, GLFW or ImGui header.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/curvature_plot.hpp"
#include "core/document.hpp"
#include "render/image.hpp"

namespace continuum::app {

/// At most this many curves are plotted beside the followed one (a document of many curves: the first ones,
/// the document's before the alternatives).
inline constexpr std::size_t kMaxComparedCurves = 8;

/// The colour of `hex` ("#rrggbb", render::parseHexColour) in 8-bit channels, as the canvas draws the curve.
render::Rgb curveColour(const std::string& hex);

class ComparedCurves {
 public:
  /// Follows `doc`: `followed` (a curve of doc, by id) is the plot's own series, the others are every other
  /// curve with a segment and the parameterizations overlay's alternatives of doc.overlays.curve that it shows (one
  /// that equals a curve of the document, the same knot positions and settings but for the parameterization, is that
  /// curve and not plotted twice). Their series are sampled for `widthPx` (PlotSeries::update).
  void update(const core::Document& doc, std::int64_t followed, int widthPx);
  /// What the plot draws beside its series, in order; the series point into this object (valid until the next
  /// update).
  const std::vector<PlotCurve>& others() const { return others_; }
  /// The followed curve's name in the legend.
  const std::string& name() const { return name_; }

 private:
  /// A series for each curve plotted: by curve id, and the alternative's parameterization (-1: the curve).
  std::map<std::pair<std::int64_t, int>, std::unique_ptr<PlotSeries>> series_;
  std::vector<PlotCurve> others_;
  std::string name_;
};

}  // namespace continuum::app
