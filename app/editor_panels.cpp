// The editor's side panel: the document's name, the legend of knot modes, and four tabs: the knot
// inspector (position, handles as points and as length and angle, t and the intervals, mode; every field
// one undo entry), the curve's settings (kind, interpolation, comb) with the list of curves, the continuity
// inspector (each joint's measured (C, G) and the numbers behind it, beside the mode its knot asks for,
// and the modes that could not hold), and the view.
#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstdlib>
#include <numbers>

#include <imgui.h>

#include "app/editor.hpp"
#include "app/editor_widgets.hpp"
#include "app/overlay_scene.hpp"
#include "app/scene_builder.hpp"
#include "core/continuity.hpp"
#include "core/edit.hpp"

namespace continuum::app {

using namespace widgets;

namespace {

// Two number fields on one line, each with its short label after it.
constexpr float kPairWidth = 0.34f;

constexpr core::KnotMode kModes[] = {core::KnotMode::C0, core::KnotMode::G1, core::KnotMode::C1, core::KnotMode::G2,
                                     core::KnotMode::C2};

std::string order(const char* letter, int r) {
  if (r < 0) return "gap";
  static const char* const kSuperscripts[] = {"\u2070", "\u00b9", "\u00b2"};
  return std::string(letter) + kSuperscripts[std::min(r, 2)];
}

std::string optionalNumber(const std::optional<double>& v, int digits = 4) {
  return v ? formatNumber(*v, digits) : std::string("\u2014");
}

// A number as typed in a field: finite and within the range documents hold.
std::optional<double> parseField(const std::string& text) {
  // Decimal only (std::from_chars: no hexadecimal, no "inf" or "nan" beyond the finite check), one optional
  // sign, blanks around.
  std::size_t first = text.find_first_not_of(" \t"), last = text.find_last_not_of(" \t");
  if (first == std::string::npos) return std::nullopt;
  if (text[first] == '+') ++first;
  if (first > last) return std::nullopt;
  double v = 0.0;
  const char* end = text.data() + last + 1;
  const auto r = std::from_chars(text.data() + first, end, v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v) || std::abs(v) > core::kMaxInputMagnitude)
    return std::nullopt;
  return v;
}

const core::Knot* knotById(const core::Document& doc, std::int64_t id, const core::Curve** curve = nullptr,
                           std::size_t* index = nullptr) {
  const auto at = core::findKnot(doc, id);
  if (!at) return nullptr;
  if (curve) *curve = &doc.curves[at->curve];
  if (index) *index = at->knot;
  return &doc.curves[at->curve].knots[at->knot];
}

}  // namespace

