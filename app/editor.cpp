#include "app/editor.hpp"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <set>

#include <imgui.h>

#include "app/compared_curves.hpp"
#include "app/curvature_plot.hpp"
#include "app/editor_widgets.hpp"
#include "app/file_browser.hpp"
#include "app/overlay_panels.hpp"
#include "app/scene_builder.hpp"
#include "core/bezier.hpp"
#include "core/io/document_io.hpp"
#include "core/io/file.hpp"
#include "core/spline.hpp"
#include "core/tolerances.hpp"

namespace continuum::app {

using namespace widgets;

Editor::Editor(UiMetrics metrics, KeyCodes keys)
    : metrics_(metrics),
      keys_(keys),
      controller_(metrics.scale),
      browser_(std::make_unique<FileBrowser>()),
      plotSeries_(std::make_unique<PlotSeries>()),
      plotState_(std::make_unique<PlotState>()),
      stackedStates_(std::make_unique<std::array<PlotState, 3>>()),
      compared_(std::make_unique<ComparedCurves>()) {
  (*stackedStates_)[0].quantity = PlotQuantity::Speed;
  (*stackedStates_)[2].axis = PlotAxis::ArcLength;
  message_ = {"Ready. Press ? for the keys.", Severity::Info, 0.0};
  pendingView_ = controller_.document().view;
}

Editor::~Editor() = default;

std::optional<Editor::StyleRequest> Editor::takeStyleRequest() {
  std::optional<StyleRequest> out;
  out.swap(styleRequest_);
  return out;
}

void Editor::setMetrics(UiMetrics metrics, Theme theme) {
  metrics_ = metrics;
  theme_ = theme;
  controller_.setUiScale(metrics.scale);
}

void Editor::setDocument(core::Document document, std::string path, bool imported) {
  controller_.setDocument(std::move(document));
  pointerCaptured_ = false;
  importedFrom_ = imported ? path : std::string();
  path_ = std::move(path);
  imported_ = imported;
}

void Editor::requestView(const core::WorldRect& rect) {
  pendingView_ = rect;
  pendingFitAll_ = false;
}

void Editor::fitAll() {
  pendingFitAll_ = true;
  pendingView_.reset();
}

void Editor::setPresentation(bool on) {
  if (on != presentation_) post(on ? "Presentation mode (F5 shows the panels)" : "Panels shown", Severity::Info);
  presentation_ = on;
}

void Editor::post(std::string text, Severity severity) {
  statusLog_.push_back({text, severity});
  message_ = {std::move(text), severity, time_};
}

std::vector<StatusLine> Editor::takeStatusLog() {
  std::vector<StatusLine> out;
  out.swap(statusLog_);
  return out;
}

void Editor::takeControllerStatus() {
  for (StatusLine& line : controller_.takeStatus()) post(std::move(line.text), line.severity);
}

std::string Editor::title() const {
  return std::string("Continuum \u2014 ") + (path_.empty() ? std::string("untitled") : fileName(path_)) +
         (controller_.dirty() ? "*" : "") + (imported_ ? " (imported)" : "");
}

void Editor::buildFrame() {
  ImGuiIO& io = ImGui::GetIO();
  time_ += io.DeltaTime;
  layout_ = computeLayout(io.DisplaySize.x, io.DisplaySize.y, presentation_, metrics_, plotCount(), toolbarRows_);
  applyPendingView();

  handleCanvasInput();
  handleKeys();
  advanceCursor(io.DeltaTime);
  keepViewStorable();
  // The layout may have changed by a key (F5); draw with the current one.
  layout_ = computeLayout(io.DisplaySize.x, io.DisplaySize.y, presentation_, metrics_, plotCount(), toolbarRows_);
  applyPendingView();  // Fit all and fit selection asked for by a key of this frame show in it.

  takeControllerStatus();
  controller_.setDocumentView(toWorldRect(view_.visibleWorld()));

  drawEditingOverlay();
  drawModeMenu();
  if (!presentation_) {
    drawTopBar();
    drawSidePanel();
    if (plotPanelShown()) drawPlot();
    drawStatusBar();
  }
  drawCanvasOverlay();
  if (showHelp_) drawHelp();
  drawNameDialog();
  drawFileBrowser();
  drawUnsavedQuestion();
  dropSaveAsWhenClosed();
  takeControllerStatus();

  // The canvas's scene last, so that what the panels, menus and dialogs did this frame shows in it.
  SceneOptions sceneOptions;
  sceneOptions.editorStyle = true;
  sceneOptions.grid = controller_.gridOn();
  sceneOptions.editorGrid = controller_.gridOn();
  sceneOptions.uiScale = metrics_.scale;
  sceneOptions.selected = controller_.selection();
  sceneOptions.hovered = controller_.hoveredKnot();
  // Built for the view it is drawn through: off-canvas and sub-pixel detail cost no memory.
  const float ratio = io.DisplayFramebufferScale.x;
  sceneOptions.view = SceneView{view_, ratio > 0.0f ? ratio : 1.0};
  sceneCache_.update(controller_.document(), sceneOptions, controller_.takeSceneChanges());
}

void Editor::applyPendingView() {
  if (pendingFitAll_) {
    core::Box<2> bounds;
    for (const core::Curve& curve : controller_.document().curves) {
      if (curve.knots.size() < 2) {
        for (const core::Knot& k : curve.knots) bounds.add(k.p);
        continue;
      }
      for (const core::Bezier2& segment : core::toSpline(curve).segments) bounds.add(core::bounds(segment));
    }
    view_ =
        render::View::fitting(bounds.empty() ? toBox(core::WorldRect{}) : core::withViewMargin(bounds), layout_.canvas);
    pendingFitAll_ = false;
  } else if (pendingView_) {
    const core::Box<2> asked = toBox(*pendingView_);
    view_ = render::View::fitting(asked, layout_.canvas);
    if (!render::View::canFit(asked, layout_.canvas))
      post("The view asked for is beyond the zoom range; showing the nearest zoom instead", Severity::Warning);
    shownRequest_ = std::make_pair(*pendingView_, view_);
    pendingView_.reset();
  } else {
    view_.setCanvas(layout_.canvas);
  }
}

void Editor::handleCanvasInput() {
  ImGuiIO& io = ImGui::GetIO();
  // ImGui's floored position when the platform's is not a valid position (ImGui keeps -FLT_MAX for none).
  const core::Vec2 mouse = ImGui::IsMousePosValid() && std::isfinite(pointer_.x) && std::abs(pointer_.x) < 1e7
                               ? pointer_
                               : core::Vec2{io.MousePos.x, io.MousePos.y};
  const bool overCanvas = ImGui::IsMousePosValid() && !io.WantCaptureMouse && layout_.canvas.contains(mouse);
  const bool spaceHeld = !io.WantCaptureKeyboard && ImGui::IsKeyDown(keys_.space);

  if (!panning_ && overCanvas) {
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) {
      panning_ = true;
      panButton_ = ImGuiMouseButton_Middle;
    } else if (spaceHeld && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
      panning_ = true;
      panButton_ = ImGuiMouseButton_Left;
    }
  }
  if (panning_) {
    if (!ImGui::IsMouseDown(panButton_)) {
      panning_ = false;
    } else if (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f) {
      view_.panBy({io.MouseDelta.x, io.MouseDelta.y});
    }
  }
  // Editing: a left press on the canvas (not a Space pan) goes to the controller, and so does every move and
  // the release that follow, wherever the pointer goes.
  const KeyMods mods{io.KeyShift, io.KeyCtrl, io.KeyAlt, io.KeySuper};
  const bool freeHandle = !io.WantCaptureKeyboard && ImGui::IsKeyDown(keys_.grave);
  if (!panning_ && !pointerCaptured_ && overCanvas && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    pointerCaptured_ = true;
    controller_.pointerDown(view_, mouse, Button::Left, mods, time_);
  } else if (pointerCaptured_ && ImGui::IsMousePosValid() && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    controller_.pointerMove(view_, mouse, mods, freeHandle);
  } else if (!pointerCaptured_ && !panning_ && overCanvas && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
    controller_.pointerMove(view_, mouse, mods, freeHandle);  // Hover.
  } else if (!pointerCaptured_ && !overCanvas) {
    controller_.pointerLeft();  // No hover ring left behind on a knot the pointer has left for a panel.
  }
  if (!panning_ && !pointerCaptured_ && overCanvas && ImGui::IsMouseClicked(ImGuiMouseButton_Right))
    controller_.pointerDown(view_, mouse, Button::Right, mods, time_);
  if (pointerCaptured_ && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
    pointerCaptured_ = false;
    controller_.pointerUp(view_, mouse, Button::Left, mods);
  }

