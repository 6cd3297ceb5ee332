#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <glad/gl.h>

#include "render/memory.hpp"
#include "render/program.hpp"
#include "shaders.hpp"  // Generated from assets/shaders/*.glsl (render/embed_shaders.cmake).

namespace continuum::render {

namespace {

const void* offset(std::size_t bytes) {
  return reinterpret_cast<const void*>(bytes);
}

}  // namespace

core::Result<std::unique_ptr<Renderer>> Renderer::create() {
  std::unique_ptr<Renderer> renderer(new Renderer());
  if (auto ready = renderer->init(); !ready) return ready.error();
  return renderer;
}

core::Status Renderer::init() {
  auto stroke = linkProgram({"stroke", shaders::kStrokeVert, shaders::kStrokeFrag});
  if (!stroke) return stroke.error();
  strokeProgram_ = *stroke;
  auto glyph = linkProgram({"glyph", shaders::kGlyphVert, shaders::kGlyphFrag});
  if (!glyph) return glyph.error();
  glyphProgram_ = *glyph;
  strokeFramebufferSize_ = glGetUniformLocation(strokeProgram_, "uFramebufferSize");
  glyphFramebufferSize_ = glGetUniformLocation(glyphProgram_, "uFramebufferSize");
  glyphPixelRatio_ = glGetUniformLocation(glyphProgram_, "uPixelRatio");
  glyphSelection_ = glGetUniformLocation(glyphProgram_, "uSelection");
  glyphHover_ = glGetUniformLocation(glyphProgram_, "uHover");

  // Strokes: StrokeVertex, indexed triangles.
  glGenVertexArrays(1, &strokeVao_);
  glGenBuffers(1, &strokeVertexBuffer_);
  glGenBuffers(1, &strokeIndexBuffer_);
  glBindVertexArray(strokeVao_);
  glBindBuffer(GL_ARRAY_BUFFER, strokeVertexBuffer_);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, strokeIndexBuffer_);  // Part of the vertex array's state.
  constexpr GLsizei kStride = sizeof(StrokeVertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, kStride, offset(offsetof(StrokeVertex, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, kStride, offset(offsetof(StrokeVertex, along)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, kStride, offset(offsetof(StrokeVertex, length)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, kStride, offset(offsetof(StrokeVertex, colour)));

  // Glyphs: one GlyphInstance per instance, the quad's corners from gl_VertexID.
  glGenVertexArrays(1, &glyphVao_);
  glGenBuffers(1, &glyphBuffer_);
  glBindVertexArray(glyphVao_);
  glBindBuffer(GL_ARRAY_BUFFER, glyphBuffer_);
  constexpr GLsizei kGlyphStride = sizeof(GlyphInstance);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, kGlyphStride, offset(offsetof(GlyphInstance, x)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 1, GL_FLOAT, GL_FALSE, kGlyphStride, offset(offsetof(GlyphInstance, radius)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, kGlyphStride, offset(offsetof(GlyphInstance, fill)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, kGlyphStride, offset(offsetof(GlyphInstance, outline)));
  glEnableVertexAttribArray(4);
  glVertexAttribIPointer(4, 1, GL_UNSIGNED_INT, kGlyphStride, offset(offsetof(GlyphInstance, flags)));
  for (GLuint i = 0; i <= 4; ++i) glVertexAttribDivisor(i, 1);

  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return core::Ok{};
}

Renderer::~Renderer() {
  if (glad_glDeleteProgram == nullptr) return;  // GL was never loaded; nothing was created.
  glDeleteBuffers(1, &glyphBuffer_);
  glDeleteVertexArrays(1, &glyphVao_);
  glDeleteBuffers(1, &strokeIndexBuffer_);
  glDeleteBuffers(1, &strokeVertexBuffer_);
  glDeleteVertexArrays(1, &strokeVao_);
  glDeleteProgram(glyphProgram_);
  glDeleteProgram(strokeProgram_);
}

void Renderer::drawTriangles(int indexCount) {
  glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, nullptr);
  ++stats_.drawCalls;
}

void Renderer::drawGlyphInstances(int count) {
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, count);
  ++stats_.drawCalls;
}

core::Status Renderer::draw(const Scene& scene, const View& view, Size framebuffer, double pixelRatio) {
  prepare(scene, view, framebuffer, pixelRatio, frame_);
  return draw(frame_);
}

std::uint64_t Renderer::uploadBytes(const PreparedFrame& frame) {
  const SceneGeometry& g = frame.geometry;
  return static_cast<std::uint64_t>(g.strokes.vertices.size()) * sizeof(StrokeVertex) +
         static_cast<std::uint64_t>(g.strokes.indices.size()) * sizeof(std::uint32_t) +
         static_cast<std::uint64_t>(g.glyphs.size()) * sizeof(GlyphInstance);
}

core::Status Renderer::uploadFits(const PreparedFrame& frame) {
  const std::uint64_t bytes = uploadBytes(frame);
  if (bytes <= kUncheckedUploadBytes && !addressSpaceLimited()) return core::Ok{};
  const std::uint64_t needed = kUploadFactor * bytes + kDriverSlackBytes, available = allocatableBytes();
  // GL sizes and counts are signed 32-bit and 2^31 - 1 indices at most.
  const bool countsFit = frame.geometry.strokes.indices.size() <= static_cast<std::size_t>(INT32_MAX) &&
                         frame.geometry.glyphs.size() <= static_cast<std::size_t>(INT32_MAX);
  if (needed <= available && countsFit) return core::Ok{};
  std::string message = "picture too large: its geometry (";
  message += std::to_string(frame.geometry.strokes.vertices.size());
  message += " vertices, ";
  message += std::to_string(frame.geometry.glyphs.size());
  message += " glyphs) needs about ";
  message += gigabytes(needed);
  message += " to draw, and ";
  message += countsFit ? gigabytes(available) + " can be allocated" : std::string("GL takes at most 2^31 - 1 indices");
  return core::Error{message};
}

void Renderer::prepare(const Scene& scene, const View& view, Size framebuffer, double pixelRatio, PreparedFrame& out) {
  const auto start = std::chrono::steady_clock::now();
  out.framebuffer = framebuffer;
  out.pixelRatio = pixelRatio > 0.0 ? pixelRatio : 1.0;
  out.background = scene.background;
  out.selection = scene.selection;
  out.hover = scene.hover;
  if (framebuffer.width > 0 && framebuffer.height > 0)
    buildSceneGeometry(scene, view, framebuffer.width, framebuffer.height, out.pixelRatio, out.geometry);
  else
    out.geometry.clear();
  out.buildMilliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

core::Status Renderer::draw(const PreparedFrame& frame) {
  stats_ = {};
  const Size framebuffer = frame.framebuffer;
  if (framebuffer.width <= 0 || framebuffer.height <= 0) return core::Ok{};
  const core::Status fits = uploadFits(frame);
  const SceneGeometry& geometry = frame.geometry;
  stats_.buildMilliseconds = frame.buildMilliseconds;
  stats_.geometry = geometry.counts;
  stats_.strokeVertices = geometry.strokes.vertices.size();
  stats_.strokeTriangles = geometry.strokes.triangleCount();

  // Every piece of state the passes rely on.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, framebuffer.width, framebuffer.height);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_STENCIL_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glDisable(GL_FRAMEBUFFER_SRGB);
  glDisable(GL_PRIMITIVE_RESTART);
  glDisable(GL_RASTERIZER_DISCARD);
  glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // The shaders write premultiplied colour.

  // The canvas, in GL's window coordinates (origin bottom-left), whole pixels covering the clip.
  const ScreenRect& clip = geometry.clip;
  const int x0 = static_cast<int>(std::floor(clip.x));
  const int x1 = static_cast<int>(std::ceil(clip.x + clip.width));
  const int top = static_cast<int>(std::floor(clip.y));
  const int bottom = static_cast<int>(std::ceil(clip.y + clip.height));
  glEnable(GL_SCISSOR_TEST);
  glScissor(x0, framebuffer.height - bottom, std::max(0, x1 - x0), std::max(0, bottom - top));
  const Rgba& bg = frame.background;
  glClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
  glClear(GL_COLOR_BUFFER_BIT);

  if (!fits) {  // The canvas shows its background only.
    glDisable(GL_SCISSOR_TEST);
    return fits;
  }

  const auto width = static_cast<float>(framebuffer.width);
  const auto height = static_cast<float>(framebuffer.height);
  const StrokeMesh& strokes = geometry.strokes;
  if (!strokes.indices.empty()) {
    glUseProgram(strokeProgram_);
    glUniform2f(strokeFramebufferSize_, width, height);
    glBindVertexArray(strokeVao_);
    glBindBuffer(GL_ARRAY_BUFFER, strokeVertexBuffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(strokes.vertices.size() * sizeof(StrokeVertex)),
                 strokes.vertices.data(), GL_STREAM_DRAW);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(strokes.indices.size() * sizeof(std::uint32_t)),
                 strokes.indices.data(), GL_STREAM_DRAW);
    drawTriangles(static_cast<int>(strokes.indices.size()));
  }
  const std::vector<GlyphInstance>& glyphs = geometry.glyphs;
  if (!glyphs.empty()) {
    glUseProgram(glyphProgram_);
    glUniform2f(glyphFramebufferSize_, width, height);
    glUniform1f(glyphPixelRatio_, static_cast<float>(frame.pixelRatio));
    glUniform4f(glyphSelection_, frame.selection.r, frame.selection.g, frame.selection.b, frame.selection.a);
    glUniform4f(glyphHover_, frame.hover.r, frame.hover.g, frame.hover.b, frame.hover.a);
    glBindVertexArray(glyphVao_);
    glBindBuffer(GL_ARRAY_BUFFER, glyphBuffer_);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(glyphs.size() * sizeof(GlyphInstance)), glyphs.data(),
                 GL_STREAM_DRAW);
    drawGlyphInstances(static_cast<int>(glyphs.size()));
  }

  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(0);
  glDisable(GL_SCISSOR_TEST);
  return core::Ok{};
}

}  // namespace continuum::render