std::optional<double> Editor::numberField(const char* label, std::optional<double> value, bool enabled,
                                          float widthFraction) {
  // What is typed stays in editing_ until the field is left (Enter, Tab or a click elsewhere); then it is
  // committed once, as one undo entry. An empty field shows "mixed" when the selection's values differ.
  const ImGuiID id = ImGui::GetID(label);
  const bool mine = editing_ && editing_->first == id;
  const std::string shown = mine ? editing_->second : (value ? formatNumber(*value, 9) : std::string());
  char buffer[64];
  const std::size_t n = std::min(shown.size(), sizeof buffer - 1);
  shown.copy(buffer, n);
  buffer[n] = '\0';
  if (!enabled) ImGui::BeginDisabled();
  const float full = ImGui::GetWindowContentRegionMax().x - ImGui::GetWindowContentRegionMin().x;
  ImGui::SetNextItemWidth(std::max(40.0f, full * widthFraction));
  // Any character may be typed (a filter would turn "1,5" into 15 silently); what is not a number is refused
  // when the field is left.
  if (ImGui::InputTextWithHint(label,
                               !enabled ? "\u2014"
                               : value  ? ""
                                        : "mixed",
                               buffer, sizeof buffer, ImGuiInputTextFlags_AutoSelectAll))
    editing_ = std::make_pair(id, std::string(buffer));
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  std::string name = label;
  name = fieldScope_ + name.substr(0, name.find("##"));
  fieldRects_[name] = render::ScreenRect{lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
  std::optional<double> commit;
  if (ImGui::IsItemDeactivated() && editing_ && editing_->first == id) {
    // Escape gives the field back its value (ImGui reverts the text); an emptied field changes nothing.
    const std::string typed = editing_->second;
    editing_.reset();
    const bool cancelled = ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
    const bool blank = typed.find_first_not_of(" \t") == std::string::npos;
    if (!cancelled && !blank) {
      commit = parseField(typed);
      if (!commit) post("Not a number within \u00b11e15: '" + typed + "'", Severity::Error);
    }
  }
  if (!enabled) ImGui::EndDisabled();
  return commit;
}

void Editor::drawSidePanel() {
  fieldRects_.clear();
  const render::ScreenRect& p = layout_.panel;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(p.x), static_cast<float>(p.y)), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(p.width), static_cast<float>(p.height)), ImGuiCond_Always);
  constexpr ImGuiWindowFlags kFlags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##side panel", nullptr, kFlags)) {
    ImGui::TextUnformatted(path_.empty() ? "untitled" : fileName(path_).c_str());
    if (imported_) {
      ImGui::SameLine();
      ImGui::TextDisabled("(imported)");
    }
    std::size_t knotCount = 0;
    for (const core::Curve& curve : controller_.document().curves) knotCount += curve.knots.size();
    if (message_.severity == Severity::Error) {
      ImGui::PushStyleColor(ImGuiCol_Text, toImVec4(colours::kError));
      ImGui::TextWrapped("%s", message_.text.c_str());
      ImGui::PopStyleColor();
    }
    ImGui::TextDisabled("%zu curve%s, %zu knot%s", controller_.document().curves.size(),
                        controller_.document().curves.size() == 1 ? "" : "s", knotCount, knotCount == 1 ? "" : "s");
    ImGui::TextDisabled("Tool: %s", controller_.tool() == Tool::Pen ? "pen (P)" : "select (S)");

    // The legend: each mode's glyph (the canvas's shape and colour) with its symbol in one row; hovering it
    // gives the designer's words. The mode menus and the inspector's combo name them in full.
    {
      const float icon = kKnotGlyphSizePx * metrics_.scale;
      const ImGuiStyle& style = ImGui::GetStyle();
      float widest = 0.0f;
      for (core::KnotMode mode : kModes) widest = std::max(widest, ImGui::CalcTextSize(modeStyle(mode).symbol).x);
      // Five columns where they fit, else as many as do (the rest on the next row).
      const float entry = ImGui::GetTextLineHeight() + style.ItemSpacing.x + widest + style.ItemSpacing.x;
      const float avail = ImGui::GetContentRegionAvail().x;
      const int perRow = std::clamp(static_cast<int>(avail / entry), 1, 5);
      const float column = std::max(entry, avail / static_cast<float>(perRow));
      const float x0 = ImGui::GetCursorPosX();
      int i = 0;
      for (core::KnotMode mode : kModes) {
        if (i % perRow != 0) ImGui::SameLine(x0 + column * static_cast<float>(i % perRow));
        ++i;
        ImGui::BeginGroup();
        modeIcon(mode, icon);
        ImGui::SameLine();
        ImGui::TextUnformatted(modeStyle(mode).symbol);
        ImGui::EndGroup();
        if (ImGui::IsItemHovered())
          ImGui::SetTooltip("%s%s", modeStyle(mode).label,
                            mode == core::KnotMode::C1
                                ? "\nParametric C\u00b9: handle lengths in the ratio of the intervals,\n"
                                  "mirror-symmetric only when the intervals are equal."
                                : "");
      }
    }
    auto tabFlags = [&](PanelTab tab) {
      return pendingTab_ == tab ? ImGuiTabItemFlags_SetSelected : ImGuiTabItemFlags_None;
    };
    if (ImGui::BeginTabBar("##panel tabs", ImGuiTabBarFlags_FittingPolicyScroll)) {
      if (ImGui::BeginTabItem("Knot", nullptr, tabFlags(PanelTab::Knot))) {
        drawKnotInspector();
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Curve", nullptr, tabFlags(PanelTab::Curve))) {
        drawCurveSettings();
        drawParameterizationTable();
        ImGui::Separator();
        drawCurveList();
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("Continuity", nullptr, tabFlags(PanelTab::Continuity))) {
        drawContinuity();
        ImGui::EndTabItem();
      }
      if (ImGui::BeginTabItem("View", nullptr, tabFlags(PanelTab::View))) {
        const core::Box<2> visible = view_.visibleWorld();
        ImGui::Text("Zoom %s %%  (1 unit = %s px)", formatNumber(100.0 * view_.zoom()).c_str(),
                    formatNumber(view_.scale()).c_str());
        ImGui::Text("x %s \u2026 %s", formatNumber(visible.lo.x).c_str(), formatNumber(visible.hi.x).c_str());
        ImGui::Text("y %s \u2026 %s", formatNumber(visible.lo.y).c_str(), formatNumber(visible.hi.y).c_str());
        ImGui::Text("Grid %s, snapping %s", controller_.gridOn() ? "on" : "off", controller_.snapping() ? "on" : "off");
        ImGui::Text("UI scale %g\u00d7, %s theme", metrics_.scale,
                    theme_ == Theme::HighContrast ? "high-contrast" : "light");
        ImGui::EndTabItem();
      }
      ImGui::EndTabBar();
      pendingTab_.reset();
    }
  }
  ImGui::End();
  takeControllerStatus();
}