  // Wheel and Ctrl+wheel both zoom: a curve editor has no page to scroll.
  if (overCanvas && io.MouseWheel != 0.0f) view_.zoomAt(mouse, std::pow(kWheelZoomStep, io.MouseWheel));

  if (panning_) {
    ImGui::SetMouseCursor(ImGuiMouseCursor_ResizeAll);
  } else if (overCanvas && spaceHeld) {
    ImGui::SetMouseCursor(ImGuiMouseCursor_Hand);
  }
  cursorWorld_ = overCanvas ? std::optional<core::Vec2>(view_.toWorld(mouse)) : std::nullopt;
}

void Editor::keepSight() {
  // The canvas grows or shrinks by the plot panel's height: what was in sight stays in sight (fitted into the
  // new canvas), so that nothing slips under the plot while the lecturer talks.
  if (!pendingFitAll_ && !pendingView_ && view_.canvas().width > 0.0 && view_.canvas().height > 0.0)
    pendingView_ = toWorldRect(view_.visibleWorld());
}

void Editor::togglePlot() {
  if (!controller_.document().overlays.plots.speed && !controller_.document().overlays.plots.curvature &&
      !controller_.document().overlays.plots.arcLength)
    keepSight();
  showPlot_ = !showPlot_;
  post(showPlot_ ? "Curvature plot shown" : "Curvature plot hidden", Severity::Info);
}

