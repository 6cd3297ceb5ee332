// The editor's teaching overlays that live only in the window (issue 13): the influence tint while a knot
// is dragged. (The overlays a document stores, drawn by `render --editor-style` too, are in the scene.)
#include <algorithm>
#include <cmath>
#include <functional>

#include <imgui.h>

#include "app/editor.hpp"
#include "app/editor_widgets.hpp"
#include "app/overlay_scene.hpp"
#include "core/edit.hpp"
#include "core/kinematics.hpp"

namespace continuum::app {

using namespace widgets;

namespace {

// Segments that moved less than this (pixels) in the drag are not tinted.
constexpr double kInfluenceFloorPx = 0.5;

}  // namespace

void Editor::drawInfluenceTint(ImDrawList& list) const {
  // While a drag goes on: every segment tinted by how far its control points moved since the button went
  // down, from pale (a fraction of a pixel more than the floor) to deep red (the segment that moved most).
  // Handle modes move a few segments around the knot (local influence); a C² interpolation moves them all,
  // less and less with distance (global influence).
  if (!controller_.document().overlays.influence) return;
  const core::Document* before = controller_.dragStart();
  if (!before) return;
  const core::Document& now = controller_.document();
  struct Moved {
    const core::Curve* curve;
    std::size_t segment;
    double px;
  };
  std::vector<Moved> moved;
  double most = 0.0;
  const double scale = view_.scale();
  for (const core::Curve& curve : now.curves) {
    const auto at = core::findCurve(*before, curve.id);
    if (!at) continue;
    const core::Curve& old = before->curves[static_cast<std::size_t>(*at)];
    const std::size_t n = curve.knots.size();
    if (old.knots.size() != n || old.closed != curve.closed || n < 2) continue;
    const std::size_t segments = curve.closed ? n : n - 1;
    auto shift = [&](core::Vec2 a, core::Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y) * scale; };
    for (std::size_t j = 0; j < segments; ++j) {
      const core::Knot &a = curve.knots[j], &b = curve.knots[(j + 1) % n];
      const core::Knot &a0 = old.knots[j], &b0 = old.knots[(j + 1) % n];
      const double px = std::max({shift(a.p, a0.p), shift(a.out, a0.out), shift(b.in, b0.in), shift(b.p, b0.p)});
      if (px < kInfluenceFloorPx) continue;
      moved.push_back({&curve, j, px});
      most = std::max(most, px);
    }
  }
  if (moved.empty()) return;
  const render::ScreenRect& c = layout_.canvas;
  list.PushClipRect(ImVec2(static_cast<float>(c.x), static_cast<float>(c.y)),
                    ImVec2(static_cast<float>(c.x + c.width), static_cast<float>(c.y + c.height)), true);
  auto screen = [&](core::Vec2 w) {
    const core::Vec2 s = view_.toScreen(w);
    return ImVec2(static_cast<float>(s.x), static_cast<float>(s.y));
  };
  const float width = 7.0f * metrics_.scale;
  for (const Moved& m : moved) {
    const double share = std::log1p(m.px) / std::log1p(most);  // Logarithmic: small moves still show.
    const float alpha = static_cast<float>(0.15 + 0.55 * share);
    const ImU32 colour = toImU32(render::Rgb{255, static_cast<std::uint8_t>(200 - 170 * share), 0}, alpha);
    const std::size_t n = m.curve->knots.size();
    const core::Knot &a = m.curve->knots[m.segment], &b = m.curve->knots[(m.segment + 1) % n];
    list.AddBezierCubic(screen(a.p), screen(a.out), screen(b.in), screen(b.p), colour, width, 16);
  }
  list.PopClipRect();
}

}  // namespace continuum::app

// ---- The parameter cursor and the overlays a document stores -------------------------------------------------

