// The editor's top bar: the menus (every item with its shortcut, each the same action as the key) and the
// toolbar (tools, the five modes with the selection's current one shown, break and join, close, comb and
// plot, undo and redo with the history's labels).
#include <cinttypes>
#include <filesystem>

#include <imgui.h>

#include "app/curvature_plot.hpp"
#include "app/editor.hpp"
#include "app/editor_widgets.hpp"
#include "app/recent_files.hpp"
#include "app/scene_builder.hpp"
#include "core/edit.hpp"

namespace continuum::app {

using namespace widgets;

namespace {

struct ModeKey {
  core::KnotMode mode;
  const char* shortcut;
};
constexpr ModeKey kModeKeys[] = {{core::KnotMode::C0, "Shift+C"},
                                 {core::KnotMode::G1, "Shift+S"},
                                 {core::KnotMode::C1, "Shift+Y"},
                                 {core::KnotMode::G2, "Shift+G"},
                                 {core::KnotMode::C2, "Shift+A"}};

constexpr core::Parameterization kParameterizations[] = {
    core::Parameterization::Uniform, core::Parameterization::Chordal, core::Parameterization::Centripetal,
    core::Parameterization::Foley, core::Parameterization::Affine};
constexpr core::EndCondition kEndConditions[] = {core::EndCondition::Natural, core::EndCondition::Bessel,
                                                 core::EndCondition::Clamped, core::EndCondition::NotAKnot,
                                                 core::EndCondition::Quadratic};
constexpr int kCombDensities[] = {4, 8, 16, 32, 64};

// The mode the selected knots share, if they share one.
std::optional<core::KnotMode> sharedMode(const core::Document& doc, const std::set<std::int64_t>& selection) {
  std::optional<core::KnotMode> shared;
  for (std::int64_t id : selection) {
    const auto at = core::findKnot(doc, id);
    if (!at) continue;
    const core::KnotMode m = doc.curves[at->curve].knots[at->knot].mode;
    if (shared && *shared != m) return std::nullopt;
    shared = m;
  }
  return shared;
}

// The folder of the bundled examples: beside the executable's build or install tree (../assets/examples,
// ../share/continuum/examples), else the source tree's.
std::filesystem::path examplesFolder() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    for (const char* relative : {"../assets/examples", "../share/continuum/examples", "assets/examples"}) {
      const std::filesystem::path candidate = self.parent_path() / relative;
      if (std::filesystem::is_directory(candidate, error)) return candidate;
    }
  }
#ifdef CONTINUUM_SOURCE_EXAMPLES_DIR
  return CONTINUUM_SOURCE_EXAMPLES_DIR;
#else
  return {};
#endif
}

// The lecture's figures, in the order the lecture shows them (Lecture menu, Ctrl+PageDown / Ctrl+PageUp).
struct Figure {
  const char* file;
  const char* title;
};
constexpr Figure kLectureFigures[] = {
    {"lecture-continuity.continuum.json", "Parametric and geometric continuity"},
    {"joint-modes.continuum.json", "The joint rules: one joint in each mode"},
    {"c1-unequal.continuum.json", "C\u00b9 with unequal intervals"},
    {"g2-not-c1.continuum.json", "G\u00b2 without C\u00b9"},
    {"circle-bessel-vs-natural.continuum.json", "The circle: Bessel and natural ends"},
    {"parameterizations.continuum.json", "Five parameterizations of one data set"},
    {"closed-n3.continuum.json", "A closed curve through three knots"},
};

