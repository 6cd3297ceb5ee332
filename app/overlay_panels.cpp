#include "app/overlay_panels.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <glm/geometric.hpp>

#include "app/editor_widgets.hpp"
#include "app/imgui_session.hpp"
#include "app/overlay_scene.hpp"
#include "core/bezier.hpp"
#include "core/kinematics.hpp"

namespace continuum::app {

using widgets::formatNumber;
using widgets::toImU32;

namespace {

// The inset's hodograph curve: de Casteljau on its polygon at this many steps.
constexpr int kHodographSteps = 48;

std::string number(double v) {
  return formatNumber(v, 4);
}

std::string optionalNumber(const std::optional<double>& v) {
  return v ? formatNumber(*v, 4) : std::string("undefined");
}

// The particle's numbers: t and the one-sided speeds, curvatures and accelerations at a joint, t, ‖x′‖ and κ
// elsewhere; then the arrow scales.
void particleLines(const OverlayReadout& r, std::vector<std::string>& lines) {
  const core::CursorKinematics& k = *r.cursor;
  if (k.atJoint) {
    lines.push_back("t = " + number(k.t) + "  (joint at knot index " + std::to_string(k.joint) + ")");
    lines.push_back("|x\u2032\u207b| = " + number(k.before.speed) + "   |x\u2032\u207a| = " + number(k.after.speed) +
                    "   ratio " + optionalNumber(k.speedRatio));
    lines.push_back("\u03ba\u207b = " + optionalNumber(k.before.curvature) +
                    "   \u03ba\u207a = " + optionalNumber(k.after.curvature));
    lines.push_back("|x\u2033\u207b| = " + number(std::hypot(k.before.acceleration.x, k.before.acceleration.y)) +
                    "   |x\u2033\u207a| = " + number(std::hypot(k.after.acceleration.x, k.after.acceleration.y)));
  } else {
    lines.push_back("t = " + number(k.t) + "   |x\u2032| = " + number(k.before.speed) +
                    "   \u03ba = " + optionalNumber(k.before.curvature));
  }
  lines.push_back("arrows: x\u2032 \u00d7 " + number(r.velocityScale) + ",  x\u2033 \u00d7 " +
                  number(r.accelerationScale));
}

// The joint construction's numbers: the C¹ ratios, the C² A-frame gap, the G² triangle areas.
void constructionLines(std::int64_t knot, const core::JointConstruction& j, std::vector<std::string>& lines) {
  lines.push_back("Knot " + std::to_string(knot) + ":  a : b = " + optionalNumber(j.lengthRatio) +
                  "   \u0394\u207b : \u0394\u207a = " + number(j.intervalRatio) + "  (C\u00b9: equal)");
  lines.push_back("A-frame |d\u207b \u2212 d\u207a| = " + number(j.dGap) + "  (C\u00b2: 0)");
  lines.push_back("triangles " + number(j.areaBefore) + " : " + number(j.areaAfter) + " = " +
                  optionalNumber(j.areaRatio) + "   a\u00b3/b\u00b3 = " + optionalNumber(j.cubeRatio) +
                  "  (G\u00b2: equal)");
}

/// A numbers box: its lines and its text's size.
struct NumbersBox {
  std::vector<std::string> lines;
  float width = 0.0f, height = 0.0f;
  ImVec2 at;  ///< Where its text starts (top left), once placed.