void Editor::zoomBy(double factor) {
  view_.zoomAt(zoomAnchor(), factor);
}

void Editor::fitSelection() {
  // The selected knots with their handles, framed as Fit all frames the curves; all of them when nothing is
  // selected.
  core::Box<2> bounds;
  const core::Document& doc = controller_.document();
  for (std::int64_t id : controller_.selection()) {
    const auto at = core::findKnot(doc, id);
    if (!at) continue;
    const core::Knot& k = doc.curves[at->curve].knots[at->knot];
    bounds.add(k.p);
    bounds.add(k.in);
    bounds.add(k.out);
  }
  if (bounds.empty()) {
    fitAll();
    return;
  }
  view_ = render::View::fitting(core::withViewMargin(bounds), layout_.canvas);
}

void Editor::keepViewStorable() {
  // A document stores its view with every coordinate within ±kMaxInputMagnitude: zooming out and panning stop
  // where the canvas would show more, so that Save always works.
  const render::ScreenRect& c = view_.canvas();
  if (!(c.width > 0.0 && c.height > 0.0)) return;
  constexpr double kLimit = core::kMaxInputMagnitude;
  const double scale = std::max(view_.scale(), std::max(c.width, c.height) / (2.0 * kLimit));
  const double halfW = 0.5 * c.width / scale, halfH = 0.5 * c.height / scale;
  const core::Vec2 centre{std::clamp(view_.centre().x, -kLimit + halfW, kLimit - halfW),
                          std::clamp(view_.centre().y, -kLimit + halfH, kLimit - halfH)};
  if (scale != view_.scale() || centre != view_.centre()) view_ = render::View(c, centre, scale);
}

core::Vec2 Editor::zoomAnchor() const {
  const ImGuiIO& io = ImGui::GetIO();
  const core::Vec2 mouse{io.MousePos.x, io.MousePos.y};
  if (ImGui::IsMousePosValid() && layout_.canvas.contains(mouse)) return mouse;
  return layout_.canvas.centre();
}