void Editor::drawKnotInspector() {
  Controller& c = controller_;
  const core::Document& doc = c.document();
  const std::set<std::int64_t>& selected = c.selection();
  if (selected.empty()) {
    ImGui::TextDisabled("Nothing selected: click a knot, or Tab.");
    return;
  }
  ImGui::PushID("knot inspector");
  if (selected.size() == 1) {
    const core::Curve* curve = nullptr;
    std::size_t index = 0;
    const core::Knot* kp = knotById(doc, *selected.begin(), &curve, &index);
    if (!kp) {
      ImGui::PopID();
      return;
    }
    const core::Knot k = *kp;  // The fields below may change the document.
    const bool handles = curve->kind == core::CurveKind::Handles;
    modeIcon(k.mode, kKnotGlyphSizePx * metrics_.scale);
    ImGui::SameLine();
    ImGui::Text("Knot %" PRId64 " of curve %" PRId64, k.id, curve->id);
    if (ImGui::BeginCombo("mode", modeStyle(k.mode).label)) {
      for (core::KnotMode mode : kModes)
        if (ImGui::Selectable(modeStyle(mode).label, mode == k.mode)) c.setMode(mode);
      ImGui::EndCombo();
    }
    ImGui::TextDisabled("Position");
    if (auto x = numberField("x##p", k.p.x, true, kPairWidth))
      c.movePoints({{k.id, core::KnotPart::Point, {*x, k.p.y}}}, "Set x");
    ImGui::SameLine();
    if (auto y = numberField("y##p", k.p.y, true, kPairWidth))
      c.movePoints({{k.id, core::KnotPart::Point, {k.p.x, *y}}}, "Set y");
    // Handles: as points, and as length and angle (degrees, counterclockwise from +x) about the knot.
    const bool hasIn = app::hasIn(*curve, index), hasOut = app::hasOut(*curve, index);
    for (int side = 0; side < 2; ++side) {
      const bool exists = side == 0 ? hasIn : hasOut;
      const core::KnotPart part = side == 0 ? core::KnotPart::In : core::KnotPart::Out;
      const core::Vec2 h = side == 0 ? k.in : k.out;
      const core::Vec2 d = h - k.p;
      const double length = std::hypot(d.x, d.y);
      const double angle = std::atan2(d.y, d.x) * 180.0 / std::numbers::pi;
      ImGui::PushID(side);
      fieldScope_ = side == 0 ? "in " : "out ";
      ImGui::TextDisabled(side == 0 ? "In handle%s" : "Out handle%s", !exists   ? " (unused: end knot)"
                                                                      : handles ? ""
                                                                                : " (derived by the interpolation)");
      const bool editable = exists && handles;
      const char* what = side == 0 ? "Set in handle" : "Set out handle";
      if (auto x = numberField("x", h.x, editable, kPairWidth)) c.movePoints({{k.id, part, {*x, h.y}}}, what);
      ImGui::SameLine();
      if (auto y = numberField("y", h.y, editable, kPairWidth)) c.movePoints({{k.id, part, {h.x, *y}}}, what);
      if (auto len = numberField("r", length, editable, kPairWidth)) {
        const double a = angle * std::numbers::pi / 180.0;
        c.movePoints({{k.id, part, k.p + *len * core::Vec2{std::cos(a), std::sin(a)}}}, what);
      }
      ImGui::SameLine();
      if (auto deg = numberField("\u03b8\u00b0", angle, editable, kPairWidth)) {
        const double a = *deg * std::numbers::pi / 180.0;
        c.movePoints({{k.id, part, k.p + length * core::Vec2{std::cos(a), std::sin(a)}}}, what);
      }
      ImGui::PopID();
      fieldScope_.clear();
    }
    ImGui::TextDisabled(handles ? "Parameter" : "Parameter (set by the parameterization)");
    if (auto t = numberField("t", k.t, handles)) c.setKnotT(k.id, *t);
    const std::size_t n = curve->knots.size();
    const bool hasBefore = curve->closed || index > 0;
    const bool hasAfter = curve->closed || index + 1 < n;
    const std::size_t before = (index + n - 1) % n;
    if (auto d =
            numberField("\u0394 before",
                        hasBefore ? std::optional(core::intervalOf(*curve, static_cast<int>(before))) : std::nullopt,
                        handles && hasBefore, kPairWidth))
      c.setInterval(curve->knots[before].id, *d);
    ImGui::SameLine();
    if (auto d = numberField("\u0394 after",
                             hasAfter ? std::optional(core::intervalOf(*curve, static_cast<int>(index))) : std::nullopt,
                             handles && hasAfter, kPairWidth))
      c.setInterval(k.id, *d);
    if (hasBefore && hasAfter && core::hasJoint(*curve, static_cast<int>(index))) {
      const double ratio =
          core::intervalOf(*curve, static_cast<int>(before)) / core::intervalOf(*curve, static_cast<int>(index));
      ImGui::TextDisabled("\u0394 before : \u0394 after = %s (C\u00b9 handle lengths in this ratio)",
                          formatNumber(ratio).c_str());
    }
    ImGui::PopID();
    return;
  }
  // Several knots: the fields they share; a field edited applies to every one of them.
  std::optional<core::KnotMode> mode;
  std::optional<double> x, y;
  bool mixedMode = false, mixedX = false, mixedY = false, first = true;
  std::vector<const core::Knot*> knots;
  for (std::int64_t id : selected) {
    const core::Knot* k = knotById(doc, id);
    if (!k) continue;
    knots.push_back(k);
    if (first) {
      mode = k->mode;
      x = k->p.x;
      y = k->p.y;
      first = false;
      continue;
    }
    mixedMode = mixedMode || k->mode != *mode;
    mixedX = mixedX || k->p.x != *x;
    mixedY = mixedY || k->p.y != *y;
  }
  ImGui::Text("%zu knots selected", knots.size());
  if (ImGui::BeginCombo("mode", mixedMode || !mode ? "mixed" : modeStyle(*mode).label)) {
    for (core::KnotMode m : kModes)
      if (ImGui::Selectable(modeStyle(m).label, !mixedMode && mode == m)) c.setMode(m);
    ImGui::EndCombo();
  }
  std::vector<core::PointMove> moves;
  const std::optional<double> newX = numberField("x##many", mixedX ? std::nullopt : x, true, kPairWidth);
  ImGui::SameLine();
  const std::optional<double> newY = numberField("y##many", mixedY ? std::nullopt : y, true, kPairWidth);
  if (newX) {
    for (const core::Knot* k : knots) moves.push_back({k->id, core::KnotPart::Point, {*newX, k->p.y}});
    c.movePoints(std::move(moves), "Set x");
  } else if (newY) {
    for (const core::Knot* k : knots) moves.push_back({k->id, core::KnotPart::Point, {k->p.x, *newY}});
    c.movePoints(std::move(moves), "Set y");
  }
  ImGui::PopID();
}

