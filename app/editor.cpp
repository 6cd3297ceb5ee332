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

#include "app/scene_builder.hpp"
#include "core/bezier.hpp"
#include "core/io/document_io.hpp"
#include "core/io/file.hpp"
#include "core/spline.hpp"
#include "core/tolerances.hpp"

namespace continuum::app {

namespace {

ImU32 toImU32(render::Rgb c, float alpha = 1.0f) {
  return IM_COL32(c[0], c[1], c[2], static_cast<int>(std::lround(alpha * 255.0f)));
}

ImU32 toImU32(render::Rgba c) {
  return ImGui::ColorConvertFloat4ToU32(ImVec4(c.r, c.g, c.b, c.a));
}

ImVec4 toImVec4(render::Rgb c) {
  return ImVec4(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f);
}

core::WorldRect toWorldRect(const core::Box<2>& b) {
  return {b.lo.x, b.lo.y, b.hi.x, b.hi.y};
}

core::Box<2> toBox(const core::WorldRect& r) {
  core::Box<2> box;
  box.add(core::Vec2{r.x0, r.y0});
  box.add(core::Vec2{r.x1, r.y1});
  return box;
}

std::string fileName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string formatNumber(double v, int digits = 4) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

// `text` cut at a UTF-8 character boundary and ended with an ellipsis so that it is at most `width` wide.
std::string fitText(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  std::size_t keep = text.size();
  while (keep > 0) {
    --keep;
    while (keep > 0 && (static_cast<unsigned char>(text[keep]) & 0xC0) == 0x80) --keep;
    const std::string cut = text.substr(0, keep) + "\u2026";
    if (ImGui::CalcTextSize(cut.c_str()).x <= width) return cut;
  }
  return {};
}

// A knot glyph as a small panel icon (legend, knot table), centred at `c` (screen pixels), `size` pixels
// across as render::Glyph::sizePx: the shapes of assets/shaders/glyph.frag.glsl in the colours of
// app::modeStyle, drawn with ImGui primitives. The canvas's glyphs are the renderer's; only these are ImGui's.
void drawModeIcon(ImDrawList& list, ImVec2 c, core::KnotMode mode, float size) {
  const ModeStyle style = modeStyle(mode);
  const ImU32 fill = toImU32(style.fill);
  const ImU32 outline = toImU32(kKnotGlyphOutline);
  const float r = 0.5f * size;
  switch (style.shape) {
    case render::GlyphShape::Square: {
      const float h = 0.82f * r;
      list.AddRectFilled(ImVec2(c.x - h, c.y - h), ImVec2(c.x + h, c.y + h), fill);
      list.AddRect(ImVec2(c.x - h, c.y - h), ImVec2(c.x + h, c.y + h), outline);
      break;
    }
    case render::GlyphShape::Diamond: {
      const float d = 1.2f * r;
      const ImVec2 a(c.x, c.y - d), b(c.x + d, c.y), e(c.x, c.y + d), f(c.x - d, c.y);
      list.AddQuadFilled(a, b, e, f, fill);
      list.AddQuad(a, b, e, f, outline);
      break;
    }
    case render::GlyphShape::Triangle: {  // Circumradius 1.3 r about the centroid, one vertex up.
      const float d = 1.3f * r;
      const ImVec2 a(c.x, c.y - d), b(c.x + 0.866f * d, c.y + 0.5f * d), e(c.x - 0.866f * d, c.y + 0.5f * d);
      list.AddTriangleFilled(a, b, e, fill);
      list.AddTriangle(a, b, e, outline);
      break;
    }
    case render::GlyphShape::Ring:
      list.AddCircleFilled(c, r, fill, 24);
      list.AddCircleFilled(c, 0.45f * r, IM_COL32_WHITE, 16);
      list.AddCircle(c, 0.45f * r, outline, 16);
      list.AddCircle(c, r, outline, 24);
      break;
    case render::GlyphShape::Circle:
    case render::GlyphShape::HandleDot:
      list.AddCircleFilled(c, r, fill, 24);
      list.AddCircle(c, r, outline, 24);
      break;
  }
}

// The icon of `mode` as an item one text line square, so it sits in line with the text after it.
void modeIcon(core::KnotMode mode, float size) {
  const float h = ImGui::GetTextLineHeight();
  const ImVec2 at = ImGui::GetCursorScreenPos();
  drawModeIcon(*ImGui::GetWindowDrawList(), ImVec2(at.x + 0.5f * h, at.y + 0.5f * h), mode, size);
  ImGui::Dummy(ImVec2(h, h));
}

}  // namespace

Editor::Editor(UiMetrics metrics, KeyCodes keys) : metrics_(metrics), keys_(keys), controller_(metrics.scale) {
  message_ = {"Ready. Press ? for the keys.", Severity::Info, 0.0};
  pendingView_ = controller_.document().view;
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
  layout_ = computeLayout(io.DisplaySize.x, io.DisplaySize.y, presentation_, metrics_);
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
    pendingView_.reset();
  } else {
    view_.setCanvas(layout_.canvas);
  }

