// OpenGL contexts behind one small interface: a window (GLFW) or an offscreen RGBA buffer (OSMesa), each
// a GL 3.3 core context that hands the glad loader its own getProcAddress. The GL function pointers are
// process-global, so makeCurrent() reloads them; only one context is in use at a time.
// Includes no GL, GLFW, OSMesa or ImGui header (GLFWwindow is only forward-declared).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "core/result.hpp"

struct GLFWwindow;
struct osmesa_context;

namespace continuum::render {

/// A size in pixels (framebuffer) or screen coordinates (window client area), as each use says.
struct Size {
  int width = 0;
  int height = 0;
  bool operator==(const Size&) const = default;
};

/// A GL entry point as the loaders return it.
using GlProc = void (*)();

class GlContext {
 public:
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;
  virtual ~GlContext() = default;

  /// Makes this context current on the calling thread and reloads the GL function pointers from it.
  virtual core::Status makeCurrent() = 0;
  /// The default framebuffer's size in pixels.
  virtual Size framebufferSize() const = 0;
  /// The address of a GL function of this context (null if unknown). The context must be current.
  virtual GlProc getProcAddress(const char* name) const = 0;
  /// Finishes the frame: swaps buffers (window) or waits for rendering to complete (offscreen).
  virtual void present() = 0;
};

/// An offscreen GL 3.3 core context rendering into an RGBA8 buffer in memory (Mesa's OSMesa).
class OsMesaContext final : public GlContext {
 public:
  /// Creates the context and makes it current. Fails with a message when OSMesa cannot give GL 3.3 core.
  static core::Result<std::unique_ptr<OsMesaContext>> create(Size size);
  ~OsMesaContext() override;

  /// Gives the context a new buffer of `size` (all zero) and makes it current on it, so that one context
  /// renders pictures of several sizes. A size out of range (1 to 16384 pixels each way) is refused and
  /// changes nothing; so is a buffer OSMesa will not take.
  core::Status resize(Size size);

  core::Status makeCurrent() override;
  Size framebufferSize() const override { return size_; }
  GlProc getProcAddress(const char* name) const override;
  void present() override;

  /// The framebuffer in memory: RGBA, width * 4 bytes per row, rows bottom-first, all zero at first. What
  /// was drawn is there once present() returns. Valid until the next resize().
  const std::uint8_t* pixels() const { return buffer_.get(); }

 private:
  OsMesaContext(osmesa_context* context, Size size, std::unique_ptr<std::uint8_t[]> buffer);

  osmesa_context* context_ = nullptr;
  Size size_;
  std::unique_ptr<std::uint8_t[]> buffer_;
};

struct WindowOptions {
  Size size{1200, 800};  ///< Client area in screen coordinates.
  std::string title = "Continuum";
  bool visible = true;
  bool vsync = true;
};

/// A window with a GL 3.3 core context (GLFW). Initializes GLFW on creation and terminates it on
/// destruction, so at most one GlfwContext exists at a time.
class GlfwContext final : public GlContext {
 public:
  /// Opens the window and makes its context current. Fails with GLFW's message (e.g. no display).
  static core::Result<std::unique_ptr<GlfwContext>> create(const WindowOptions& options);
  ~GlfwContext() override;

  core::Status makeCurrent() override;
  Size framebufferSize() const override;
  GlProc getProcAddress(const char* name) const override;
  void present() override;

  GLFWwindow* window() const { return window_; }
  /// The client area in screen coordinates (differs from framebufferSize() on high-DPI displays).
  Size windowSize() const;
  /// The monitor's content scale (1 on a 96-dpi display): how much larger text should be drawn.
  float contentScale() const;
  void setTitle(const std::string& title);

 private:
  explicit GlfwContext(GLFWwindow* window) : window_(window) {}

  GLFWwindow* window_ = nullptr;
};

/// The offscreen context for headless rendering (today OSMesa; an EGL-surfaceless backend can join here).
/// The error says what was tried and why it failed.
core::Result<std::unique_ptr<GlContext>> createOffscreenContext(Size size);

}  // namespace continuum::render