  void measure() {
    width = 0.0f;
    for (const std::string& line : lines) width = std::max(width, ImGui::CalcTextSize(line.c_str()).x);
    height = ImGui::GetTextLineHeightWithSpacing() * static_cast<float>(lines.size());
  }
};

/// Places `box` at the corner of `c` that hides the least ink and overlaps none of `avoid` (the hodograph
/// inset, boxes placed before); ties go to the first of bottom left, top left, top right, bottom right (the
/// top ones a text line lower, under the editor's caption). False when every corner overlaps one of them. A box
/// wider than the canvas starts at its left edge.
bool placeBox(NumbersBox& box, const OverlayPanels& panels, const render::ScreenRect& c, float scale,
              const std::vector<render::ScreenRect>& avoid) {
  const float pad = kPanelPadPx * scale, lineHeight = ImGui::GetTextLineHeightWithSpacing();
  const float left = static_cast<float>(c.x) + 2 * pad;
  const float right = std::max(left, static_cast<float>(c.x + c.width) - 2 * pad - box.width);
  const float bottom = static_cast<float>(c.y + c.height) - box.height - 2 * pad;
  const float top = std::min(bottom, static_cast<float>(c.y) + 2 * pad + lineHeight);
  bool placed = false;
  double least = 0.0;
  for (const ImVec2& corner : {ImVec2(left, bottom), ImVec2(left, top), ImVec2(right, top), ImVec2(right, bottom)}) {
    const float x0 = corner.x - pad, y0 = corner.y - pad, x1 = corner.x + box.width + pad;
    const float y1 = corner.y + box.height + pad;
    const auto overlaps = [&](const render::ScreenRect& r) {
      return x0 < r.x + r.width && x1 > r.x && y0 < r.y + r.height && y1 > r.y;
    };
    if (std::any_of(avoid.begin(), avoid.end(), overlaps)) continue;
    double hidden = 0.0;
    for (const OverlayPanels::Ink& ink : panels.ink)
      if (ink.at.x >= x0 && ink.at.x <= x1 && ink.at.y >= y0 && ink.at.y <= y1) hidden += ink.weight;
    if (!placed || hidden < least) least = hidden, box.at = corner, placed = true;
  }
  return placed;
}

render::ScreenRect boxRect(const NumbersBox& box, float scale) {
  const float pad = kPanelPadPx * scale;
  return {box.at.x - pad, box.at.y - pad, box.width + 2 * pad, box.height + 2 * pad};
}

void drawBox(ImDrawList& list, const NumbersBox& box, float scale) {
  const float pad = kPanelPadPx * scale, lineHeight = ImGui::GetTextLineHeightWithSpacing();
  list.AddRectFilled(ImVec2(box.at.x - pad, box.at.y - pad),
                     ImVec2(box.at.x + box.width + pad, box.at.y + box.height + pad),
                     toImU32(colours::kCanvas, kNumbersFillAlpha));
  for (std::size_t i = 0; i < box.lines.size(); ++i)
    list.AddText(ImVec2(box.at.x, box.at.y + lineHeight * static_cast<float>(i)), toImU32(colours::kText),
                 box.lines[i].c_str());
}

/// The numbers (what a lecturer reads out, in presentation mode too): the particle's box and the construction's
/// box, each in the corner where it hides least of the figure, apart from each other and from the inset at
/// `inset`; where they do not both find room, one box of both; where that does not leave the inset clear,
/// that box at its best corner with a last line saying the inset has no room, and false (the caller leaves the
/// inset out).
bool drawNumbers(ImDrawList& list, const OverlayPanels& panels, const render::ScreenRect& c, float scale,
                 const std::optional<render::ScreenRect>& inset) {
  std::vector<render::ScreenRect> avoid;
  if (inset) avoid.push_back(*inset);
  std::vector<NumbersBox> boxes;
  for (const std::vector<std::string>* lines : {&panels.numbers, &panels.construction})
    if (!lines->empty()) boxes.push_back({*lines});
  if (boxes.empty()) return true;
  for (NumbersBox& box : boxes) box.measure();
  const auto placeAll = [&] {
    std::vector<render::ScreenRect> taken = avoid;
    for (NumbersBox& box : boxes) {
      if (!placeBox(box, panels, c, scale, taken)) return false;
      taken.push_back(boxRect(box, scale));
    }
    return true;
  };
  bool insetClear = true;
  if (!placeAll()) {
    if (boxes.size() == 2) {  // One box of both.
      boxes[0].lines.insert(boxes[0].lines.end(), boxes[1].lines.begin(), boxes[1].lines.end());
      boxes.pop_back();
      boxes[0].measure();
    }
    if (!placeAll()) {
      insetClear = false;
      boxes[0].lines.push_back("(the hodograph inset has no room beside these numbers)");
      boxes[0].measure();
      placeBox(boxes[0], panels, c, scale, {});
    }
  }
  for (const NumbersBox& box : boxes) drawBox(list, box, scale);
  return insetClear;
}

void drawInset(ImDrawList& list, const HodographInset& inset, const render::ScreenRect& canvas, float scale) {
  // The control polygon of x′(t) (vectors from the inset's origin), the hodograph itself (a quadratic for a
  // cubic segment), and x′ at the cursor as an arrow from the origin.
  const std::optional<render::ScreenRect> rect = hodographInsetRect(canvas, scale);
  if (!rect || inset.polygon.empty()) return;
  const float side = static_cast<float>(rect->width);
  const float pad = kInsetMarginPx * scale;
  const ImVec2 lo(static_cast<float>(rect->x), static_cast<float>(rect->y));
  const ImVec2 hi(lo.x + side, lo.y + side);
  list.AddRectFilled(lo, hi, toImU32(colours::kCanvas, kInsetFillAlpha));
  list.AddRect(lo, hi, toImU32(colours::kPanelBorder));
  list.PushClipRect(lo, hi, true);  // The title and the labels stay inside at any UI scale.
  list.AddText(ImVec2(lo.x + pad, lo.y + 0.5f * pad), toImU32(colours::kText), "hodograph x\u2032(t)");
  // The scale: the origin and every polygon vertex inside, with a margin.
  double extent = 0.0;
  for (const core::Vec2& v : inset.polygon) extent = std::max({extent, std::abs(v.x), std::abs(v.y)});
  if (!(extent > 0.0)) {  // A segment that does not move (all its control points at one place): x′ = 0.
    const ImVec2 origin(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y));
    list.AddCircleFilled(origin, 3.5f * scale, toImU32(render::Rgb{217, 26, 26}));
    list.AddText(ImVec2(lo.x + pad, origin.y + 2 * pad), toImU32(colours::kText), "x\u2032 = 0");
    list.PopClipRect();
    return;
  }
  const float half = 0.5f * side - 2 * pad;
  const ImVec2 origin(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y));
  auto at = [&](core::Vec2 v) {
    return ImVec2(origin.x + static_cast<float>(v.x / extent) * half,
                  origin.y - static_cast<float>(v.y / extent) * half);
  };
  const ImU32 axis = toImU32(render::Rgb{200, 204, 212});
  list.AddLine(ImVec2(lo.x + pad, origin.y), ImVec2(hi.x - pad, origin.y), axis);
  list.AddLine(ImVec2(origin.x, lo.y + pad), ImVec2(origin.x, hi.y - pad), axis);
  const ImU32 grey = toImU32(render::Rgb{120, 128, 140});
  const std::vector<core::Vec2>& polygon = inset.polygon;
  for (std::size_t i = 0; i + 1 < polygon.size(); ++i) list.AddLine(at(polygon[i]), at(polygon[i + 1]), grey, 1.0f);
  for (const core::Vec2& v : polygon) list.AddCircleFilled(at(v), 3.0f * scale, grey);
  std::vector<ImVec2> points;
  for (int i = 0; i <= kHodographSteps; ++i) {
    const double u = i / static_cast<double>(kHodographSteps);
    std::vector<core::Vec2> level = polygon;
    while (level.size() > 1) {
      for (std::size_t j = 0; j + 1 < level.size(); ++j) level[j] = (1.0 - u) * level[j] + u * level[j + 1];
      level.pop_back();
    }
    points.push_back(at(level.front()));
  }
  list.AddPolyline(points.data(), static_cast<int>(points.size()), toImU32(render::Rgb{26, 82, 217}), 0, 2.0f * scale);
  const ImVec2 tip = at(inset.velocity);
  list.AddLine(origin, tip, toImU32(render::Rgb{217, 26, 26}), 2.0f * scale);
  list.AddCircleFilled(tip, 3.5f * scale, toImU32(render::Rgb{217, 26, 26}));
  list.PopClipRect();
}

}  // namespace

