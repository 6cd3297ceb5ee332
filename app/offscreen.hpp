// The editor rendered into an offscreen GL context: the very frame code of the window (runEditorFrame, the
// canvas drawn by render::Renderer), with ImGui's io fed here instead of by a platform backend. Used by `continuum DOC
// --offscreen OUT.png` and by tests that drive the editor headless (feed input, render, inspect the pixels and the
// editor).
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>

#include "app/editor.hpp"
#include "app/imgui_session.hpp"
#include "app/options.hpp"
#include "core/result.hpp"
#include "render/context.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"

struct ImGuiIO;

namespace continuum::app {

class OffscreenEditor {
 public:
  /// Seconds per frame fed as io.DeltaTime (frames are deterministic, not timed).
  static constexpr float kFrameSeconds = 1.0f / 60.0f;

  /// An editor of `size` screen coordinates (UI scale 1) with ImGui and an empty document, on an offscreen
  /// framebuffer of `size` times `pixelRatio` pixels (rounded): pixelRatio 2 is what a high-dpi window
  /// with a doubled framebuffer gives. Fails with a message when no offscreen GL context or renderer can be
  /// made.
  static core::Result<std::unique_ptr<OffscreenEditor>> create(render::Size size, double pixelRatio = 1.0);
  ~OffscreenEditor();
  OffscreenEditor(const OffscreenEditor&) = delete;
  OffscreenEditor& operator=(const OffscreenEditor&) = delete;

  Editor& editor() { return *editor_; }
  /// The command line's --ui-scale and --theme, from the next frame on.
  void applyStyle(const EditorOptions& options);
  /// One frame. `input`, if given, sets this frame's input in ImGui's io (MousePos, MouseDown[], MouseWheel,
  /// KeysDown[], KeyCtrl..., AddInputCharacter) before ImGui::NewFrame. Input persists to later frames as
  /// ImGui's io does (buttons stay down until released); the wheel and characters are per frame.
  void frame(const std::function<void(ImGuiIO&)>& input = {});
  /// The last frame's pixels (framebuffer pixels), rows top-first.
  render::Image read() const;
  /// The framebuffer's size in pixels.
  render::Size framebufferSize() const { return framebuffer_; }
  /// The scene renderer that draws the canvas (its stats() describe the last frame).
  const render::Renderer& renderer() const { return *renderer_; }
  /// Whether the last frame's canvas was drawn (runEditorFrame); the message if not.
  const core::Status& canvasStatus() const { return canvasStatus_; }

 private:
  OffscreenEditor(std::unique_ptr<render::GlContext> context, render::Size size, double pixelRatio);

  std::unique_ptr<render::GlContext> context_;  // Destroyed last: the renderers' GL objects live on it.
  std::unique_ptr<ImGuiSession> session_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<Editor> editor_;
  render::Size size_;  // Screen coordinates.
  render::Size framebuffer_;
  double pixelRatio_ = 1.0;
  core::Status canvasStatus_ = core::Ok{};
};

/// `continuum [DOC] --offscreen OUT.png`: renders options.offscreenFrames frames at options.size and writes
/// the PNG. Returns the exit code: 0, or 1 with a message on `err` (no GL context, unwritable output, a
/// canvas whose geometry is more than GL can be given, out of memory).
int runOffscreen(const EditorOptions& options, std::istream& in, std::ostream& err);

}  // namespace continuum::app
