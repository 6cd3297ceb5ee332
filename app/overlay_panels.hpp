// The two canvas overlays drawn with ImGui over the scene (issue 13): the numbers in corners of the canvas
// (the particle's ‖x′⁻‖, ‖x′⁺‖, their ratio, κ⁻, κ⁺ and the arrow scales; the joint construction's ratios)
// and the hodograph inset at its bottom right. The editor draws them in its frame over its canvas, and
// `render --editor-style` in one offscreen ImGui frame over its picture (OverlayPanelPass), through the same
// drawOverlayPanels, so that an exported slide shows what the canvas shows.
//
// Two halves: overlayPanels() turns the document into plain data (text lines, the hodograph's polygon and x′)
// without ImGui, on any thread; drawOverlayPanels() lays it out and draws it, and needs the current ImGui
// context inside a frame (the font's metrics place the text). The scene-side overlays (particle, arrows,
// circles, de Casteljau, constructions) are app/overlay_scene.hpp's.
//
// Units: the canvas rectangle and every size in screen coordinates (pixels at pixel ratio 1); the sizes below
// are at UI scale 1 and are multiplied by it. Includes no GL or GLFW header, and ImGui only in the .cpp.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/ui_style.hpp"
#include "core/document.hpp"
#include "core/result.hpp"
#include "core/types.hpp"
#include "render/context.hpp"
#include "render/view.hpp"

struct ImDrawList;

namespace continuum::app {

/// The numbers box: its text starts 2 · kPanelPadPx from the canvas's left and bottom edges and its fill
/// reaches kPanelPadPx beyond the text on every side; the canvas's colour at kNumbersFillAlpha, so that what
/// lies under it shows faintly. It goes to the first corner of bottom left, top left, top right, bottom right
/// (the top ones a text line lower, under the editor's caption) that hides the least of the figure
/// (OverlayPanels::ink): never the particle when a corner leaves it clear, then as few of the construction's
/// points and of the curves' knots and handles as it can. It never covers the hodograph inset: when every
/// corner would (a high UI scale on a small canvas), the inset is left out and the box's last line says so.
/// A box wider than the canvas is cut at its right edge.
inline constexpr float kPanelPadPx = 6.0f;
inline constexpr float kNumbersFillAlpha = 0.85f;
/// The hodograph inset: a square kInsetSidePx on a side (at most kInsetMaxFraction of the canvas's shorter
/// side; none when that leaves less than kInsetMinSidePx), kInsetMarginPx from the canvas's right and bottom
/// edges, filled with the canvas's colour at kInsetFillAlpha, outlined one pixel wide in the panels' border
/// colour. Its origin (x′ = 0) is the square's centre; x′ is drawn at (half side − 2 · margin) pixels per
/// largest |coordinate| of the derivative's control points, y up.
inline constexpr float kInsetSidePx = 220.0f;
inline constexpr float kInsetMaxFraction = 0.4f;
inline constexpr float kInsetMinSidePx = 40.0f;
inline constexpr float kInsetMarginPx = 8.0f;
inline constexpr float kInsetFillAlpha = 0.92f;

/// The inset's content: the segment under the cursor (the right one at a joint).
struct HodographInset {
  std::vector<core::Vec2> polygon;  ///< x′'s control points (core::hodographPolygon), world units per unit t.
  core::Vec2 velocity{0.0};         ///< x′ at the cursor (the t⁺ side at a joint), drawn as an arrow.
};

/// What the two panels show for a document; both empty when its overlays ask for neither.
struct OverlayPanels {
  std::vector<std::string> numbers;  ///< The particle's numbers box, its lines top first; empty: no box.
  /// The joint construction's numbers: a box of their own where a corner has room for it beside the
  /// particle's (two smaller boxes find room where one tall one does not), else under the particle's lines.
  std::vector<std::string> construction;
  std::optional<HodographInset> hodograph;  ///< None: no inset.
  /// What the numbers box should not hide, screen coordinates: points, each with a weight (how much hiding
  /// it costs). Empty without a view or a box (the box then goes to the bottom left).
  struct Ink {
    core::Vec2 at{0.0};
    double weight = 1.0;
  };
  std::vector<Ink> ink;
  bool empty() const { return numbers.empty() && construction.empty() && !hodograph; }
};

/// The panels `doc.overlays` turns on: numbers for `particle` (when the cursor's curve has a segment) and for
/// `construction` (at a knot with a joint), the inset for `hodograph`; with `view` (the canvas's), the ink the
/// numbers box avoids: every knot, handle and segment midpoint of every curve and 16 points of each osculating
/// circle (weight 1), the construction's points, the arrows' tips and the centres of curvature (10 each), the
/// particle (more than all the rest). O(knots of the document).
OverlayPanels overlayPanels(const core::Document& doc, const render::View* view = nullptr);

/// Where the inset goes on `canvas` at UI scale `uiScale`; none when the canvas is too small for one.
std::optional<render::ScreenRect> hodographInsetRect(const render::ScreenRect& canvas, float uiScale);

/// Draws the panels into `list` over `canvas`. Needs the current ImGui context between NewFrame and Render,
/// with the editor's font (ImGuiSession) at `uiScale`.
void drawOverlayPanels(ImDrawList& list, const OverlayPanels& panels, const render::ScreenRect& canvas, float uiScale);

class ImGuiSession;

/// Draws the panels over a picture already in the current GL context's default framebuffer: one ImGui frame
/// (display = the picture, pixel ratio 1) through ImGui's OpenGL 3 backend, with the editor's font and style.
/// The ImGui session, its font atlas and the backend are made by the first draw() that has panels to draw and
/// kept for the next ones; the font is rasterized again only when a picture asks for another UI scale. Lives
/// on one GL context (the one current at every draw() and at destruction), on one thread.
class OverlayPanelPass {
 public:
  OverlayPanelPass();
  ~OverlayPanelPass();
  OverlayPanelPass(const OverlayPanelPass&) = delete;
  OverlayPanelPass& operator=(const OverlayPanelPass&) = delete;

  /// Nothing when `panels` is empty. Fails when ImGui's OpenGL 3 backend cannot start on the context.
  core::Status draw(const OverlayPanels& panels, render::Size picture, float uiScale);
  /// How many times the font atlas was built (the session's first build and every change of scale).
  int fontBuilds() const { return fontBuilds_; }

 private:
  std::unique_ptr<ImGuiSession> session_;
  int fontBuilds_ = 0;
};

}  // namespace continuum::app