namespace continuum::app {

namespace {

// The curve the cursor runs on and its parameter range (from the knots: no spline is built, as this is asked
// several times a frame while the cursor plays); none when the overlays name no curve with a segment.
struct CursorCurve {
  const core::Curve* curve = nullptr;
  double t0 = 0.0, t1 = 1.0;
};

std::optional<CursorCurve> cursorCurve(const core::Document& doc) {
  if (!doc.overlays.curve) return std::nullopt;
  const auto at = core::findCurve(doc, *doc.overlays.curve);
  if (!at) return std::nullopt;
  CursorCurve c;
  c.curve = &doc.curves[static_cast<std::size_t>(*at)];
  if (core::segmentCount(*c.curve) == 0) return std::nullopt;
  c.t0 = c.curve->knots.front().t;
  c.t1 = c.curve->closed ? c.curve->tClose : c.curve->knots.back().t;
  return c;
}

std::string number(double v) {
  return formatNumber(v, 4);
}

std::string optionalNumber(const std::optional<double>& v) {
  return v ? formatNumber(*v, 4) : std::string("undefined");
}

}  // namespace

bool Editor::cursorOverlayOn() const {
  const core::OverlaySettings& o = controller_.document().overlays;
  return o.particle || o.decasteljau || o.hodograph || o.plots.speed || o.plots.curvature || o.plots.arcLength;
}

void Editor::setOverlay(const std::function<void(core::OverlaySettings&)>& change) {
  core::OverlaySettings o = controller_.document().overlays;
  change(o);
  // The cursor needs a curve: the plotted one (the selection's, else the hovered one, else the first).
  const core::Document& doc = controller_.document();
  if (!o.curve || !core::findCurve(doc, *o.curve))
    if (const core::Curve* c = plottedCurve()) {
      o.curve = c->id;
      o.t = c->knots.empty() ? 0.0 : c->knots.front().t;
    }
  controller_.setOverlays(o);
}

void Editor::toggleOverlay(int which) {
  const std::set<std::int64_t>& selection = controller_.selection();
  const core::OverlaySettings& now = controller_.document().overlays;
  std::string said;
  setOverlay([&](core::OverlaySettings& o) {
    // The plain toggles: which flag, and what the status line says when it turns on and off.
    struct Toggle {
      int key;
      bool core::OverlaySettings::*flag;
      const char* on;
      const char* off;
    };
    static constexpr Toggle kToggles[] = {
        {1, &core::OverlaySettings::particle, "Particle shown (velocity, acceleration, osculating circle)",
         "Particle hidden"},
        {2, &core::OverlaySettings::decasteljau, "De Casteljau shown", "De Casteljau hidden"},
        {3, &core::OverlaySettings::hodograph, "Hodograph shown", "Hodograph hidden"},
        {5, &core::OverlaySettings::parameterizations, "Parameterizations side by side", "Parameterizations hidden"},
        {6, &core::OverlaySettings::influence, "Influence tint while dragging on", "Influence tint off"},
    };
    for (const Toggle& toggle : kToggles) {
      if (toggle.key != which) continue;
      bool& flag = o.*toggle.flag;
      flag = !flag;
      said = flag ? toggle.on : toggle.off;
      return;
    }
    switch (which) {
      case 4:
        // The joint construction at the selected knot; again (or nothing selected) hides it.
        if (selection.size() == 1 && o.construction != *selection.begin()) {
          o.construction = *selection.begin();
          said = "Joint construction at knot " + std::to_string(*o.construction);
        } else {
          o.construction.reset();
          said = selection.empty() && !now.construction ? "Joint construction: select a knot first"
                                                        : "Joint construction hidden";
        }
        break;
      case 7: {
        const bool on = !(o.plots.speed || o.plots.curvature || o.plots.arcLength);
        if (!showPlot_) keepSight();
        o.plots.speed = o.plots.curvature = o.plots.arcLength = on;
        said = on ? "Speed and curvature plots shown" : "Speed and curvature plots hidden";
        break;
      }
      default:
        break;
    }
  });
  if (!said.empty()) post(said, Severity::Info);
}

void Editor::stepCursor(double fraction) {
  const std::optional<CursorCurve> c = cursorCurve(controller_.document());
  if (!c) {
    setOverlay([](core::OverlaySettings&) {});
    return;
  }
  const double span = c->t1 - c->t0;
  setOverlay([&](core::OverlaySettings& o) {
    double t = o.t + fraction * span;
    if (c->curve->closed) {
      t = c->t0 + std::fmod(std::fmod(t - c->t0, span) + span, span);
    } else {
      t = std::clamp(t, c->t0, c->t1);
    }
    o.t = t;
  });
}

void Editor::advanceCursor(double seconds) {
  // Play: the cursor moves at a constant rate in the global parameter, kCursorSecondsPerSweep for the whole
  // curve at speed 1; an open curve starts again from its beginning.
  if (!playing_) return;
  const std::optional<CursorCurve> c = cursorCurve(controller_.document());
  if (!c) {
    playing_ = false;
    return;
  }
  const double span = c->t1 - c->t0;
  setOverlay([&](core::OverlaySettings& o) {
    double t = o.t + seconds * playSpeed_ * span / kCursorSecondsPerSweep;
    if (t > c->t1) t = c->curve->closed ? c->t0 + std::fmod(t - c->t0, span) : c->t0;
    o.t = t;
  });
}

void Editor::drawCursorBar() {
  // Play/pause, the global-t slider and the speed, over the plots.
  const std::optional<CursorCurve> c = cursorCurve(controller_.document());
  if (ImGui::Button(playing_ ? "Pause" : "Play")) playing_ = !playing_;
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Play or pause the particle (Ctrl+P); [ and ] step, { and } by ten");
  ImGui::SameLine();
  if (!c) {
    ImGui::TextDisabled("Parameter cursor: Ctrl+1 shows the particle on the selected curve");
    return;
  }
  double t = controller_.document().overlays.t;
  ImGui::SetNextItemWidth(std::max(60.0f, ImGui::GetContentRegionAvail().x * 0.6f));
  if (ImGui::SliderScalar("t##cursor", ImGuiDataType_Double, &t, &c->t0, &c->t1, "t = %.4f"))
    setOverlay([&](core::OverlaySettings& o) { o.t = t; });
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  fieldRects_["cursor t"] = render::ScreenRect{lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
  ImGui::SameLine();
  float speed = static_cast<float>(playSpeed_);
  ImGui::SetNextItemWidth(std::max(40.0f, ImGui::GetContentRegionAvail().x * 0.6f));
  if (ImGui::SliderFloat("speed##cursor", &speed, 0.05f, 4.0f, "speed %.2f\u00d7", ImGuiSliderFlags_Logarithmic))
    playSpeed_ = speed;
}

void Editor::drawOverlayNumbers(ImDrawList& list) const {
  // The numbers behind the particle and the joint construction, at the canvas's bottom left: what a lecturer
  // reads out (visible in presentation mode too).
  const core::Document& doc = controller_.document();
  const core::OverlaySettings& o = doc.overlays;
  if (!o.particle && !o.construction) return;
  const OverlayReadout r = overlayReadout(doc);
  std::vector<std::string> lines;
  if (o.particle && r.cursor) {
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
  if (o.construction && r.construction) {
    const core::JointConstruction& j = *r.construction;
    lines.push_back("Knot " + std::to_string(*o.construction) + ":  a : b = " + optionalNumber(j.lengthRatio) +
                    "   \u0394\u207b : \u0394\u207a = " + number(j.intervalRatio) + "  (C\u00b9: equal)");
    lines.push_back("A-frame |d\u207b \u2212 d\u207a| = " + number(j.dGap) + "  (C\u00b2: 0)");
    lines.push_back("triangles " + number(j.areaBefore) + " : " + number(j.areaAfter) + " = " +
                    optionalNumber(j.areaRatio) + "   a\u00b3/b\u00b3 = " + optionalNumber(j.cubeRatio) +
                    "  (G\u00b2: equal)");
  }
  if (lines.empty()) return;
  const render::ScreenRect& c = layout_.canvas;
  const float pad = 6.0f * metrics_.scale;
  float width = 0.0f;
  for (const std::string& line : lines) width = std::max(width, ImGui::CalcTextSize(line.c_str()).x);
  const float lineHeight = ImGui::GetTextLineHeightWithSpacing();
  const float height = lineHeight * static_cast<float>(lines.size());
  const ImVec2 at(static_cast<float>(c.x) + 2 * pad, static_cast<float>(c.y + c.height) - height - 2 * pad);
  list.AddRectFilled(ImVec2(at.x - pad, at.y - pad),
                     ImVec2(at.x + width + pad, at.y + lineHeight * static_cast<float>(lines.size()) + pad),
                     toImU32(colours::kCanvas, 0.85f));
  for (std::size_t i = 0; i < lines.size(); ++i)
    list.AddText(ImVec2(at.x, at.y + lineHeight * static_cast<float>(i)), toImU32(colours::kText), lines[i].c_str());
}

void Editor::drawHodographInset(ImDrawList& list) const {
  // The hodograph of the segment under the cursor in an inset at the canvas's bottom right: the control
  // polygon of x′(t) (vectors from the inset's origin, scaled by 1/Δ), the hodograph itself (a quadratic for a
  // cubic segment), and x′ at the cursor as an arrow from the origin.
  const core::Document& doc = controller_.document();
  if (!doc.overlays.hodograph) return;
  const std::optional<CursorCurve> c = cursorCurve(doc);
  if (!c) return;
  const core::BezierSpline2 spline = core::toSpline(*c->curve);
  const core::CursorKinematics k = core::cursorKinematics(spline, doc.overlays.t);
  const int segment = k.after.segment;
  const std::vector<core::Vec2> polygon = core::hodographPolygon(spline, segment);
  if (polygon.empty()) return;
  const render::ScreenRect& canvas = layout_.canvas;
  const float side =
      std::min(220.0f * metrics_.scale, 0.4f * static_cast<float>(std::min(canvas.width, canvas.height)));
  if (side < 40.0f) return;
  const float pad = 8.0f * metrics_.scale;
  const ImVec2 lo(static_cast<float>(canvas.x + canvas.width) - side - pad,
                  static_cast<float>(canvas.y + canvas.height) - side - pad);
  const ImVec2 hi(lo.x + side, lo.y + side);
  list.AddRectFilled(lo, hi, toImU32(colours::kCanvas, 0.92f));
  list.AddRect(lo, hi, toImU32(colours::kPanelBorder));
  // The scale: the origin and every polygon vertex inside, with a margin.
  double extent = 0.0;
  for (const core::Vec2& v : polygon) extent = std::max({extent, std::abs(v.x), std::abs(v.y)});
  if (!(extent > 0.0)) return;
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
  for (std::size_t i = 0; i + 1 < polygon.size(); ++i) list.AddLine(at(polygon[i]), at(polygon[i + 1]), grey, 1.0f);
  for (const core::Vec2& v : polygon) list.AddCircleFilled(at(v), 3.0f * metrics_.scale, grey);
  // The hodograph curve: de Casteljau on the polygon at a few dozen parameters.
  std::vector<ImVec2> points;
  for (int i = 0; i <= 48; ++i) {
    const double u = i / 48.0;
    std::vector<core::Vec2> level = polygon;
    while (level.size() > 1) {
      for (std::size_t j = 0; j + 1 < level.size(); ++j) level[j] = (1.0 - u) * level[j] + u * level[j + 1];
      level.pop_back();
    }
    points.push_back(at(level.front()));
  }
  list.AddPolyline(points.data(), static_cast<int>(points.size()), toImU32(render::Rgb{26, 82, 217}), 0,
                   2.0f * metrics_.scale);
  // x′ at the cursor (the t⁺ side at a joint).
  const ImVec2 tip = at(k.after.velocity);
  list.AddLine(origin, tip, toImU32(render::Rgb{217, 26, 26}), 2.0f * metrics_.scale);
  list.AddCircleFilled(tip, 3.5f * metrics_.scale, toImU32(render::Rgb{217, 26, 26}));
  list.AddText(ImVec2(lo.x + pad, lo.y + 0.5f * pad), toImU32(colours::kText), "hodograph x\u2032(t)");
}

}  // namespace continuum::app