  handleCanvasInput();
  handleKeys();
  keepViewStorable();
  // The layout may have changed by a key (F5); draw with the current one.
  layout_ = computeLayout(io.DisplaySize.x, io.DisplaySize.y, presentation_, metrics_);
  if (!pendingFitAll_) view_.setCanvas(layout_.canvas);

  takeControllerStatus();
  controller_.setDocumentView(toWorldRect(view_.visibleWorld()));

  SceneOptions sceneOptions;
  sceneOptions.editorStyle = true;
  sceneOptions.grid = controller_.gridOn();
  sceneOptions.editorGrid = controller_.gridOn();
  sceneOptions.glyphScale = metrics_.scale;
  sceneOptions.selected = controller_.selection();
  sceneOptions.hovered = controller_.hoveredKnot();
  // Built for the view it is drawn through: off-canvas and sub-pixel detail cost no memory.
  const float ratio = io.DisplayFramebufferScale.x;
  sceneOptions.view = SceneView{view_, ratio > 0.0f ? ratio : 1.0};
  sceneCache_.update(controller_.document(), sceneOptions, controller_.takeSceneChanges());
  drawEditingOverlay();
  drawModeMenu();
  drawCanvasOverlay();
  if (!presentation_) {
    drawSidePanel();
    drawStatusBar();
  }
  if (showHelp_) drawHelp();
  drawSaveAs();
  drawQuitQuestion();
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
    } else if (m.ctrl && !m.alt && !m.super && keyName == "S") {
      m.shift ? requestSaveAs() : save();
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

bool Editor::saveTo(const std::string& path) {
  std::error_code sameFileError;
  if (imported_ && !importedFrom_.empty() &&
      (path == importedFrom_ || std::filesystem::equivalent(path, importedFrom_, sameFileError))) {
    post("That is the file this document was imported from: choose another name", Severity::Error);
    return false;
  }
  if (auto saved = core::saveDocument(controller_.document(), path); !saved) {
    post(saved.error().message, Severity::Error);
    return false;
  }
  path_ = path;
  imported_ = false;
  controller_.markSaved();
  post("Saved " + fileName(path), Severity::Info);
  return true;
}

void Editor::save() {
  if (path_.empty() || imported_) {
    requestSaveAs();
    return;
  }
  saveTo(path_);
}

void Editor::requestSaveAs() {
  saveAsRequested_ = true;
  // An import is offered beside its input, as a document: "points.json" -> "points.continuum.json".
  std::string suggestion = path_.empty() ? std::string("untitled.continuum.json") : path_;
  if (imported_ && !path_.empty()) {
    const auto dot = suggestion.find_last_of('.');
    const auto slash = suggestion.find_last_of('/');
    if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) suggestion.erase(dot);
    suggestion += ".continuum.json";
  }
  saveAsPath_ = suggestion;
}

