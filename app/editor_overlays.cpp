// The editor's teaching overlays that live only in the window (issue 13): the influence tint while a knot
// is dragged; and the parameter cursor with its toggles. (The overlays a document stores are drawn by
// `render --editor-style` too: in the scene, app/overlay_scene.hpp, and the numbers box and the hodograph
// inset, app/overlay_panels.hpp.)
#include <algorithm>
#include <cmath>
#include <functional>

#include <imgui.h>

#include "app/editor.hpp"
#include "app/editor_widgets.hpp"
#include "core/edit.hpp"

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
    // A step that would pass a joint stops on it, so that stepping lands exactly where both one-sided sets
    // (t⁻ and t⁺) and their numbers show; the next step goes on from there. A closed curve's joints repeat
    // every span (its closing joint at t0 = t1 too).
    const double slack = 1e-12 * span;
    for (const core::Knot& k : c->curve->knots) {
      for (const double shift : {-span, 0.0, span}) {
        const double j = k.t + shift;
        if (!c->curve->closed && !(j > c->t0 && j < c->t1)) continue;
        if (fraction > 0 ? (j > o.t + slack && j < t) : (j < o.t - slack && j > t)) t = j;
      }
    }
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

}  // namespace continuum::app
