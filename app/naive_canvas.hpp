// The baseline of the editor's frame-time benchmark, and nothing else (tests/scripts/bench_frames.sh,
// docs/performance.md "Editor frame time"; the editor runs it with the hidden testing aid --naive-canvas).
// It draws the canvas as a straightforward ImGui editor would: every frame from scratch, from the document,
// into an ImGui draw list that ImGui's OpenGL 3 backend draws under the editor's panels and overlays. Nothing
// is kept from one frame to the next but the capacity of its buffers: no scene, no cache, no culling.
//
// It draws what the real canvas (app::SceneBuilder in editor style, drawn by render::Renderer) draws, in the
// same order and styles: the background and the grid (render::gridSpacing), every curve's comb when the curve
// turns it on (its density + 1 teeth per segment as lines, each segment's tip envelope as a polyline, a tick
// at every joint; the curve's scale, else the automatic one, longest tooth 15 % of the curve's control
// extent, computed again every frame), the handle lines of every knot, each curve as one
// ImDrawList::AddBezierCubic per segment in its colour and width, then the handle dots and the knot glyphs
// (widgets::drawModeIcon, the shapes of the legend) with rings for the selected and hovered knots. Unlike
// the real canvas it merges nothing finer than a pixel and leaves out nothing off the canvas (ImGui clips
// the pixels, not the work).
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <vector>

#include <imgui.h>

#include "core/curvature.hpp"
#include "core/document.hpp"
#include "render/view.hpp"

namespace continuum::app {

/// What the canvas shows besides the document (the editor's state).
struct NaiveCanvasStyle {
  bool grid = true;
  float uiScale = 1.0f;  ///< Glyph sizes and stroke widths are multiplied by it, as in the real canvas.
  std::set<std::int64_t> selected;
  std::optional<std::int64_t> hovered;
};

class NaiveCanvas {
 public:
  /// Needs the current ImGui context (whose draw-list data its list shares).
  NaiveCanvas();

  /// Fills list() with the canvas of `doc` seen through `view` (screen coordinates: the View's canvas is
  /// where it draws, clipped to it). Call after ImGui::NewFrame(), once per frame.
  void draw(const core::Document& doc, const render::View& view, const NaiveCanvasStyle& style);
  /// What the last draw() drew; ImGui's OpenGL 3 backend draws it (it is in no ImDrawData of ImGui's own).
  ImDrawList& list() { return list_; }

 private:
  ImDrawList list_;
  std::vector<std::vector<core::CombTooth<2>>> teeth_;  ///< Per curve, at the comb's scale.
  std::vector<ImVec2> points_;
};

/// `data` (ImGui's draw data of a frame) with `under` drawn first, in `lists` (storage for the list of
/// draw lists, which the result points into).
ImDrawData withListUnder(const ImDrawData& data, ImDrawList& under, std::vector<ImDrawList*>& lists);

}  // namespace continuum::app