std::vector<std::filesystem::path> examples() {
  std::vector<std::filesystem::path> out;
  std::error_code error;
  const std::filesystem::path folder = examplesFolder();
  if (folder.empty()) return out;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 15 && name.ends_with(".continuum.json")) out.push_back(entry.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::optional<int> Editor::lectureFigure() const {
  const std::string& shown = imported_ && !importedFrom_.empty() ? importedFrom_ : path_;
  for (int i = 0; i < static_cast<int>(std::size(kLectureFigures)); ++i)
    if (std::filesystem::path(shown).filename() == kLectureFigures[i].file) return i;
  return std::nullopt;
}

void Editor::openLectureFigure(int index) {
  const std::filesystem::path folder = examplesFolder();
  const int n = static_cast<int>(std::size(kLectureFigures));
  if (folder.empty() || index < 0 || index >= n) {
    post("The lecture's figures were not found (assets/examples)", Severity::Error);
    return;
  }
  requestOpen((folder / kLectureFigures[index].file).string(), true);
}

void Editor::stepLectureFigure(int step) {
  const int n = static_cast<int>(std::size(kLectureFigures));
  const std::optional<int> current = lectureFigure();
  openLectureFigure(current ? std::clamp(*current + step, 0, n - 1) : 0);
}

void Editor::drawTopBar() {
  const render::ScreenRect& r = layout_.topBar;
  if (r.height <= 0.0) return;
  ImGui::SetNextWindowPos(ImVec2(static_cast<float>(r.x), static_cast<float>(r.y)), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(r.width), static_cast<float>(r.height)), ImGuiCond_Always);
  constexpr ImGuiWindowFlags kFlags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize |
                                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse |
                                      ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar |
                                      ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_NoBringToFrontOnFocus;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6.0f * metrics_.scale, 4.0f * metrics_.scale));
  if (ImGui::Begin("##top bar", nullptr, kFlags)) {
    if (ImGui::BeginMenuBar()) {
      drawMenus();
      ImGui::EndMenuBar();
    }
    drawToolbar();
  }
  ImGui::End();
  ImGui::PopStyleVar();
}

