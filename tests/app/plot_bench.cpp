// plot_bench [N] [WIDTH]: what the curvature plot (app/curvature_plot.hpp) costs per frame on a C² curve of N
// knots (default 10^4, the spiral of make_edit_bench_inputs.py) in a plot WIDTH pixels wide (default 600):
// the first build of its PlotSeries (with its joints classified, and without), an update when nothing changed,
// an update after a drag's move of one knot with its handles (2 segments change) and of a re-solved run of 128
// knots (the C² drag's changed range), layoutPlot of κ along t and along the arc length and of the speed along
// t, and the whole widget in a headless ImGui frame (NewFrame to Render, no GL), alone and as the editor's
// three stacked plots. Prints medians. Not a test: timings depend on the machine and its load.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>

#include <imgui.h>

#include "app/curvature_plot.hpp"
#include "plot_curves.hpp"

namespace {

using namespace continuum;
using Clock = std::chrono::steady_clock;

/// Median of `rounds` runs of f, in microseconds.
double medianMicros(int rounds, const std::function<void()>& f) {
  std::vector<double> times;
  for (int r = 0; r < rounds; ++r) {
    const auto start = Clock::now();
    f();
    times.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 10000;
  const int width = argc > 2 ? std::atoi(argv[2]) : 600;
  if (n < 2 || width < 1) {
    std::fprintf(stderr, "usage: plot_bench [N >= 2] [WIDTH >= 1]\n");
    return 2;
  }
  core::Curve curve = app::plot_curves::interpolatedCurve(app::plot_curves::spiralPoints(n));
  app::PlotSeries series;

  const double build = medianMicros(9, [&] {
    app::PlotSeries fresh;
    fresh.update(curve, width);
  });
  const double buildBare = medianMicros(9, [&] {
    app::PlotSeries fresh(false);
    fresh.update(curve, width);
  });
  series.update(curve, width);
  const double unchanged = medianMicros(101, [&] { series.update(curve, width); });

  // A move of knot n/2 and its handles, back and forth (what a drag of a C¹ knot changes).
  const int mid = n / 2;
  double sign = 1.0;
  int resampled = 0;
  const double moveOne = medianMicros(101, [&] {
    const core::Vec2 d{1e-3 * sign, -1e-3 * sign};
    for (core::Vec2* p : {&curve.knots[mid].p, &curve.knots[mid].in, &curve.knots[mid].out}) *p += d;
    sign = -sign;
    resampled = series.update(curve, width).segmentsResampled;
  });
  const int resampledOne = resampled;
  // 128 knots' handles rewritten (what the incremental C² solve changes around a dragged knot).
  const int from = std::max(1, mid - 64), to = std::min(n - 1, mid + 64);
  const double moveRun = medianMicros(51, [&] {
    for (int k = from; k < to; ++k) {
      curve.knots[k].in.x += 1e-6 * sign;
      curve.knots[k].out.x += 1e-6 * sign;
    }
    sign = -sign;
    resampled = series.update(curve, width).segmentsResampled;
  });

  const app::PlotFrame frame{0.0f, 0.0f, static_cast<float>(width), 200.0f};
  std::size_t points = 0;
  const double layoutT = medianMicros(51, [&] {
    points =
        app::layoutPlot(series, app::plotMapping(series, app::PlotAxis::T, series.kappaRange(), frame)).points.size();
  });
  const double layoutS = medianMicros(51, [&] {
    app::layoutPlot(series, app::plotMapping(series, app::PlotAxis::ArcLength, series.kappaRange(), frame));
  });
  const double layoutSpeed = medianMicros(51, [&] {
    app::layoutPlot(series,
                    app::plotMapping(series, app::PlotAxis::T, series.speedRange(), frame, app::PlotQuantity::Speed));
  });

  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.BackendFlags |= ImGuiBackendFlags_RendererHasVtxOffset;
  unsigned char* pixels = nullptr;
  int tw = 0, th = 0;
  io.Fonts->GetTexDataAsRGBA32(&pixels, &tw, &th);
  io.DisplaySize = ImVec2(static_cast<float>(width) + 100.0f, 400.0f);
  io.DeltaTime = 1.0f / 60.0f;
  app::PlotState state;
  app::PlotInput input;
  input.marker = core::SplineParam{mid, 0.5};
  int vertices = 0;
  const double widget = medianMicros(51, [&] {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(io.DisplaySize);
    ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoDecoration);
    app::drawCurvaturePlot("plot", series, state, input, static_cast<float>(width) + 60.0f, 300.0f);
    ImGui::End();
    ImGui::Render();
    vertices = ImGui::GetDrawData()->TotalVtxCount;
  });
  // The editor's three plots, stacked in one window: speed against t, κ against t, κ against s.
  std::vector<app::PlotState> states(3);
  states[0].quantity = app::PlotQuantity::Speed;
  states[2].axis = app::PlotAxis::ArcLength;
  io.DisplaySize = ImVec2(static_cast<float>(width) + 100.0f, 700.0f);
  int stackedVertices = 0;
  const double stacked = medianMicros(51, [&] {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(io.DisplaySize);
    ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoDecoration);
    const char* ids[] = {"speed", "kappa", "kappa along s"};
    for (int i = 0; i < 3; ++i)
      app::drawCurvaturePlot(ids[i], series, states[i], input, static_cast<float>(width) + 60.0f, 200.0f);
    ImGui::End();
    ImGui::Render();
    stackedVertices = ImGui::GetDrawData()->TotalVtxCount;
  });
  ImGui::DestroyContext();

  std::printf("curve: %d knots, plot %d px wide: %zu samples, %zu joints, %zu polyline points (t)\n", n, width,
              series.samples().size(), series.joints().size(), points);
  std::printf("build (first update)           %9.1f us\n", build);
  std::printf("build, joints not classified   %9.1f us\n", buildBare);
  std::printf("update, nothing changed        %9.1f us\n", unchanged);
  std::printf("update, one knot moved         %9.1f us  (%d segments resampled)\n", moveOne, resampledOne);
  std::printf("update, 128 knots rewritten    %9.1f us  (%d segments resampled)\n", moveRun, resampled);
  std::printf("layoutPlot along t             %9.1f us\n", layoutT);
  std::printf("layoutPlot along arc length    %9.1f us\n", layoutS);
  std::printf("layoutPlot, speed along t      %9.1f us\n", layoutSpeed);
  std::printf("widget frame (ImGui, no GL)    %9.1f us  (%d vertices)\n", widget, vertices);
  std::printf("three stacked plots, one frame %9.1f us  (%d vertices)\n", stacked, stackedVertices);
  return 0;
}