OverlayPanels overlayPanels(const core::Document& doc, const render::View* view) {
  const core::OverlaySettings& o = doc.overlays;
  OverlayPanels panels;
  if (!o.particle && !o.construction && !o.hodograph) return panels;
  const OverlayReadout r = overlayReadout(doc);
  if (o.particle && r.cursor) particleLines(r, panels.numbers);
  if (o.construction && r.construction) constructionLines(*o.construction, *r.construction, panels.construction);
  if (o.hodograph && r.cursor) {
    const core::BezierSpline2 spline = core::toSpline(doc.curves[*r.curve]);
    HodographInset inset{core::hodographPolygon(spline, r.cursor->after.segment), r.cursor->after.velocity};
    if (!inset.polygon.empty()) panels.hodograph = std::move(inset);
  }
  if (view && !(panels.numbers.empty() && panels.construction.empty())) {
    for (const core::Curve& curve : doc.curves) {
      const std::size_t n = curve.knots.size();
      for (std::size_t i = 0; i < n; ++i) {
        const core::Knot& k = curve.knots[i];
        for (const core::Vec2 p : {k.p, k.in, k.out}) panels.ink.push_back({view->toScreen(p), 1.0});
        if (i + 1 < n || (curve.closed && n > 1)) {  // The segment's midpoint: (b₀ + 3 b₁ + 3 b₂ + b₃) / 8.
          const core::Knot& b = curve.knots[(i + 1) % n];
          panels.ink.push_back({view->toScreen((k.p + 3.0 * k.out + 3.0 * b.in + b.p) / 8.0), 1.0});
        }
      }
    }
    if (o.construction && r.construction) {
      const core::JointConstruction& j = *r.construction;
      for (const core::Vec2 p : {j.k, j.before1, j.before2, j.after1, j.after2, j.dBefore, j.dAfter})
        panels.ink.push_back({view->toScreen(p), 10.0});
    }
    if (o.particle && r.cursor) {
      for (const core::Kinematics* k : {&r.cursor->before, &r.cursor->after}) {
        panels.ink.push_back({view->toScreen(k->position + r.velocityScale * k->velocity), 10.0});
        panels.ink.push_back({view->toScreen(k->position + r.accelerationScale * k->acceleration), 10.0});
        if (k->centre) {
          panels.ink.push_back({view->toScreen(*k->centre), 10.0});
          const double radius = glm::length(k->position - *k->centre);  // The osculating circle, 16 points.
          for (int i = 0; i < 16; ++i) {
            const double a = 2.0 * std::numbers::pi * i / 16.0;
            panels.ink.push_back({view->toScreen(*k->centre + radius * core::Vec2(std::cos(a), std::sin(a))), 1.0});
          }
        }
      }
      panels.ink.push_back(
          {view->toScreen(r.cursor->after.position), 10.0 * static_cast<double>(panels.ink.size() + 1)});
    }
  }
  return panels;
}