void Editor::drawMenus() {
  Controller& c = controller_;
  const core::Document& doc = c.document();
  const bool hasSelection = !c.selection().empty();

  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("New", "Ctrl+N")) requestNew();
    if (ImGui::MenuItem("Open\u2026", "Ctrl+O")) requestOpenDialog();
    if (ImGui::BeginMenu("Open recent", recent_ != nullptr)) {
      const std::vector<std::string> paths = recent_ ? recent_->existingPaths() : std::vector<std::string>{};
      if (paths.empty()) ImGui::TextDisabled("No recent files");
      for (const std::string& path : paths)
        if (ImGui::MenuItem(path.c_str())) requestOpen(path);
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Open example")) {
      const std::vector<std::filesystem::path> found = examples();
      if (found.empty()) ImGui::TextDisabled("The examples folder was not found");
      for (const std::filesystem::path& path : found)
        if (ImGui::MenuItem(path.filename().string().c_str())) requestOpen(path.string(), true);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Save", "Ctrl+S")) save();
    if (ImGui::MenuItem("Save as\u2026", "Ctrl+Shift+S")) requestSaveAs();
    if (ImGui::MenuItem("Export PNG\u2026", "Ctrl+Shift+E")) requestExport();
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) requestQuit();
    ImGui::EndMenu();
  }

  if (ImGui::BeginMenu("Edit")) {
    const std::string undo = c.history().undoLabel(), redo = c.history().redoLabel();
    if (ImGui::MenuItem(undo.empty() ? "Undo" : ("Undo " + undo).c_str(), "Ctrl+Z", false, !undo.empty())) c.undo();
    if (ImGui::MenuItem(redo.empty() ? "Redo" : ("Redo " + redo).c_str(), "Ctrl+Shift+Z", false, !redo.empty()))
      c.redo();
    if (ImGui::BeginMenu("History", c.history().size() > 0)) {
      const std::vector<std::string> labels = c.history().labels();
      const std::size_t done = c.history().position();
      // Newest first: the undone entries (what redo brings back) above the line, the done ones below.
      for (std::size_t i = labels.size(); i-- > 0 && labels.size() - i <= 30;) {
        if (i + 1 == done && done < labels.size()) ImGui::Separator();
        const std::string label = i < done ? labels[i] : labels[i] + " (undone)";
        ImGui::MenuItem(label.c_str(), nullptr, false, false);
      }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Select all", "Ctrl+A")) c.selectAll();
    if (ImGui::MenuItem("Deselect", "Escape", false, hasSelection)) c.select({});
    if (ImGui::MenuItem("Delete knots", "Delete", false, hasSelection)) c.deleteSelection();
    ImGui::EndMenu();
  }

  if (ImGui::BeginMenu("Knot")) {
    const std::optional<core::KnotMode> shared = sharedMode(doc, c.selection());
    for (const ModeKey& m : kModeKeys) {
      modeIcon(m.mode, 0.8f * kKnotGlyphSizePx * metrics_.scale);
      ImGui::SameLine();
      if (ImGui::MenuItem(modeStyle(m.mode).label, m.shortcut, shared == m.mode, hasSelection)) c.setMode(m.mode);
    }
    if (ImGui::MenuItem("Mode menu", "V", false, hasSelection)) c.keyPressed(view_, "V", {});
    ImGui::Separator();
    if (ImGui::MenuItem("Break at knot", "Shift+B", false, hasSelection)) c.breakSelection();
    if (ImGui::MenuItem("Join end knots", "Shift+J", false, c.selection().size() == 2)) c.joinSelection();
    ImGui::Separator();
    if (ImGui::MenuItem("Next knot", "Tab")) c.keyPressed(view_, "Tab", {});
    if (ImGui::MenuItem("Previous knot", "Shift+Tab")) c.keyPressed(view_, "Tab", {true, false, false, false});
    ImGui::EndMenu();
  }

  if (ImGui::BeginMenu("Curve")) {
    const std::vector<std::int64_t> targets = c.targetCurves();
    const core::Curve* first = nullptr;
    if (!targets.empty())
      if (const auto at = core::findCurve(doc, targets.front())) first = &doc.curves[static_cast<std::size_t>(*at)];
    ImGui::TextDisabled(targets.size() == doc.curves.size() ? "All curves" : "The selection's curves");
    if (ImGui::MenuItem("Closed", "Alt+C", first && first->closed, hasSelection)) c.toggleClosed();
    if (ImGui::BeginMenu("Kind", first != nullptr)) {
      for (core::CurveKind kind : {core::CurveKind::Handles, core::CurveKind::Interpolate}) {
        const char* label = kind == core::CurveKind::Handles ? "Handles (edit knots and handles)"
                                                             : "Interpolate (C\u00b2 through the knots)";
        if (ImGui::MenuItem(label, nullptr, first && first->kind == kind)) c.setCurvesKind(targets, kind);
      }
      ImGui::EndMenu();
    }
    const bool interpolated = first && first->kind == core::CurveKind::Interpolate;
    if (ImGui::BeginMenu("Parameterization", interpolated)) {
      for (core::Parameterization p : kParameterizations) {
        if (ImGui::MenuItem(core::name(p), nullptr, first->interpolation.parameterization == p))
          c.setParameterization(p);
      }
      ImGui::EndMenu();
    }
    for (int end = 0; end < 2; ++end) {
      if (ImGui::BeginMenu(end == 0 ? "Start condition" : "End condition", interpolated && !first->closed)) {
        for (core::EndCondition e : kEndConditions) {
          // A clamped end without a tangent gets the curve's own there, until the inspector sets another.
          if (ImGui::MenuItem(core::name(e), nullptr, first->interpolation.end[end] == e)) c.setEndCondition(end, e);
        }
        ImGui::EndMenu();
      }
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Curvature comb", "Ctrl+K", first && first->comb.on, first != nullptr)) c.toggleComb();
    if (ImGui::BeginMenu("Comb scale", first != nullptr)) {
      if (ImGui::MenuItem("Automatic (held while dragging)", nullptr, first && !first->comb.scale))
        c.setCombScale(std::nullopt);
      if (ImGui::MenuItem("Locked, shared by all curves", nullptr, first && first->comb.scale.has_value()))
        c.lockCombScale();
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Comb density", first != nullptr)) {
      for (int d : kCombDensities) {
        const std::string label = std::to_string(d) + " teeth per segment";
        if (ImGui::MenuItem(label.c_str(), nullptr, first && first->comb.density == d)) c.setCombDensity(d);
      }
      ImGui::EndMenu();
    }
    ImGui::EndMenu();
  }

  if (ImGui::BeginMenu("Tools")) {
    if (ImGui::MenuItem("Select", "S", c.tool() == Tool::Select)) c.setTool(Tool::Select);
    if (ImGui::MenuItem("Pen", "P", c.tool() == Tool::Pen)) c.setTool(Tool::Pen);
    ImGui::EndMenu();
  }

  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Curvature plot", "Ctrl+Shift+K", showPlot_)) togglePlot();
    if (ImGui::MenuItem("Plot against arc length", nullptr, plotState_->axis == PlotAxis::ArcLength))
      plotState_->axis = plotState_->axis == PlotAxis::ArcLength ? PlotAxis::T : PlotAxis::ArcLength;
    if (ImGui::MenuItem("Grid", "#", c.gridOn())) c.typed(U'#');
    if (ImGui::MenuItem("Snap to grid", "%", c.snapping())) c.typed(U'%');
    ImGui::Separator();
    if (ImGui::MenuItem("Zoom in", "=")) zoomBy(kKeyZoomStep);
    if (ImGui::MenuItem("Zoom out", "-")) zoomBy(1.0 / kKeyZoomStep);
    if (ImGui::MenuItem("Zoom 100 % (1 unit = 100 px)", "Shift+0"))
      view_.setScaleAt(layout_.canvas.centre(), render::View::kPixelsPerUnitAt100);
    if (ImGui::MenuItem("Fit all", "Shift+1, Home")) fitAll();
    if (ImGui::MenuItem("Fit selection", "Shift+2")) fitSelection();
    ImGui::Separator();
    if (ImGui::MenuItem("Presentation (panels hidden)", "F5", presentation_)) setPresentation(!presentation_);
    if (ImGui::BeginMenu("Panel")) {
      for (const auto& [tab, label] : {std::pair{PanelTab::Knot, "Knot inspector"},
                                       {PanelTab::Curve, "Curve"},
                                       {PanelTab::Continuity, "Continuity inspector"},
                                       {PanelTab::View, "View"}})
        if (ImGui::MenuItem(label)) {
          showPanelTab(tab);
          if (presentation_) setPresentation(false);
        }
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("UI scale")) {
      for (float s : kUiScales) {
        char label[16];
        std::snprintf(label, sizeof label, "%g\u00d7", s);
        if (ImGui::MenuItem(label, nullptr, metrics_.scale == s)) styleRequest_ = StyleRequest{s, theme_};
      }
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Theme")) {
      if (ImGui::MenuItem("Light", nullptr, theme_ == Theme::Light))
        styleRequest_ = StyleRequest{metrics_.scale, Theme::Light};
      if (ImGui::MenuItem("High contrast", nullptr, theme_ == Theme::HighContrast))
        styleRequest_ = StyleRequest{metrics_.scale, Theme::HighContrast};
      ImGui::EndMenu();
    }
    ImGui::EndMenu();
  }

  if (ImGui::BeginMenu("Lecture")) {
    const std::optional<int> current = lectureFigure();
    for (int i = 0; i < static_cast<int>(std::size(kLectureFigures)); ++i) {
      const std::string label = std::to_string(i + 1) + ". " + kLectureFigures[i].title;
      if (ImGui::MenuItem(label.c_str(), nullptr, current == i)) openLectureFigure(i);
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Next figure", "Ctrl+PageDown")) stepLectureFigure(1);
    if (ImGui::MenuItem("Previous figure", "Ctrl+PageUp")) stepLectureFigure(-1);
    ImGui::EndMenu();
  }

  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Keys", "?", showHelp_)) toggleHelp();
    ImGui::EndMenu();
  }
  takeControllerStatus();
}

