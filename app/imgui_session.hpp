// One ImGui context set up for the editor: the TTF font at the UI scale, the high-contrast theme, no
// imgui.ini, and the OpenGL 3 renderer backend (compiled against glad). Both the window and the offscreen
// paths use it; the window path adds ImGui's GLFW platform backend itself.
#pragma once

#include <string>

#include "app/ui_style.hpp"
#include "core/result.hpp"

struct ImGuiContext;

namespace continuum::app {

/// Where the UI font is looked for: $CONTINUUM_FONT, then a few standard places of DejaVu Sans and Noto
/// Sans. Returns the first readable file, or "" when none is found.
std::string findUiFont();

class ImGuiSession {
 public:
  /// Creates and makes current the ImGui context, loads the font (rasterized at `framebufferScale` times
  /// its size for sharp text on high-DPI framebuffers) and applies the theme.
  explicit ImGuiSession(UiMetrics metrics, float framebufferScale = 1.0f);
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;

  /// Initializes the OpenGL 3 renderer backend; needs a current GL 3.3 core context with glad loaded.
  core::Status initRenderer();
  /// Shuts the renderer backend down while its GL context is still current (the destructor does it too).
  void shutdownRenderer();

  /// Between frames: the UI at another scale (the font rasterized again at its new size, paddings and
  /// spacings rescaled) and theme. The renderer's font texture is made again when it is running.
  void setStyle(float scale, Theme theme);

  const UiMetrics& metrics() const { return metrics_; }
  Theme theme() const { return theme_; }
  /// The font file in use, or "" when ImGui's built-in (small) font is used.
  const std::string& fontPath() const { return fontPath_; }

 private:
  void loadFont();

  ImGuiContext* context_ = nullptr;
  UiMetrics metrics_;
  Theme theme_ = Theme::Light;
  float raster_ = 1.0f;  ///< Framebuffer pixels per screen coordinate: the font is rasterized this much larger.
  std::string fontPath_;
  bool rendererReady_ = false;
};

}  // namespace continuum::app