void Editor::handleKeys() {
  ImGuiIO& io = ImGui::GetIO();
  std::vector<KeyPress> presses;
  presses.swap(pendingKeys_);
  bool digitShortcut = false;
  for (const KeyPress& press : presses) {
    const KeyMods& m = press.mods;
    // Quitting works even while a text field has focus.
    if (press.key == keys_.q && m.ctrl && !m.alt && !press.repeat) requestQuit();
    if (io.WantCaptureKeyboard) continue;
    // Held keys repeat only where repeating makes sense: the arrows nudge again, Tab steps on.
    const std::string_view keyName = keys_.name(press.key);
    if (press.repeat && keyName != "Left" && keyName != "Right" && keyName != "Up" && keyName != "Down" &&
        keyName != "Tab")
      continue;
    const bool noCommand = !m.ctrl && !m.alt && !m.super;
    if (press.key == keys_.f5 && noCommand) {
      setPresentation(!presentation_);
    } else if (noCommand && (press.key == keys_.home || (m.shift && press.key == keys_.digit1))) {
      fitAll();
      digitShortcut = digitShortcut || press.key == keys_.digit1;
    } else if (noCommand && m.shift && press.key == keys_.digit0) {
      view_.setScaleAt(zoomAnchor(), render::View::kPixelsPerUnitAt100);
      digitShortcut = true;
    } else if (noCommand && m.shift && keyName == "2") {
      fitSelection();
      digitShortcut = true;
    } else if (m.ctrl && !m.alt && !m.super && keyName == "S") {
      m.shift ? requestSaveAs() : save();
    } else if (m.ctrl && !m.alt && !m.super && !m.shift && keyName == "N") {
      requestNew();
    } else if (m.ctrl && !m.alt && !m.super && !m.shift && keyName == "O") {
      requestOpenDialog();
    } else if (m.ctrl && !m.alt && !m.super && m.shift && keyName == "E") {
      requestExport();
    } else if (m.ctrl && !m.alt && !m.super && !m.shift && keyName.size() == 1 && keyName[0] >= '1' &&
               keyName[0] <= '7') {
      toggleOverlay(keyName[0] - '0');
    } else if (m.ctrl && !m.alt && !m.super && !m.shift && keyName == "P") {
      if (!playing_ && !cursorOverlayOn()) toggleOverlay(1);
      playing_ = !playing_;
      post(playing_ ? "Playing the particle (Ctrl+P pauses)" : "Paused", Severity::Info);
    } else if (m.ctrl && !m.alt && !m.super && !m.shift && (keyName == "PageDown" || keyName == "PageUp")) {
      stepLectureFigure(keyName == "PageDown" ? 1 : -1);
    } else if (m.ctrl && !m.alt && !m.super && m.shift && keyName == "K") {
      togglePlot();
    } else if (press.key == keys_.escape && noCommand && showHelp_) {
      showHelp_ = false;
    } else if (!keyName.empty() && press.key != keys_.space) {  // Space is the pan modifier, never a tool key.
      controller_.keyPressed(view_, keyName, m);
    }
  }
  if (io.WantCaptureKeyboard || io.WantTextInput) return;
  // Typed characters, not key codes: '=' and '-' sit on different keys in different layouts. On layouts
  // where Shift+0 or Shift+1 types one of them, the digit shortcut wins.
  if (digitShortcut || io.KeyCtrl || io.KeyAlt || io.KeySuper) return;
  for (const ImWchar c : io.InputQueueCharacters) {
    if (c == '=' || c == '+') {
      view_.zoomAt(zoomAnchor(), kKeyZoomStep);
    } else if (c == '-') {
      view_.zoomAt(zoomAnchor(), 1.0 / kKeyZoomStep);
    } else if (c == '?') {
      showHelp_ = !showHelp_;
    } else if (c == '[' || c == ']' || c == '{' || c == '}') {
      // The parameter cursor: a step of 1/200 of the curve's range, ten with Shift's braces.
      stepCursor((c == '[' || c == '{' ? -1.0 : 1.0) * (c == '{' || c == '}' ? 0.05 : 0.005));
    } else {
      controller_.typed(c);
    }
  }
}