void Editor::drawToolbar() {
  Controller& c = controller_;
  const float s = metrics_.scale;
  const std::optional<core::KnotMode> shared = sharedMode(c.document(), c.selection());
  const bool hasSelection = !c.selection().empty();
  const ImVec4 on = ImGui::GetStyle().Colors[ImGuiCol_ButtonActive];

  // The buttons flow in rows: one that would pass the bar's right edge starts the next row, and the top bar
  // is given as many rows as the last frame needed (a high UI scale in a narrow window wraps).
  int rows = 1;
  bool first = true;
  float gap = 0.0f;  // The space before the next button: a group's start gets more.
  auto place = [&](const char* label) {
    const float width = ImGui::CalcTextSize(label, nullptr, true).x + 2.0f * ImGui::GetStyle().FramePadding.x;
    if (!first) {
      ImGui::SameLine(0.0f, gap > 0.0f ? gap : -1.0f);
      if (ImGui::GetCursorPosX() + width > ImGui::GetWindowContentRegionMax().x) {
        ImGui::NewLine();
        ++rows;
      }
    }
    first = false;
    gap = 0.0f;
  };
  const float groupGap = 14.0f * s;
  // A toggle: highlighted while on; its tooltip names the action and the key.
  auto button = [&](const char* label, const char* tip, bool active, bool enabled = true) {
    place(label);
    if (!enabled) ImGui::BeginDisabled();
    if (active) ImGui::PushStyleColor(ImGuiCol_Button, on);
    const bool pressed = ImGui::Button(label);
    if (active) ImGui::PopStyleColor();
    if (!enabled) ImGui::EndDisabled();
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("%s", tip);
    return pressed;
  };
  if (button("Select", "Select tool (S)", c.tool() == Tool::Select)) c.setTool(Tool::Select);
  if (button("Pen", "Pen: append knots (P)", c.tool() == Tool::Pen)) c.setTool(Tool::Pen);
  gap = groupGap;
  for (const ModeKey& m : kModeKeys) {
    ImGui::PushID(static_cast<int>(m.mode));
    const float h = ImGui::GetFrameHeight();
    const std::string tip = std::string(modeStyle(m.mode).label) + " (" + m.shortcut + ")";
    const std::string label = std::string("    ") + modeStyle(m.mode).symbol;
    const bool pressed = button(label.c_str(), tip.c_str(), shared == m.mode, hasSelection);
    const ImVec2 at = ImGui::GetItemRectMin();
    drawModeIcon(*ImGui::GetWindowDrawList(), ImVec2(at.x + 0.55f * h, at.y + 0.5f * h), m.mode,
                 0.8f * kKnotGlyphSizePx * s);
    if (pressed) c.setMode(m.mode);
    ImGui::PopID();
  }
  gap = groupGap;
  if (button("Break", "Break the curve at the knot (Shift+B)", false, hasSelection)) c.breakSelection();
  if (button("Join", "Join two end knots (Shift+J)", false, c.selection().size() == 2)) c.joinSelection();
  if (button("Close", "Close or open the curve (Alt+C)", false, hasSelection)) c.toggleClosed();
  gap = groupGap;
  bool combOn = false;
  for (const core::Curve& curve : c.document().curves) combOn = combOn || curve.comb.on;
  if (button("Comb", "Curvature comb (Ctrl+K)", combOn)) c.toggleComb();
  if (button("Plot", "Curvature plot (Ctrl+Shift+K)", showPlot_)) togglePlot();
  gap = groupGap;
  const std::string undo = c.history().undoLabel(), redo = c.history().redoLabel();
  if (button("Undo", undo.empty() ? "Nothing to undo (Ctrl+Z)" : ("Undo " + undo + " (Ctrl+Z)").c_str(), false,
             !undo.empty()))
    c.undo();
  if (button("Redo", redo.empty() ? "Nothing to redo (Ctrl+Shift+Z)" : ("Redo " + redo + " (Ctrl+Shift+Z)").c_str(),
             false, !redo.empty()))
    c.redo();
  rows = std::min(rows, 4);
  if (rows != toolbarRows_) {
    // The canvas moves by the rows' height: a view asked for (--view, a document's own) and not moved since is
    // shown exactly again; any other keeps what was in sight.
    if (shownRequest_ && shownRequest_->second.centre() == view_.centre() &&
        shownRequest_->second.scale() == view_.scale()) {
      requestView(shownRequest_->first);
    } else {
      keepSight();
    }
    toolbarRows_ = rows;
  }
  takeControllerStatus();
}

}  // namespace continuum::app
