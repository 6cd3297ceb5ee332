// The scene renderer: draws a plain Scene (render/scene.hpp) through a View into the default framebuffer of
// the current GL 3.3 core context, the window's (GlfwContext) or the offscreen buffer (OsMesaContext) alike.
//
// What a frame does: the CPU flattens curves adaptively in framebuffer pixels (render/flatten.hpp: sub-pixel
// tolerance, only what is visible, sub-pixel pieces merged, dense comb teeth thinned), tessellates all
// strokes into one mesh in the scene's draw order and all glyphs into one instance array; the GPU draws
// them in two draw calls, anti-aliased analytically from per-vertex distances (assets/shaders/*.glsl,
// embedded at build time). The View's canvas is cleared to the scene's background; nothing outside it is
// touched (scissor), so panels drawn around the canvas by ImGui afterwards are unaffected.
//
// GL state: draw() sets every piece of state it relies on (framebuffer 0, viewport, scissor, blending,
// depth/stencil/cull off, polygon mode, colour mask) and restores none of it; it unbinds its own program,
// vertex array and buffers and disables the scissor test before returning. ImGui's OpenGL 3 backend sets
// its own state, so an ImGui pass can follow directly.
//
// Includes no GL header (GL object names are plain unsigned ints here).
#pragma once

#include <memory>

#include "core/result.hpp"
#include "render/context.hpp"
#include "render/flatten.hpp"
#include "render/scene.hpp"
#include "render/view.hpp"

namespace continuum::render {

/// What the last draw() did.
struct RenderStats {
  int drawCalls = 0;  ///< glDraw* calls (clearing is not one).
  GeometryCounts geometry;
  std::size_t strokeVertices = 0;
  std::size_t strokeTriangles = 0;
  double buildMilliseconds = 0.0;  ///< CPU time spent building the geometry.
};

/// A frame's geometry, built ahead of drawing (Renderer::prepare) on any thread: all of draw()'s CPU work.
struct PreparedFrame {
  SceneGeometry geometry;
  Size framebuffer;
  double pixelRatio = 1.0;
  Rgba background, selection, hover;  ///< The scene's colours the GPU needs.
  double buildMilliseconds = 0.0;
};

class Renderer {
 public:
  /// Compiles the shaders and creates the buffers on the current context (made current, glad loaded). Fails
  /// with the shader compiler's or linker's log.
  static core::Result<std::unique_ptr<Renderer>> create();
  /// Deletes the GL objects; the context that created them must be current.
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Draws `scene` seen through `view` into the default framebuffer, `framebuffer` pixels in size.
  /// `pixelRatio` = framebuffer pixels per screen coordinate (the View works in screen coordinates; scene
  /// widths and glyph sizes are in screen pixels and scale with it). Fails, drawing nothing but the canvas's
  /// background, when the geometry is more than GL could be given (uploadFits); memory the CPU side cannot get
  /// throws std::bad_alloc.
  core::Status draw(const Scene& scene, const View& view, Size framebuffer, double pixelRatio = 1.0);

  /// The two halves of draw(scene, ...): prepare() flattens and tessellates without GL, so it may run on
  /// another thread (reusing `out`'s storage); draw(frame) uploads and draws what it built.
  static void prepare(const Scene& scene, const View& view, Size framebuffer, double pixelRatio, PreparedFrame& out);
  core::Status draw(const PreparedFrame& frame);

  /// The bytes draw(frame) hands to GL: stroke vertices and indices, glyph instances.
  static std::uint64_t uploadBytes(const PreparedFrame& frame);
  /// Whether the frame's geometry can be drawn with the memory this process may still allocate
  /// (render/memory.hpp). A driver that runs out of memory inside a draw call dies of a signal or aborts
  /// rather than report GL_OUT_OF_MEMORY (Mesa's llvmpipe does, and LLVM when it compiles a shader), so
  /// draw() asks first. The driver copies every buffer and bins the triangles, so it wants kUploadFactor
  /// times the bytes plus kDriverSlackBytes for its own work (measured with llvmpipe under ulimit -v: a draw
  /// with about the upload's size left died, one with 1.8 times passed; LLVM's shader compilation aborted
  /// with some 30 MB left). Without an address-space limit, uploads of at most kUncheckedUploadBytes are not
  /// looked at (only the system's available memory could stop them). The message when it cannot:
  /// "picture too large: its geometry (N vertices, M glyphs) needs about X GB to draw, and Y GB can be
  /// allocated".
  static core::Status uploadFits(const PreparedFrame& frame);
  static constexpr std::uint64_t kUploadFactor = 2;
  static constexpr std::uint64_t kDriverSlackBytes = 64u << 20;
  static constexpr std::uint64_t kUncheckedUploadBytes = 16u << 20;

  const RenderStats& stats() const { return stats_; }

 private:
  Renderer() = default;
  core::Status init();
  // Every draw call goes through these, so stats_.drawCalls counts them.
  void drawTriangles(int indexCount);
  void drawGlyphInstances(int count);

  unsigned int strokeProgram_ = 0;
  unsigned int glyphProgram_ = 0;
  unsigned int strokeVao_ = 0;
  unsigned int strokeVertexBuffer_ = 0;
  unsigned int strokeIndexBuffer_ = 0;
  unsigned int glyphVao_ = 0;
  unsigned int glyphBuffer_ = 0;
  int strokeFramebufferSize_ = -1;  // Uniform locations.
  int glyphFramebufferSize_ = -1;
  int glyphPixelRatio_ = -1;
  int glyphSelection_ = -1;
  int glyphHover_ = -1;

  PreparedFrame frame_;  // draw(scene, ...)'s, reused from frame to frame.
  RenderStats stats_;
};

}  // namespace continuum::render