void Editor::drawCurveSettings() {
  Controller& c = controller_;
  const core::Document& doc = c.document();
  const std::vector<std::int64_t> targets = c.targetCurves();
  if (targets.empty()) {
    ImGui::TextDisabled("No curves: P draws one.");
    return;
  }
  const auto at = core::findCurve(doc, targets.front());
  if (!at) return;
  const core::Curve curve = doc.curves[static_cast<std::size_t>(*at)];
  ImGui::PushID("curve settings");
  // Several curves: this tab shows and sets the first; the Curve menu sets every one (one undo step).
  const char* which = targets.size() <= 1     ? ""
                      : c.selection().empty() ? " (the first; select a knot of another to see it)"
                                              : " (of those selected; the Curve menu sets all of them)";
  ImGui::TextWrapped("Curve %" PRId64 "%s", curve.id, which);
  bool closed = curve.closed;
  if (ImGui::Checkbox("closed (Alt+C)", &closed)) c.setClosed(curve.id, closed);
  int kind = curve.kind == core::CurveKind::Interpolate ? 1 : 0;
  if (ImGui::RadioButton("handles", &kind, 0)) c.setCurveKind(curve.id, core::CurveKind::Handles);
  ImGui::SameLine();
  if (ImGui::RadioButton("interpolate", &kind, 1)) c.setCurveKind(curve.id, core::CurveKind::Interpolate);
  if (curve.kind == core::CurveKind::Interpolate) {
    core::InterpolationSettings s = curve.interpolation;
    bool changed = false;
    if (ImGui::BeginCombo("parameterization", core::name(s.parameterization))) {
      for (core::Parameterization p :
           {core::Parameterization::Uniform, core::Parameterization::Chordal, core::Parameterization::Centripetal,
            core::Parameterization::Foley, core::Parameterization::Affine})
        if (ImGui::Selectable(core::name(p), p == s.parameterization)) {
          s.parameterization = p;
          changed = true;
        }
      ImGui::EndCombo();
    }
    if (!curve.closed) {
      for (int end = 0; end < 2; ++end) {
        if (ImGui::BeginCombo(end == 0 ? "start" : "end", core::name(s.end[end]))) {
          for (core::EndCondition e :
               {core::EndCondition::Natural, core::EndCondition::Bessel, core::EndCondition::Clamped,
                core::EndCondition::NotAKnot, core::EndCondition::Quadratic})
            if (ImGui::Selectable(core::name(e), e == s.end[end])) {
              s.end[end] = e;
              changed = true;
            }
          ImGui::EndCombo();
        }
        if (s.end[end] == core::EndCondition::Clamped) {
          // The tangent dx/dt at that end (FORMAT.md `fit`); its handle on the canvas drags it too.
          std::optional<core::Vec2>& tangent = end == 0 ? s.startTangent : s.endTangent;
          const core::Vec2 v = tangent.value_or(core::Vec2{1.0, 0.0});
          ImGui::PushID(end);
          fieldScope_ = end == 0 ? "start " : "end ";
          if (auto tx = numberField("tangent x", v.x, true, kPairWidth)) {
            tangent = core::Vec2{*tx, v.y};
            changed = true;
          }
          ImGui::SameLine();
          if (auto ty = numberField("tangent y", v.y, true, kPairWidth)) {
            tangent = core::Vec2{v.x, *ty};
            changed = true;
          }
          ImGui::PopID();
          fieldScope_.clear();
        }
      }
    } else {
      ImGui::TextDisabled("Closed: no end conditions.");
    }
    if (changed) c.setInterpolation(curve.id, s);
  }
  ImGui::Separator();
  bool comb = curve.comb.on;
  if (ImGui::Checkbox("curvature comb (Ctrl+K)", &comb)) c.toggleComb();
  if (curve.comb.on) {
    int density = curve.comb.density;
    ImGui::SetNextItemWidth(std::max(40.0f, ImGui::GetContentRegionAvail().x * 0.5f));
    if (ImGui::SliderInt("teeth per segment", &density, 1, 64, "%d", ImGuiSliderFlags_AlwaysClamp) &&
        density != curve.comb.density) {
      // One undo entry per release, not per pixel of the slider.
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) c.setCombDensity(density);
    int scale = curve.comb.scale ? 1 : 0;
    if (ImGui::RadioButton("automatic scale", &scale, 0)) c.setCombScale(std::nullopt);
    ImGui::SameLine();
    if (ImGui::RadioButton("locked, shared", &scale, 1)) c.lockCombScale();
    if (curve.comb.scale) {
      if (auto v = numberField("scale (units\u00b2)", *curve.comb.scale)) {
        if (*v > 0.0) {
          c.setCombScale(*v);
        } else {
          post("A comb scale is a positive number", Severity::Error);
        }
      }
    }
  }
  ImGui::PopID();
}

