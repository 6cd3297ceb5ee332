// The curvature plot under the canvas (Ctrl+Shift+K): κ of one curve against t or arc length
// (app/curvature_plot.hpp), with a cursor linked both ways to a marker on the canvas. The curve shown is
// the selection's (its first knot's), else the one under the pointer, else the first. While a knot is
// dragged the series follows incrementally and the κ range holds still.
#include <imgui.h>

#include "app/curvature_plot.hpp"
#include "app/editor.hpp"
#include "app/editor_widgets.hpp"
#include "core/edit.hpp"

namespace continuum::app {

using namespace widgets;

const core::Curve* Editor::plottedCurve() const {
  const core::Document& doc = controller_.document();
  for (std::int64_t id : controller_.selection())
    if (const auto at = core::findKnot(doc, id)) return &doc.curves[at->curve];
  if (plotCurve_)
    if (const auto at = core::findCurve(doc, *plotCurve_)) return &doc.curves[static_cast<std::size_t>(*at)];
  const Hit& h = controller_.hover();
  if (h.kind != Hit::Kind::None)
    if (const auto at = core::findCurve(doc, h.curve)) return &doc.curves[static_cast<std::size_t>(*at)];
  return doc.curves.empty() ? nullptr : &doc.curves.front();
}

void Editor::drawPlot() {
  const render::ScreenRect& r = layout_.plot;
  plotMarker_.reset();
  if (r.height <= 0.0 || r.width <= 0.0) return;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(r.x), static_cast<float>(r.y)), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(r.width), static_cast<float>(r.height)), ImGuiCond_Always);
  constexpr ImGuiWindowFlags kFlags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar |
                                      ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##curvature plot", nullptr, kFlags)) {
    const core::Curve* curve = plottedCurve();
    if (!curve || curve->knots.size() < 2) {
      *plotSeries_ = PlotSeries{};
      ImGui::TextDisabled("Curvature plot: no curve to plot.");
    } else {
      plotSeries_->update(*curve, plotState_->widthPx);
      PlotInput in;
      in.uiScale = metrics_.scale;
      in.holdRange = controller_.dragging();
      const Hit& h = controller_.hover();
      if (h.kind == Hit::Kind::Curve && h.curve == curve->id) in.marker = core::SplineParam{h.segment, h.u};
      if (!in.marker && plotPinned_ && plotPinned_->first == curve->id) in.marker = plotPinned_->second;
      const ImVec2 avail = ImGui::GetContentRegionAvail();
      const PlotResult result = drawCurvaturePlot("curvature plot", *plotSeries_, *plotState_, in, avail.x, avail.y);
      if (result.hovered) {
        plotMarker_ = plotSeries_->point(*result.hovered);
        if (result.clicked) {
          plotPinned_ = std::make_pair(curve->id, *result.hovered);
          plotCurve_ = curve->id;
        }
      } else if (in.marker) {
        plotMarker_ = plotSeries_->point(*in.marker);
      }
    }
  }
  ImGui::End();
}

void Editor::drawPlotMarker(ImDrawList& list) const {
  // The plot's cursor on the canvas: a ring at the point of the curve the plot points at.
  if (!plotMarker_ || !showPlot_ || presentation_) return;
  const core::Vec2 s = view_.toScreen(*plotMarker_);
  const float radius = 6.0f * metrics_.scale;
  const ImVec2 c(static_cast<float>(s.x), static_cast<float>(s.y));
  list.AddCircle(c, radius + 1.5f * metrics_.scale, IM_COL32_WHITE, 24, 3.0f * metrics_.scale);
  list.AddCircle(c, radius, toImU32(render::Rgb{31, 58, 147}), 24, 2.0f * metrics_.scale);
}

}  // namespace continuum::app
