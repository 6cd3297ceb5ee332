// The editor's look and its screen layout: colours of the high-contrast theme, sizes scaled by the UI
// scale, and where the canvas and the panels go. Plain values (tests read them to know where to look);
// includes no GL, GLFW or ImGui header.
#pragma once

#include "render/image.hpp"
#include "render/view.hpp"

namespace continuum::app {

/// Theme colours of the panels (opaque): a distinct light grey beside the white canvas, so that a projector
/// keeps curves and text legible; text is black. The canvas's own colours (background, grid, glyphs) are
/// the scene's (app/scene_builder.hpp); kCanvas is the same white, for what lies outside every panel.
namespace colours {
inline constexpr render::Rgb kCanvas{255, 255, 255};
inline constexpr render::Rgb kPanel{218, 223, 230};
inline constexpr render::Rgb kPanelBorder{90, 98, 110};
inline constexpr render::Rgb kText{0, 0, 0};
inline constexpr render::Rgb kError{176, 0, 32};
inline constexpr render::Rgb kWarning{140, 80, 0};
}  // namespace colours

/// Sizes in screen coordinates at UI scale 1 (a 96-dpi screen). ImGui's own font is 13 px; a lecture
/// hall wants 1.5-2x that.
inline constexpr float kBaseFontPx = 20.0f;
inline constexpr float kBaseStyleScale = 1.5f;  ///< ImGui's paddings and spacings scaled to match the font.
inline constexpr float kBasePanelWidth = 360.0f;
inline constexpr float kBaseStatusBarHeight = 34.0f;
/// The top bar: the menu bar, then the toolbar's row of buttons.
inline constexpr float kBaseMenuBarHeight = 30.0f;
inline constexpr float kBaseToolbarHeight = 40.0f;
/// The curvature plot under the canvas (when shown).
inline constexpr float kBasePlotHeight = 230.0f;
/// The UI scales the View menu offers (1 = a 96-dpi screen; 1.5 and 2 for a lecture hall).
inline constexpr float kUiScales[] = {1.0f, 1.25f, 1.5f, 1.75f, 2.0f};

/// The panels' theme: Light (soft greys beside the white canvas) or HighContrast (white panels, black text
/// and borders, strong highlights: for a projector in a lit room).
enum class Theme { Light, HighContrast };

struct UiMetrics {
  float scale = 1.0f;  ///< UI scale: 1 on a 96-dpi screen, the monitor's content scale otherwise.

  float fontPx() const { return kBaseFontPx * scale; }
  float panelWidth() const { return kBasePanelWidth * scale; }
  float statusBarHeight() const { return kBaseStatusBarHeight * scale; }
  float topBarHeight(int toolbarRows = 1) const {
    return (kBaseMenuBarHeight + kBaseToolbarHeight * static_cast<float>(toolbarRows)) * scale;
  }
  float menuBarHeight() const { return kBaseMenuBarHeight * scale; }
  float plotHeight() const { return kBasePlotHeight * scale; }
};

/// Where things go on a display of width x height screen coordinates. With panels: the top bar (menus and
/// toolbar) along the top, the side panel on the right, the status bar (message line) along the bottom, the
/// curvature plot (when shown) under the canvas, the canvas the rest. In presentation mode the canvas is
/// the whole display and the other rectangles are empty.
struct Layout {
  render::ScreenRect canvas;
  render::ScreenRect topBar;
  render::ScreenRect panel;
  render::ScreenRect plot;
  render::ScreenRect statusBar;
};

/// `plots`: how many plots are stacked under the canvas (0: no plot panel). `toolbarRows`: the toolbar's rows
/// of buttons (it wraps in a narrow window).
Layout computeLayout(double width, double height, bool presentation, const UiMetrics& metrics, int plots = 0,
                     int toolbarRows = 1);

}  // namespace continuum::app
