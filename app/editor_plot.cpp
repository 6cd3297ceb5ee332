// The curvature plot under the canvas (Ctrl+Shift+K): κ of the document's curves against t or arc length
// (app/curvature_plot.hpp), with a cursor linked both ways to a marker on the canvas. The curve the plot
// follows (its cursor, readout and joint labels) is the parameter cursor's, else the selection's (its first
// knot's), else the one under the pointer, else the first; every other curve, and the parameterizations
// overlay's curves, are drawn under it in their canvas colours (app/compared_curves.hpp), with a legend. While a
// knot is dragged the series follow incrementally and the κ range holds still.
#include <imgui.h>

#include "app/compared_curves.hpp"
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
  // The panel under the canvas: the parameter cursor's bar when a cursor overlay is on, then either the
  // stacked plots the overlays ask for (speed against t, κ against t, κ against arc length; one shared
  // cursor) or the curvature plot alone.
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
    const core::Document& doc = controller_.document();
    const core::OverlaySettings& o = doc.overlays;
    if (cursorOverlayOn()) drawCursorBar();
    // The cursor's curve when the cursor is on, else the plotted one.
    const core::Curve* curve = nullptr;
    if (cursorOverlayOn() && o.curve)
      if (const auto at = core::findCurve(doc, *o.curve)) curve = &doc.curves[static_cast<std::size_t>(*at)];
    if (!curve) curve = plottedCurve();
    if (!curve || curve->knots.size() < 2) {
      *plotSeries_ = PlotSeries{};
      *compared_ = ComparedCurves{};
      ImGui::TextDisabled("Curvature plot: no curve to plot.");
    } else {
      std::vector<PlotState*> plots;
      if (o.plots.speed) plots.push_back(&(*stackedStates_)[0]);
      if (o.plots.curvature) plots.push_back(&(*stackedStates_)[1]);
      if (o.plots.arcLength) plots.push_back(&(*stackedStates_)[2]);
      if (plots.empty()) plots.push_back(plotState_.get());
      plotSeries_->update(*curve, plots.front()->widthPx);
      compared_->update(doc, curve->id, plots.front()->widthPx);
      PlotInput in;
      in.uiScale = metrics_.scale;
      in.colours.curve = curveColour(curve->style.color);
      in.others = compared_->others();
      in.name = compared_->name();
      in.holdRange = controller_.dragging();
      const Hit& h = controller_.hover();
      const core::BezierSpline2 spline = core::toSpline(*curve);
      if (h.kind == Hit::Kind::Curve && h.curve == curve->id) {
        in.marker = core::SplineParam{h.segment, h.u};
      } else if (cursorOverlayOn() && o.curve == curve->id && !spline.segments.empty()) {
        in.marker = core::locate(spline, o.t);
      } else if (plotPinned_ && plotPinned_->first == curve->id) {
        in.marker = plotPinned_->second;
      }
      std::optional<PlotResult> result;
      for (std::size_t i = 0; i < plots.size(); ++i) {
        const ImVec2 avail = ImGui::GetContentRegionAvail();
        const float height = avail.y / static_cast<float>(plots.size() - i);
        const char* ids[] = {"plot a", "plot b", "plot c"};
        const ImVec2 at = ImGui::GetCursorScreenPos();
        in.legend = i == 0;  // On the first plot's top line.
        const PlotResult one = drawCurvaturePlot(ids[i], *plotSeries_, *plots[i], in, avail.x, height);
        fieldRects_["plot " + std::to_string(i)] = render::ScreenRect{at.x, at.y, avail.x, height};
        if (one.hovered && !result) result = one;
      }
      if (result) {
        plotMarker_ = plotSeries_->point(*result->hovered);
        if (result->clicked) {
          if (cursorOverlayOn() && !spline.segments.empty()) {
            // A click on a plot moves the parameter cursor there.
            const double t = core::globalParameter(spline, *result->hovered);
            const std::int64_t id = curve->id;
            setOverlay([&](core::OverlaySettings& s) {
              s.curve = id;
              s.t = t;
            });
          } else {
            plotPinned_ = std::make_pair(curve->id, *result->hovered);
            plotCurve_ = curve->id;
          }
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
  if (!plotMarker_ || !plotPanelShown() || presentation_) return;
  const core::Vec2 s = view_.toScreen(*plotMarker_);
  const float radius = 6.0f * metrics_.scale;
  const ImVec2 c(static_cast<float>(s.x), static_cast<float>(s.y));
  list.AddCircle(c, radius + 1.5f * metrics_.scale, IM_COL32_WHITE, 24, 3.0f * metrics_.scale);
  list.AddCircle(c, radius, toImU32(render::Rgb{31, 58, 147}), 24, 2.0f * metrics_.scale);
}

}  // namespace continuum::app
