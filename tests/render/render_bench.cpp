// render_bench [FRAMES]: an offscreen 1600 x 1000 frame of a 10^4-segment spline with its curvature comb
// (teeth, per-segment tip envelopes, joint ticks), drawn FRAMES times (default 15) by the Renderer and then
// through ImGui's draw list (AddBezierCubic per segment, AddLine per tooth and tick, AddPolyline per
// envelope; ImGui's OpenGL 3 backend, as the editor builds it). Prints the median wall time of a whole
// frame each way (CPU work + GPU drawing + glFinish), their ratio and each layer's share, and writes both
// last frames as PNGs to CONTINUUM_RENDER_OUTPUT_DIR, with a frame drawn as the editor will (the Renderer
// on a canvas, then an ImGui window). Not a test: timings depend on the machine and its load.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "render/context.hpp"
#include "render/frame.hpp"
#include "render/gl_loader.hpp"
#include "render/image.hpp"
#include "render/renderer.hpp"
#include "test_scenes.hpp"

namespace {

using continuum::core::Vec2;
namespace render = continuum::render;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

ImU32 imColour(const render::Rgba& c) {
  const auto byte = [](float v) { return static_cast<int>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return IM_COL32(byte(c.r), byte(c.g), byte(c.b), byte(c.a));
}

ImVec2 imPoint(const render::View& view, Vec2 world) {
  const Vec2 p = view.toScreen(world);
  return ImVec2(static_cast<float>(p.x), static_cast<float>(p.y));
}

// The scene through ImGui's draw list, in the Renderer's draw order.
void drawWithImGui(ImDrawList& list, const render::Scene& scene, const render::View& view) {
  for (const render::SegmentSet& teeth : scene.combTeeth) {
    const ImU32 col = imColour(teeth.colour);
    for (std::size_t i = 0; i < teeth.a.size(); ++i) {
      list.AddLine(imPoint(view, teeth.a[i]), imPoint(view, teeth.b[i]), col, teeth.widthPx);
    }
  }
  std::vector<ImVec2> points;
  for (const render::Polyline& line : scene.polylines) {
    points.clear();
    for (const Vec2& p : line.points) points.push_back(imPoint(view, p));
    list.AddPolyline(points.data(), static_cast<int>(points.size()), imColour(line.colour),
                     line.closed ? ImDrawFlags_Closed : ImDrawFlags_None, line.widthPx);
  }
  for (const render::CurveStroke& curve : scene.curves) {
    const ImU32 col = imColour(curve.colour);
    for (std::size_t i = 0; i + 3 < curve.bezier.size(); i += 3) {
      list.AddBezierCubic(imPoint(view, curve.bezier[i]), imPoint(view, curve.bezier[i + 1]),
                          imPoint(view, curve.bezier[i + 2]), imPoint(view, curve.bezier[i + 3]), col, curve.widthPx);
    }
  }
  for (const render::SegmentSet& ticks : scene.ticks) {
    const ImU32 col = imColour(ticks.colour);
    for (std::size_t i = 0; i < ticks.a.size(); ++i) {
      list.AddLine(imPoint(view, ticks.a[i]), imPoint(view, ticks.b[i]), col, ticks.widthPx);
    }
  }
}

template <class Frame>
std::vector<double> time(int frames, Frame&& frame) {
  std::vector<double> ms;
  for (int i = -2; i < frames; ++i) {  // Two warm-up frames (shader compilation, buffer growth).
    const auto start = std::chrono::steady_clock::now();
    frame();
    const double elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (i >= 0) ms.push_back(elapsed);
  }
  return ms;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
  const render::Size size{1600, 1000};
  auto context = render::createOffscreenContext(size);
  if (!context) {
    std::fprintf(stderr, "render_bench: %s\n", context.error().message.c_str());
    return 1;
  }
  auto renderer = render::Renderer::create();
  if (!renderer) {
    std::fprintf(stderr, "render_bench: %s\n", renderer.error().message.c_str());
    return 1;
  }
  const continuum::core::BezierSpline2 spline = render::testing::waveSpline(10000);
  const render::Scene scene = render::testing::combScene(spline);
  const render::View view = render::testing::makeView(size, {0.0, 0.0}, 100.0);
  std::printf("scene: %zu segments, %zu teeth, %zu envelopes, %zu ticks; %dx%d offscreen (%s), %d frames\n",
              spline.segments.size(), scene.combTeeth[0].a.size(), scene.polylines.size(), scene.ticks[0].a.size(),
              size.width, size.height, render::glVersionString().c_str(), frames);

  std::vector<double> build;
  const std::vector<double> ours = time(frames, [&] {
    (void)(*renderer)->draw(scene, view, size);
    (*context)->present();
    build.push_back((*renderer)->stats().buildMilliseconds);
  });
  const render::RenderStats stats = (*renderer)->stats();
  (void)render::writePng(render::readFramebuffer(size),
                         std::string(CONTINUUM_RENDER_OUTPUT_DIR) + "/bench_renderer.png");
  // Where the time goes: each layer alone.
  const auto layer = [&](const char* name, render::Scene part) {
    std::vector<double> cpu;
    const std::vector<double> t = time(std::max(3, frames / 3), [&] {
      (void)(*renderer)->draw(part, view, size);
      (*context)->present();
      cpu.push_back((*renderer)->stats().buildMilliseconds);
    });
    std::printf("  %-10s alone: median %6.1f ms (CPU geometry %5.1f ms), %zu triangles\n", name, median(t), median(cpu),
                (*renderer)->stats().strokeTriangles);
  };
  render::Scene part;
  part.curves = scene.curves;
  layer("curve", part);
  part = {};
  part.combTeeth = scene.combTeeth;
  layer("teeth", part);
  part = {};
  part.polylines = scene.polylines;
  layer("envelopes", part);
  part = {};
  part.ticks = scene.ticks;
  layer("ticks", part);
  layer("nothing", render::Scene{});

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(static_cast<float>(size.width), static_cast<float>(size.height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = 1.0f / 60.0f;
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    std::fprintf(stderr, "render_bench: ImGui's OpenGL 3 backend could not start\n");
    return 1;
  }
  std::size_t imguiVertices = 0;
  const std::vector<double> imgui = time(frames, [&] {
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    drawWithImGui(*ImGui::GetBackgroundDrawList(), scene, view);
    ImGui::Render();
    render::beginFrame(size, {255, 255, 255});
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    (*context)->present();
    imguiVertices = static_cast<std::size_t>(ImGui::GetDrawData()->TotalVtxCount);
  });
  (void)render::writePng(render::readFramebuffer(size), std::string(CONTINUUM_RENDER_OUTPUT_DIR) + "/bench_imgui.png");

  // The editor's order, twice (so each pass also follows the other): the scene, then an ImGui window.
  const render::View inset(render::ScreenRect{400.0, 0.0, 1200.0, 1000.0}, {0.0, 0.0}, 80.0);
  for (int i = 0; i < 2; ++i) {
    render::beginFrame(size, {200, 205, 215});
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(20.0f, 20.0f));
    ImGui::SetNextWindowSize(ImVec2(340.0f, 200.0f));
    ImGui::Begin("ImGui after the Renderer");
    ImGui::TextUnformatted("The canvas is the right 1200 px.");
    ImGui::End();
    ImGui::Render();
    (void)(*renderer)->draw(scene, inset, size);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    (*context)->present();
  }
  (void)render::writePng(render::readFramebuffer(size),
                         std::string(CONTINUUM_RENDER_OUTPUT_DIR) + "/bench_renderer_then_imgui.png");
  renderer->reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext();

  const double a = median(ours), b = median(imgui);
  std::printf("renderer: median %.1f ms per frame (CPU geometry %.1f ms), %d draw calls, %zu vertices, %zu triangles\n",
              a, median(build), stats.drawCalls, stats.strokeVertices, stats.strokeTriangles);
  std::printf("ImGui draw list: median %.1f ms per frame, %zu vertices\n", b, imguiVertices);
  std::printf("ratio ImGui / renderer: %.2fx\n", b / a);
  return 0;
}