void Editor::drawEditingOverlay() {
  // What the controller is in the middle of, over the canvas and under every panel: the selection box and
  // the pen's pending knot and handle.
  ImDrawList& list = *ImGui::GetBackgroundDrawList();
  const render::ScreenRect& c = layout_.canvas;
  list.PushClipRect(ImVec2(static_cast<float>(c.x), static_cast<float>(c.y)),
                    ImVec2(static_cast<float>(c.x + c.width), static_cast<float>(c.y + c.height)), true);
  const ImU32 ink = IM_COL32(30, 60, 160, 255);
  if (const auto box = controller_.box()) {
    const ImVec2 a(static_cast<float>(box->first.x), static_cast<float>(box->first.y));
    const ImVec2 b(static_cast<float>(box->second.x), static_cast<float>(box->second.y));
    list.AddRectFilled(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)), ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)),
                       IM_COL32(30, 60, 160, 40));
    list.AddRect(ImVec2(std::min(a.x, b.x), std::min(a.y, b.y)), ImVec2(std::max(a.x, b.x), std::max(a.y, b.y)), ink);
  }
  auto screen = [&](core::Vec2 w) {
    const core::Vec2 s = view_.toScreen(w);
    return ImVec2(static_cast<float>(s.x), static_cast<float>(s.y));
  };
  const float r = 4.0f * metrics_.scale;
  if (const auto first = controller_.penPending()) {
    list.AddRectFilled(ImVec2(screen(*first).x - r, screen(*first).y - r),
                       ImVec2(screen(*first).x + r, screen(*first).y + r), ink);
  }
  if (const auto handle = controller_.penHandle()) {
    const core::Vec2 mirror = 2.0 * handle->first - handle->second;
    list.AddLine(screen(mirror), screen(handle->second), ink, 1.5f * metrics_.scale);
    list.AddCircleFilled(screen(handle->second), r, ink);
    list.AddCircleFilled(screen(mirror), r, ink);
  }
  list.PopClipRect();
}

void Editor::drawModeMenu() {
  if (controller_.takeModeMenuRequest()) ImGui::OpenPopup("##mode menu");
  if (!ImGui::BeginPopup("##mode menu")) return;
  ImGui::TextDisabled("Mode of %zu knot%s", controller_.selection().size(),
                      controller_.selection().size() == 1 ? "" : "s");
  constexpr std::pair<core::KnotMode, const char*> kModes[] = {{core::KnotMode::C0, "Shift+C"},
                                                               {core::KnotMode::G1, "Shift+S"},
                                                               {core::KnotMode::C1, "Shift+Y"},
                                                               {core::KnotMode::G2, "Shift+G"},
                                                               {core::KnotMode::C2, "Shift+A"}};
  for (const auto& [mode, shortcut] : kModes) {
    modeIcon(mode, 0.8f * kKnotGlyphSizePx * metrics_.scale);
    ImGui::SameLine();
    if (ImGui::MenuItem(modeStyle(mode).label, shortcut)) {
      controller_.setMode(mode);
      takeControllerStatus();
    }
  }
  ImGui::EndPopup();
}

void Editor::drawCanvasOverlay() {
  // The canvas itself (grid, curves, handles, glyphs) is the scene, drawn by render::Renderer before ImGui's
  // pass; ImGui adds only text over it, behind every window: the document's caption, and in presentation
  // mode the last warning or error.
  ImDrawList& list = *ImGui::GetBackgroundDrawList();
  const render::ScreenRect& c = layout_.canvas;
  list.PushClipRect(ImVec2(static_cast<float>(c.x), static_cast<float>(c.y)),
                    ImVec2(static_cast<float>(c.x + c.width), static_cast<float>(c.y + c.height)), false);
  drawInfluenceTint(list);
  drawCaption(list);
  drawPlotMarker(list);
  drawOverlayPanels(list, overlayPanels(controller_.document(), &view_), c, metrics_.scale);
  if (presentation_) drawPresentationMessage(list);
  list.PopClipRect();
}