void Editor::drawParameterizationTable() {
  const core::Document& doc = controller_.document();
  const core::OverlaySettings& o = doc.overlays;
  if (!o.parameterizations || !o.curve) return;
  const auto at = core::findCurve(doc, *o.curve);
  if (!at) return;
  const core::Curve& curve = doc.curves[static_cast<std::size_t>(*at)];
  if (curve.kind != core::CurveKind::Interpolate) return;
  ImGui::Separator();
  ImGui::Text("Parameterizations of curve %" PRId64 " (Ctrl+5)", curve.id);
  bool combs = o.parameterizationCombs;
  if (ImGui::Checkbox("combs", &combs)) setOverlay([&](core::OverlaySettings& s) { s.parameterizationCombs = combs; });
  constexpr ImGuiTableFlags kTable =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit;
  // Two columns, so that the knots have the panel's width: whether it is drawn, then its colour and name over
  // its knots.
  if (!ImGui::BeginTable("parameterizations", 2, kTable)) return;
  ImGui::TableSetupColumn("##shown");
  ImGui::TableSetupColumn("knots t\u2080 \u2026 t\u2099", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableHeadersRow();
  const float swatch = ImGui::GetTextLineHeight();
  for (const ParameterizationRow& row : parameterizationRows(curve)) {
    const auto index = static_cast<std::size_t>(row.parameterization);
    ImGui::PushID(static_cast<int>(index));
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    // The curve's own is the curve: always drawn.
    bool shown = row.own || o.parameterizationShown[index];
    ImGui::BeginDisabled(row.own);
    if (ImGui::Checkbox("##shown", &shown))
      setOverlay([&](core::OverlaySettings& s) { s.parameterizationShown[index] = shown; });
    ImGui::EndDisabled();
    if (!row.own && ImGui::IsItemHovered())
      ImGui::SetTooltip("%s %s", shown ? "Hide" : "Show", core::name(row.parameterization));
    ImGui::TableNextColumn();
    const ImVec4 colour(row.colour.r, row.colour.g, row.colour.b, row.colour.a);
    ImGui::ColorButton("##swatch", colour,
                       ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker | ImGuiColorEditFlags_NoDragDrop,
                       ImVec2(swatch, swatch));
    ImGui::SameLine();
    ImGui::TextUnformatted(row.own ? (std::string(core::name(row.parameterization)) + " (the curve)").c_str()
                                   : core::name(row.parameterization));
    if (!row.error.empty()) {
      ImGui::TextDisabled("%s", row.error.c_str());
    } else {
      // As many numbers as fit the column, about 7 characters each.
      const float each = ImGui::CalcTextSize("0.000, ").x;
      const auto fit = static_cast<std::size_t>(std::max(2.0f, ImGui::GetContentRegionAvail().x / each));
      ImGui::TextUnformatted(knotSequenceText(row.knots, fit).c_str());
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", knotSequenceFullText(row.knots).c_str());
    }
    ImGui::PopID();
  }
  ImGui::EndTable();
}

void Editor::drawCurveList() {
  const core::Document& doc = controller_.document();
  if (doc.curves.empty()) ImGui::TextDisabled("No curves");
  for (const core::Curve& curve : doc.curves) {
    ImGui::PushID(static_cast<int>(curve.id));
    // The colour the canvas draws the curve in (render::parseHexColour, as buildScene reads it).
    const render::Rgba rgba = render::parseHexColour(curve.style.color.c_str());
    ImGui::ColorButton("##colour", ImVec4(rgba.r, rgba.g, rgba.b, rgba.a),
                       ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker,
                       ImVec2(ImGui::GetFrameHeight() * 0.6f, ImGui::GetFrameHeight() * 0.6f));
    ImGui::SameLine();
    if (doc.curves.size() <= 3) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
    const bool open = ImGui::TreeNode("curve", "Curve %" PRId64 " \u00b7 %s \u00b7 %zu knots", curve.id,
                                      curve.closed ? "closed" : "open", curve.knots.size());
    if (open) {
      if (curve.kind == core::CurveKind::Interpolate) {
        ImGui::TextDisabled("interpolated, %s", core::name(curve.interpolation.parameterization));
      }
      constexpr ImGuiTableFlags kTable =
          ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp;
      if (ImGui::BeginTable("knots", 4, kTable)) {
        ImGui::TableSetupColumn("id");
        ImGui::TableSetupColumn("mode");
        ImGui::TableSetupColumn("x");
        ImGui::TableSetupColumn("y");
        ImGui::TableHeadersRow();
        ImGuiListClipper clipper;
        clipper.Begin(static_cast<int>(curve.knots.size()));
        while (clipper.Step()) {
          for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
            const core::Knot& k = curve.knots[static_cast<std::size_t>(i)];
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            const std::string id = std::to_string(k.id);
            if (ImGui::Selectable(id.c_str(), controller_.selection().count(k.id) != 0,
                                  ImGuiSelectableFlags_SpanAllColumns))
              controller_.select({k.id});
            ImGui::TableNextColumn();
            modeIcon(k.mode, 0.8f * kKnotGlyphSizePx * metrics_.scale);
            ImGui::SameLine();
            ImGui::TextUnformatted(modeStyle(k.mode).symbol);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(formatNumber(k.p.x).c_str());
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(formatNumber(k.p.y).c_str());
          }
        }
        ImGui::EndTable();
      }
      ImGui::TreePop();
    }
    ImGui::PopID();
  }
}