void Editor::drawSaveAs() {
  constexpr const char* kTitle = "Save as";
  if (saveAsRequested_) {
    ImGui::OpenPopup(kTitle);
    saveAsRequested_ = false;
  }
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings))
    return;
  ImGui::TextUnformatted("File name (a .continuum.json document):");
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  char buffer[4096];
  const std::size_t n = std::min(saveAsPath_.size(), sizeof buffer - 1);
  saveAsPath_.copy(buffer, n);
  buffer[n] = '\0';
  ImGui::SetNextItemWidth(480.0f * metrics_.scale);
  const bool entered = ImGui::InputText("##path", buffer, sizeof buffer, ImGuiInputTextFlags_EnterReturnsTrue);
  saveAsPath_ = buffer;
  const bool clicked = ImGui::Button("Save");
  ImGui::SameLine();
  const bool cancelled = ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  if ((entered || clicked) && !saveAsPath_.empty()) {
    if (saveTo(saveAsPath_)) ImGui::CloseCurrentPopup();
  } else if (cancelled) {
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void Editor::requestQuit() {
  if (controller_.dirty()) {
    askQuit_ = true;
  } else {
    quit_ = true;
  }
}

void Editor::drawQuitQuestion() {
  constexpr const char* kTitle = "Unsaved changes";
  if (askQuit_ && !askQuitOpened_) {
    ImGui::OpenPopup(kTitle);
    askQuitOpened_ = true;
  }
  ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Appearing,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    askQuit_ = askQuitOpened_ = false;
    return;
  }
  ImGui::Text("%s has changes that are not saved.", path_.empty() ? "The document" : fileName(path_).c_str());
  const bool hasFile = !path_.empty() && !imported_;
  bool close = false;
  if (ImGui::Button(hasFile ? "Save and quit" : "Save as\u2026")) {
    close = true;
    if (hasFile) {
      if (saveTo(path_)) quit_ = true;
    } else {
      requestSaveAs();
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Quit without saving")) close = quit_ = true;
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) close = true;
  if (close) {
    askQuit_ = askQuitOpened_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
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
  // pass; ImGui adds only text over it, behind every window.
  if (!presentation_) return;
  ImDrawList& list = *ImGui::GetBackgroundDrawList();
  const render::ScreenRect& c = layout_.canvas;
  list.PushClipRect(ImVec2(static_cast<float>(c.x), static_cast<float>(c.y)),
                    ImVec2(static_cast<float>(c.x + c.width), static_cast<float>(c.y + c.height)), false);
  drawPresentationMessage(list);
  list.PopClipRect();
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

void Editor::drawSidePanel() {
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
    drawSelection();
    ImGui::Separator();

    if (ImGui::CollapsingHeader("Knot modes", ImGuiTreeNodeFlags_DefaultOpen)) {
      // The canvas's palette (app::modeStyle): the same shape and colour per mode, at the canvas's size.
      const float icon = kKnotGlyphSizePx * metrics_.scale;
      const float h = ImGui::GetTextLineHeight();
      constexpr core::KnotMode kModes[] = {core::KnotMode::C0, core::KnotMode::G1, core::KnotMode::C1,
                                           core::KnotMode::G2, core::KnotMode::C2};
      float widest = 0.0f;
      for (core::KnotMode mode : kModes) widest = std::max(widest, ImGui::CalcTextSize(modeStyle(mode).label).x);
      const ImGuiStyle& style = ImGui::GetStyle();
      const float entry = h + style.ItemSpacing.x + widest + 2.0f * style.ItemSpacing.x;
      const float column = ImGui::GetCursorPosX() + entry;
      const bool twoColumns = 2.0f * entry <= ImGui::GetContentRegionAvail().x;
      int i = 0;
      for (core::KnotMode mode : kModes) {
        if (twoColumns && i++ % 2 == 1) ImGui::SameLine(column);
        modeIcon(mode, icon);
        ImGui::SameLine();
        ImGui::TextUnformatted(modeStyle(mode).label);
      }
    }
    if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
      const core::Box<2> visible = view_.visibleWorld();
      ImGui::Text("Zoom %s %%  (1 unit = %s px)", formatNumber(100.0 * view_.zoom()).c_str(),
                  formatNumber(view_.scale()).c_str());
      ImGui::Text("x %s \u2026 %s", formatNumber(visible.lo.x).c_str(), formatNumber(visible.hi.x).c_str());
      ImGui::Text("y %s \u2026 %s", formatNumber(visible.lo.y).c_str(), formatNumber(visible.hi.y).c_str());
    }

    if (ImGui::CollapsingHeader("Curves", ImGuiTreeNodeFlags_DefaultOpen)) {
      if (controller_.document().curves.empty()) ImGui::TextDisabled("No curves");
      for (const core::Curve& curve : controller_.document().curves) {
        ImGui::PushID(static_cast<int>(curve.id));
        // The colour the canvas draws the curve in (render::parseHexColour, as buildScene reads it).
        const render::Rgba rgba = render::parseHexColour(curve.style.color.c_str());
        ImGui::ColorButton("##colour", ImVec4(rgba.r, rgba.g, rgba.b, rgba.a),
                           ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoPicker,
                           ImVec2(ImGui::GetFrameHeight() * 0.6f, ImGui::GetFrameHeight() * 0.6f));
        ImGui::SameLine();
        if (controller_.document().curves.size() <= 3) ImGui::SetNextItemOpen(true, ImGuiCond_Once);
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
                ImGui::Text("%" PRId64, k.id);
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
  }
  ImGui::End();
}

void Editor::drawSelection() {
  const std::set<std::int64_t>& selected = controller_.selection();
  if (selected.empty()) {
    ImGui::TextDisabled("Nothing selected");
    return;
  }
  const core::Document& doc = controller_.document();
  if (selected.size() == 1) {
    const auto at = core::findKnot(doc, *selected.begin());
    if (!at) return;
    const core::Curve& curve = doc.curves[at->curve];
    const core::Knot& k = curve.knots[at->knot];
    modeIcon(k.mode, kKnotGlyphSizePx * metrics_.scale);
    ImGui::SameLine();
    ImGui::Text("Knot %" PRId64 " of curve %" PRId64 ": %s", k.id, curve.id, modeStyle(k.mode).label);
    ImGui::Text("x %s  y %s  t %s", formatNumber(k.p.x, 6).c_str(), formatNumber(k.p.y, 6).c_str(),
                formatNumber(k.t, 6).c_str());
    return;
  }
  // Several knots: how many, and the mode they share if any.
  std::optional<core::KnotMode> shared;
  bool mixed = false;
  for (std::int64_t id : selected) {
    const auto at = core::findKnot(doc, id);
    if (!at) continue;
    const core::KnotMode m = doc.curves[at->curve].knots[at->knot].mode;
    if (shared && *shared != m) mixed = true;
    shared = m;
  }
  ImGui::Text("%zu knots selected, %s", selected.size(), mixed || !shared ? "mixed modes" : modeStyle(*shared).label);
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
        {"Curvature comb", "Ctrl+K"},
        {"Grid / snapping", "# / %"},
        {"Undo / redo", "Ctrl+Z / Ctrl+Shift+Z, Ctrl+Y"},
        {"Save / save as", "Ctrl+S / Ctrl+Shift+S"},
        {"Zoom at the cursor", "wheel, Ctrl+wheel, = / -"},
        {"Pan", "middle-drag, Space+left-drag"},
        {"Fit all", "Home, Shift+1"},
        {"Zoom 100 % (1 unit = 100 px)", "Shift+0"},
        {"Presentation mode (hides panels)", "F5"},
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

bool openDocument(Editor& editor, const std::string& path, std::istream& standardInput) {
  const core::Result<std::string> text =
      path == "-" ? core::readStream(standardInput, "standard input") : core::readFile(path);
  const std::string shown = path == "-" ? std::string("standard input") : path;
  if (!text) {
    editor.setDocument(core::Document{}, "", false);
    editor.post("Could not open " + shown + ": " + text.error().message + " \u2014 started with an empty document",
                Severity::Error);
    return false;
  }
  core::Result<core::OpenedInput> opened = core::openInput(*text);
  if (!opened) {
    editor.setDocument(core::Document{}, "", false);
    editor.post("Could not open " + shown + ": " + opened.error().message + " \u2014 started with an empty document",
                Severity::Error);
    return false;
  }
  // Standard input has no file to save back to: Save behaves as Save As, as for an import.
  const bool imported = opened->imported || path == "-";
  editor.setDocument(std::move(opened->document), path == "-" ? std::string() : path, imported);
  const std::string name = path == "-" ? shown : fileName(path);
  editor.post(opened->imported ? "Imported " + name + " (Save will ask for a document name)" : "Opened " + name,
              Severity::Info);
  return true;
}

void startEditor(Editor& editor, const EditorOptions& options, std::istream& standardInput, std::ostream& err) {
  if (options.document && !openDocument(editor, *options.document, standardInput)) {
    err << "continuum: " << editor.message().text << "\n";
  }
  editor.requestView(options.view.value_or(editor.document().view));
  editor.setPresentation(options.presentation);
}

}  // namespace continuum::app