std::optional<render::ScreenRect> hodographInsetRect(const render::ScreenRect& canvas, float uiScale) {
  const float side =
      std::min(kInsetSidePx * uiScale, kInsetMaxFraction * static_cast<float>(std::min(canvas.width, canvas.height)));
  if (side < kInsetMinSidePx) return std::nullopt;
  const float pad = kInsetMarginPx * uiScale;
  return render::ScreenRect{static_cast<float>(canvas.x + canvas.width) - side - pad,
                            static_cast<float>(canvas.y + canvas.height) - side - pad, side, side};
}

void drawOverlayPanels(ImDrawList& list, const OverlayPanels& panels, const render::ScreenRect& canvas, float uiScale) {
  const std::optional<render::ScreenRect> inset =
      panels.hodograph ? hodographInsetRect(canvas, uiScale) : std::optional<render::ScreenRect>();
  const bool insetClear = drawNumbers(list, panels, canvas, uiScale, inset);
  if (panels.hodograph && insetClear) drawInset(list, *panels.hodograph, canvas, uiScale);
}

OverlayPanelPass::OverlayPanelPass() = default;

OverlayPanelPass::~OverlayPanelPass() = default;

core::Status OverlayPanelPass::draw(const OverlayPanels& panels, render::Size picture, float uiScale) {
  if (panels.empty()) return core::Ok{};
  if (!session_) {
    auto session = std::make_unique<ImGuiSession>(UiMetrics{uiScale});
    ImGui::GetIO().BackendPlatformName = "continuum_render";
    if (auto ready = session->initRenderer(); !ready) return ready;
    session_ = std::move(session);
    ++fontBuilds_;
  } else if (session_->metrics().scale != uiScale) {
    session_->setStyle(uiScale, session_->theme());
    ++fontBuilds_;
  }
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(picture.width), static_cast<float>(picture.height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  // As the editor draws them: into the background list, over the canvas (here the whole picture).
  const render::ScreenRect canvas{0.0, 0.0, static_cast<double>(picture.width), static_cast<double>(picture.height)};
  drawOverlayPanels(*ImGui::GetBackgroundDrawList(), panels, canvas, uiScale);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  return core::Ok{};
}

}  // namespace continuum::app