void Editor::drawCaption(ImDrawList& list) const {
  // One line at the canvas's top left, cut to the canvas's width; hovering it shows the whole caption.
  const std::string& caption = controller_.document().caption;
  if (caption.empty()) return;
  const render::ScreenRect& c = layout_.canvas;
  const float pad = 6.0f * metrics_.scale;
  const std::string line = fitText(caption, std::max(0.0f, static_cast<float>(c.width) - 6 * pad));
  const ImVec2 size = ImGui::CalcTextSize(line.c_str());
  const ImVec2 at(static_cast<float>(c.x) + 2 * pad, static_cast<float>(c.y) + 2 * pad);
  list.AddRectFilled(ImVec2(at.x - pad, at.y - pad), ImVec2(at.x + size.x + pad, at.y + size.y + pad),
                     toImU32(colours::kCanvas, 0.8f));
  list.AddText(at, toImU32(colours::kText), line.c_str());
  const ImGuiIO& io = ImGui::GetIO();
  if (line != caption && !io.WantCaptureMouse && io.MousePos.x >= at.x - pad && io.MousePos.x <= at.x + size.x + pad &&
      io.MousePos.y >= at.y - pad && io.MousePos.y <= at.y + size.y + pad)
    ImGui::SetTooltip("%s", caption.c_str());
}

void Editor::drawPresentationMessage(ImDrawList& list) const {
  if (message_.severity == Severity::Info || time_ - message_.time > kPresentationMessageSeconds) return;
  const render::ScreenRect& c = layout_.canvas;
  const float pad = 8.0f * metrics_.scale;
  const float wrap = std::max(100.0f, static_cast<float>(c.width) - 6 * pad);
  const ImVec2 size = ImGui::CalcTextSize(message_.text.c_str(), nullptr, false, wrap);
  const ImVec2 at(static_cast<float>(c.x) + 2 * pad, static_cast<float>(c.y + c.height) - size.y - 3 * pad);
  list.AddRectFilled(ImVec2(at.x - pad, at.y - pad), ImVec2(at.x + size.x + pad, at.y + size.y + pad),
                     toImU32(colours::kPanel));
  list.AddText(ImGui::GetFont(), ImGui::GetFontSize(), at,
               toImU32(message_.severity == Severity::Error ? colours::kError : colours::kWarning),
               message_.text.c_str(), nullptr, wrap);
}

