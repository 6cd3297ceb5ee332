// The editor's look and its screen layout: colours of the high-contrast theme, sizes scaled by the UI
// scale, and where the canvas and the panels go. Plain values (tests read them to know where to look);
// includes no GL, GLFW or ImGui header.
#pragma once

#include <optional>
#include <string_view>

#include "render/image.hpp"
#include "render/view.hpp"

namespace continuum::app {

/// Theme colours (opaque). The canvas is white and the panels a distinct light grey, so that a projector
/// keeps curves and text legible; text is black.
namespace colours {
inline constexpr render::Rgb kCanvas{255, 255, 255};
inline constexpr render::Rgb kPanel{218, 223, 230};
inline constexpr render::Rgb kPanelBorder{90, 98, 110};
inline constexpr render::Rgb kText{0, 0, 0};
inline constexpr render::Rgb kGridMinor{236, 239, 243};
inline constexpr render::Rgb kGridMajor{208, 214, 222};
inline constexpr render::Rgb kAxis{140, 150, 162};
inline constexpr render::Rgb kDefaultCurve{30, 30, 30};  ///< When a curve's colour does not parse.
inline constexpr render::Rgb kError{176, 0, 32};
inline constexpr render::Rgb kWarning{140, 80, 0};
}  // namespace colours

/// Sizes in screen coordinates at UI scale 1 (a 96-dpi screen). ImGui's own font is 13 px; a lecture
/// hall wants 1.5-2x that.
inline constexpr float kBaseFontPx = 20.0f;
inline constexpr float kBaseStyleScale = 1.5f;  ///< ImGui's paddings and spacings scaled to match the font.
inline constexpr float kBasePanelWidth = 360.0f;
inline constexpr float kBaseStatusBarHeight = 34.0f;
inline constexpr float kBaseKnotRadius = 5.5f;

struct UiMetrics {
  float scale = 1.0f;  ///< UI scale: 1 on a 96-dpi screen, the monitor's content scale otherwise.

  float fontPx() const { return kBaseFontPx * scale; }
  float panelWidth() const { return kBasePanelWidth * scale; }
  float statusBarHeight() const { return kBaseStatusBarHeight * scale; }
  float knotRadius() const { return kBaseKnotRadius * scale; }
};

/// Where things go on a display of width x height screen coordinates. With panels: the side panel on the
/// right, the status bar (message line) along the bottom, the canvas the rest. In presentation mode the
/// canvas is the whole display and the panel rectangles are empty.
struct Layout {
  render::ScreenRect canvas;
  render::ScreenRect panel;
  render::ScreenRect statusBar;
};

Layout computeLayout(double width, double height, bool presentation, const UiMetrics& metrics);

/// A document colour "#rrggbb" (FORMAT.md curve style); nothing when it is not of that form.
std::optional<render::Rgb> parseHexColour(std::string_view text);

}  // namespace continuum::app