void Editor::drawContinuity() {
  Controller& c = controller_;
  const core::Document& doc = c.document();
  const std::vector<std::int64_t> targets = c.targetCurves();
  ImGui::TextWrapped(
      "What each joint is (C, G), measured as `continuum check` does (tolerance %g), beside "
      "the mode its knot asks for; red where it falls short.",
      core::kDefaultJointTolerance);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "gap |x\u207a \u2212 x\u207b|, \u2220 the angle between the tangents (degrees),\n"
        "speed |x'\u207a| / |x'\u207b| in global t, \u0394\u03ba = |K\u207a \u2212 K\u207b| "
        "(curvature vectors)");
  const std::set<std::int64_t>& selected = c.selection();
  for (std::int64_t curveId : targets) {
    const auto at = core::findCurve(doc, curveId);
    if (!at) continue;
    const core::Curve& curve = doc.curves[static_cast<std::size_t>(*at)];
    std::vector<std::size_t> joints;
    for (std::size_t j = 0; j < curve.knots.size(); ++j)
      if (core::hasJoint(curve, static_cast<int>(j))) joints.push_back(j);
    ImGui::PushID(static_cast<int>(curveId));
    ImGui::Text("Curve %" PRId64 ": %zu joint%s", curveId, joints.size(), joints.size() == 1 ? "" : "s");
    constexpr ImGuiTableFlags kTable = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                       ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_ScrollY |
                                       ImGuiTableFlags_ScrollX;
    const float rows = static_cast<float>(std::min<std::size_t>(joints.size(), 12) + 2);
    if (!joints.empty() &&
        ImGui::BeginTable("joints", 7, kTable, ImVec2(0.0f, rows * ImGui::GetFrameHeightWithSpacing()))) {
      ImGui::TableSetupScrollFreeze(0, 1);
      for (const char* heading : {"knot", "asks", "is", "gap", "\u2220\u00b0", "speed", "\u0394\u03ba"})
        ImGui::TableSetupColumn(heading);
      ImGui::TableHeadersRow();
      ImGuiListClipper clipper;  // Only the rows in sight are measured: a long curve costs nothing more.
      clipper.Begin(static_cast<int>(joints.size()));
      while (clipper.Step()) {
        for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
          const std::size_t j = joints[static_cast<std::size_t>(row)];
          const core::Knot& k = curve.knots[j];
          const core::JointReport r = core::jointAt(curve, static_cast<int>(j));
          const bool ok = core::meetsMode(k.mode, r);
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          const std::string id = std::to_string(k.id);
          if (ImGui::Selectable(id.c_str(), selected.count(k.id) != 0, ImGuiSelectableFlags_SpanAllColumns))
            c.select({k.id});
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(modeStyle(k.mode).symbol);
          ImGui::TableNextColumn();
          const std::string is = order("C", r.C) + " " + order("G", r.G);
          if (!ok) ImGui::PushStyleColor(ImGuiCol_Text, toImVec4(colours::kError));
          ImGui::TextUnformatted(is.c_str());
          if (!ok) ImGui::PopStyleColor();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(formatNumber(r.positionGap, 3).c_str());
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(
              optionalNumber(r.tangentAngle ? std::optional(*r.tangentAngle * 180.0 / std::numbers::pi) : std::nullopt,
                             3)
                  .c_str());
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(optionalNumber(r.speedRatio).c_str());
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(optionalNumber(r.curvatureJump, 3).c_str());
        }
      }
      ImGui::EndTable();
    }
    ImGui::PopID();
  }
  // The modes that could not hold, with why, while their joints still fall short.
  bool heading = false;
  for (const core::Degradation& d : c.degradations()) {
    const core::Curve* curve = nullptr;
    std::size_t index = 0;
    const core::Knot* k = knotById(doc, d.knot, &curve, &index);
    if (!k || !core::hasJoint(*curve, static_cast<int>(index)) ||
        core::meetsMode(k->mode, core::jointAt(*curve, static_cast<int>(index))))
      continue;
    if (!heading) {
      ImGui::Separator();
      ImGui::TextUnformatted("Modes that could not hold:");
      heading = true;
    }
    const std::string line = "Knot " + std::to_string(d.knot) + ": " + modeStyle(d.asked).symbol + " kept " +
                             modeStyle(d.reached).symbol + " \u2014 " + d.why;
    if (ImGui::Selectable(line.c_str(), selected.count(d.knot) != 0)) c.select({d.knot});
  }
}

}  // namespace continuum::app