void Editor::drawStatusBar() {
  const render::ScreenRect& s = layout_.statusBar;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(s.x), static_cast<float>(s.y)), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(s.width), static_cast<float>(s.height)), ImGuiCond_Always);
  constexpr ImGuiWindowFlags kFlags =
      ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoBringToFrontOnFocus;
  const float padY = std::max(0.0f, 0.5f * (static_cast<float>(s.height) - ImGui::GetTextLineHeight()));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10.0f * metrics_.scale, padY));
  if (ImGui::Begin("##status bar", nullptr, kFlags)) {
    // Right: zoom, cursor position and hints, as much as fits; left: the message, cut to the rest.
    const float gap = 24.0f * metrics_.scale;
    const float width = ImGui::GetContentRegionAvail().x;
    std::string right = "zoom " + formatNumber(100.0 * view_.zoom()) + " %";
    if (cursorWorld_) right += "   x " + formatNumber(cursorWorld_->x) + "  y " + formatNumber(cursorWorld_->y);
    if (const std::string hinted = right + "   F5 presentation   ? keys";
        ImGui::CalcTextSize(hinted.c_str()).x < 0.5f * width) {
      right = hinted;
    }
    const float rightWidth = ImGui::CalcTextSize(right.c_str()).x;
    const render::Rgb colour = message_.severity == Severity::Error     ? colours::kError
                               : message_.severity == Severity::Warning ? colours::kWarning
                                                                        : colours::kText;
    const float startX = ImGui::GetCursorPosX();
    ImGui::PushStyleColor(ImGuiCol_Text, toImVec4(colour));
    ImGui::TextUnformatted(fitText(message_.text, std::max(0.0f, width - rightWidth - gap)).c_str());
    ImGui::PopStyleColor();
    ImGui::SameLine(startX + std::max(0.0f, width - rightWidth));
    ImGui::TextDisabled("%s", right.c_str());
    if (ImGui::IsWindowHovered() && ImGui::CalcTextSize(message_.text.c_str()).x > width - rightWidth - gap) {
      ImGui::SetTooltip("%s", message_.text.c_str());
    }
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void Editor::drawHelp() {
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  constexpr ImGuiWindowFlags kFlags =
      ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("Keys (? or Esc closes)", &showHelp_, kFlags)) {
    static const char* const kBindings[][2] = {
        {"Select / toggle / box select", "click / Shift+click / drag on empty canvas"},
        {"Select all / cancel (drag, box, path, selection)", "Ctrl+A / Escape"},
        {"Next / previous knot", "Tab / Shift+Tab"},
        {"Move knots and handles", "drag (Shift: 15\u00b0 steps)"},
        {"Free a handle (knot becomes C\u2070)", "Alt+drag or ` held + drag"},
        {"Insert a knot on the curve", "double-click on the curve"},
        {"Pen / select tool", "P / S"},
        {"Pen: C\u2070 knot / C\u00b9 knot", "click / click-drag; Enter ends, click the first knot closes"},
        {"Append to the selected end knot", "Ctrl+click on empty canvas"},
        {"Delete knots", "Delete, Backspace"},
        {"Mode C\u2070 / G\u00b9 / C\u00b9 / G\u00b2 / C\u00b2", "Shift+C / Shift+S / Shift+Y / Shift+G / Shift+A"},
        {"Mode menu", "V, right-click on a knot"},
        {"Break / join", "Shift+B / Shift+J"},
        {"Close or open the curve", "Alt+C"},
        {"Nudge (grid step, 10 steps, 1 pixel)", "arrows, Shift+arrows, Alt+arrows"},
        {"Curvature comb / curvature plot", "Ctrl+K / Ctrl+Shift+K"},
        {"Grid / snapping", "# / %"},
        {"Undo / redo", "Ctrl+Z / Ctrl+Shift+Z, Ctrl+Y"},
        {"New / open / save / save as", "Ctrl+N / Ctrl+O / Ctrl+S / Ctrl+Shift+S"},
        {"Export PNG (the canvas as `render --editor-style`)", "Ctrl+Shift+E"},
        {"Open a file", "drop it on the window; File > Open recent"},
        {"Zoom at the cursor", "wheel, Ctrl+wheel, = / -"},
        {"Pan", "middle-drag, Space+left-drag"},
        {"Fit all / fit selection", "Home, Shift+1 / Shift+2"},
        {"Zoom 100 % (1 unit = 100 px)", "Shift+0"},
        {"Presentation mode (hides panels)", "F5"},
        {"Next / previous figure of the lecture", "Ctrl+PageDown / Ctrl+PageUp"},
        {"Particle with x\u2032, x\u2033 and the osculating circle", "Ctrl+1"},
        {"De Casteljau / hodograph at the cursor", "Ctrl+2 / Ctrl+3"},
        {"Joint construction at the selected knot", "Ctrl+4"},
        {"Parameterizations side by side / influence tint", "Ctrl+5 / Ctrl+6"},
        {"Speed and curvature plots (stacked)", "Ctrl+7"},
        {"Play / pause the particle", "Ctrl+P"},
        {"Step the cursor (ten steps)", "[ and ] ({ and })"},
        {"UI scale, theme (lecture hall)", "View menu; --ui-scale, --theme"},
        {"This help", "?"},
        {"Quit", "Ctrl+Q"},
    };
    if (ImGui::BeginTable("bindings", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      for (const auto& binding : kBindings) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(binding[0]);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(binding[1]);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace continuum::app
