// The editor's UI for one frame, shared by the window and the offscreen paths: the canvas's scene (grid,
// axes, curves, handles, knot glyphs; drawn by render::Renderer, see app/editor_frame.hpp), the top bar
// (menus and toolbar, app/editor_menus.cpp), the side panel (legend, knot and continuity inspectors, curve
// settings; app/editor_panels.cpp), the curvature plot, the status bar (the message line), the dialogs
// (files: app/editor_files.cpp) and the help overlay, which ImGui draws over the canvas. It reads input only through
// ImGui's io (mouse, wheel, typed characters) and the key presses queued with keyPressed(), so it never includes GLFW
// or GL: tests drive it offscreen.
//
// Coordinates: ImGui's screen coordinates (pixels, y down) on the canvas; world units (y up) in the
// document; render::View converts. The canvas takes the mouse only when ImGui does not want it
// (!io.WantCaptureMouse) and keys only when no text field has focus (!io.WantCaptureKeyboard).
#pragma once

#include <array>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/controller.hpp"
#include "app/keys.hpp"
#include "app/options.hpp"
#include "app/scene_cache.hpp"
#include "app/ui_style.hpp"
#include "core/document.hpp"
#include "render/scene.hpp"
#include "render/view.hpp"

struct ImDrawList;

namespace continuum::app {
class FileBrowser;
class RecentFiles;
class ComparedCurves;
class PlotSeries;
struct PlotState;
}  // namespace continuum::app

namespace continuum::app {

struct Message {
  std::string text;
  Severity severity = Severity::Info;
  double time = 0.0;  ///< Editor time in seconds when it was posted.
};

class Editor {
 public:
  /// Zoom factor per wheel notch and per `=` / `-`.
  static constexpr double kWheelZoomStep = 1.2;
  static constexpr double kKeyZoomStep = 1.25;
  /// How long a message stays on the canvas in presentation mode (seconds).
  static constexpr double kPresentationMessageSeconds = 6.0;
  /// Playing at speed 1, the cursor runs over the whole curve in this many seconds.
  static constexpr double kCursorSecondsPerSweep = 8.0;

  Editor(UiMetrics metrics, KeyCodes keys);
  ~Editor();
  Editor(const Editor&) = delete;
  Editor& operator=(const Editor&) = delete;

  /// Writes the document to `path` (atomically, core::saveDocument): then that is its file and it is clean.
  /// A failure leaves everything as it was and says why on the message line. False on failure.
  bool saveTo(const std::string& path);
  /// Replaces the document. `path` is "" for an untitled document; `imported` makes Save behave as Save As.
  void setDocument(core::Document document, std::string path, bool imported);
  /// Shows `rect` exactly, filling the canvas, from the next frame on (when the canvas size is known).
  void requestView(const core::WorldRect& rect);
  /// Fits all curves (their bounds framed by core::withViewMargin) into the canvas; the default view when there are
  /// none.
  void fitAll();
  /// Presentation mode hides the panels only; the canvas stays editable. The view keeps its centre and scale.
  void setPresentation(bool on);
  /// Opens `path` (Ctrl+O's browser, a file dropped on the window, the recent files): asks first when there
  /// are unsaved changes. A file that cannot be opened changes nothing and says why.
  /// `asCopy` (a bundled example): Save asks for a name, as for an import, so the original stays as it is.
  void requestOpen(const std::string& path, bool asCopy = false);
  /// Files dropped on the window (GLFW's drop callback): the first is opened as requestOpen does (asking
  /// first about unsaved changes; a file that cannot be opened changes nothing and says why); the others are
  /// not opened, and the message says how many were left. While a dialog is open nothing is opened (a
  /// warning asks to close it first). None: nothing.
  void dropFiles(const std::vector<std::string>& paths);
  /// Ctrl+N: an empty untitled document (asks first when there are unsaved changes).
  void requestNew();
  /// Writes the canvas as `continuum render DOC --editor-style` draws it at the canvas's size and view
  /// (app/export_png.hpp). False (and a message) on failure.
  bool exportPng(const std::string& path);
  /// The UI scale and theme asked for by the View menu since the last call; the frame loop applies them
  /// (ImGuiSession::setStyle, between frames) and then calls setMetrics.
  struct StyleRequest {
    float scale = 1.0f;
    Theme theme = Theme::Light;
  };
  std::optional<StyleRequest> takeStyleRequest();
  void requestStyle(StyleRequest request) { styleRequest_ = request; }
  /// The side panel's tabs; showPanelTab brings one to the front (the View menu, tests).
  enum class PanelTab { Knot, Curve, Continuity, View };
  void showPanelTab(PanelTab tab) { pendingTab_ = tab; }
  void setMetrics(UiMetrics metrics, Theme theme);
  Theme theme() const { return theme_; }
  /// The recent files the File menu offers (none: not kept).
  void setRecentFiles(RecentFiles* recent) { recent_ = recent; }
  /// Adds `path` to the recent files (when they are kept).
  void rememberFile(const std::string& path);
  bool plotShown() const { return showPlot_; }
  /// The panel under the canvas: the curvature plot (Ctrl+Shift+K) or the stacked plots the overlays ask for.
  bool plotPanelShown() const { return plotCount() > 0; }
  /// How many plots the panel stacks: those the overlays ask for, else the curvature plot when shown.
  int plotCount() const {
    const core::OverlayPlots& p = controller_.document().overlays.plots;
    const int stacked = int(p.speed) + int(p.curvature) + int(p.arcLength);
    return stacked > 0 ? stacked : showPlot_ ? 1 : 0;
  }
  /// Where the last frame drew each inspector field (screen coordinates), by name: "x", "y", "in r" (length),
  /// "out θ°" (angle), "t", "Δ before", "Δ after", "start tangent x", ...; the parameter cursor's slider
  /// "cursor t" and the plots "plot 0", "plot 1", "plot 2" (what a script or a test clicks).
  const std::map<std::string, render::ScreenRect>& inspectorFields() const { return fieldRects_; }
  void setPlotShown(bool on) { showPlot_ = on; }
  /// Shows `text` on the message line.
  void post(std::string text, Severity severity);
  /// The pointer's position as the platform reported it for the next frame (ImGui floors io.MousePos to whole
  /// pixels; the canvas uses this instead so that a dragged point lands exactly under the pointer).
  void setPointer(core::Vec2 screen) { pointer_ = screen; }
  /// Queues a key press for the next frame.
  void keyPressed(const KeyPress& press) { pendingKeys_.push_back(press); }

  /// Builds the UI of one frame and the canvas's scene. Call between ImGui::NewFrame() and ImGui::Render();
  /// io.DisplaySize and io.DeltaTime must be set.
  void buildFrame();

  const core::Document& document() const { return controller_.document(); }
  /// The editing controller (selection, tools, history) that owns the document.
  Controller& controller() { return controller_; }
  const Controller& controller() const { return controller_; }
  /// Every status line posted since the last call (what each gesture did), oldest first; `continuum replay`
  /// prints them.
  std::vector<StatusLine> takeStatusLog();
  const std::string& path() const { return path_; }
  bool imported() const { return imported_; }
  const render::View& view() const { return view_; }
  /// The canvas of the last frame built (app::buildScene in editor style, glyphs at the UI scale, kept up to
  /// date by a SceneCache), to be drawn through view() before ImGui's pass.
  const render::Scene& scene() const { return sceneCache_.scene(); }
  /// The layout of the last frame built.
  const Layout& layout() const { return layout_; }
  /// The toolbar's rows of buttons in the last frame (computeLayout's toolbarRows).
  int toolbarRows() const { return toolbarRows_; }
  const UiMetrics& metrics() const { return metrics_; }
  const KeyCodes& keys() const { return keys_; }
  bool presentation() const { return presentation_; }
  bool quitRequested() const { return quit_; }
  /// Ctrl+Q or the window's close button: quits at once when the document has no unsaved changes, else asks
  /// (save, quit without saving, or cancel).
  void requestQuit();
  /// The unsaved-changes question is open.
  bool askingToQuit() const { return pending_.has_value(); }
  const Message& message() const { return message_; }
  /// "Continuum — <file name>" for the window title, with "*" after the name when there are unsaved changes.
  std::string title() const;
  /// A drag is in progress (the window loop keeps rendering frames).
  bool interacting() const { return panning_ || controller_.dragging(); }

 private:
  /// Fit all or a requested view (the canvas's size known), else keeps the view's centre and scale on the
  /// current canvas.
  void applyPendingView();
  void handleCanvasInput();
  void drawEditingOverlay();
  void drawModeMenu();
  /// Ctrl+S: saves to the document's file, or asks for a name (untitled, or imported: an import is never
  /// saved over the file it came from).
  void save();
  void requestSaveAs();
  void drawNameDialog();
  /// Why `path` must not be written (a document by Save as, else a PNG by Export), if it must not: the file
  /// an import came from, or an existing file of another kind.
  std::optional<std::string> refusedTarget(const std::string& path, bool document) const;
  void requestOpenDialog();
  void drawUnsavedQuestion();
  struct PendingAction;
  /// Quits, starts the new document or opens the file the unsaved-changes question asked about.
  void proceed(const PendingAction& action);
  /// Save as's dialog or browser saving to `path`: then the action waiting for it (afterSaveAs_) goes on.
  bool saveAsTo(const std::string& path);
  /// Forgets afterSaveAs_ once no Save as is open any more (it closed without saving).
  void dropSaveAsWhenClosed();
  void openNow(const std::string& path, bool asCopy);
  void newNow();
  void requestExport();
  void drawFileBrowser();
  void drawTopBar();
  void drawMenus();
  void drawToolbar();
  void drawPlot();
  void drawPlotMarker(ImDrawList& list) const;
  void drawInfluenceTint(ImDrawList& list) const;
  // The parameter cursor and the overlays (app/editor_overlays.cpp).
  bool cursorOverlayOn() const;
  /// Changes the document's overlays; gives the cursor a curve when it has none.
  void setOverlay(const std::function<void(core::OverlaySettings&)>& change);
  /// Ctrl+1 ... Ctrl+7: particle, de Casteljau, hodograph, joint construction (at the selected knot),
  /// parameterizations side by side, influence tint, speed and curvature plots.
  void toggleOverlay(int which);
  /// Moves the cursor by `fraction` of the curve's parameter range ([ and ] step 1/200, { and } 1/20).
  void stepCursor(double fraction);
  void advanceCursor(double seconds);
  void drawCursorBar();
  const core::Curve* plottedCurve() const;
  void drawCaption(ImDrawList& list) const;
  void drawKnotInspector();
  void drawCurveSettings();
  /// The parameterizations overlay's table (Curve tab, while Ctrl+5 is on for an interpolate curve).
  void drawParameterizationTable();
  void drawContinuity();
  void drawCurveList();
  void fitSelection();
  /// The lecture's figures (app/editor_menus.cpp): which one is open, open one (as a copy), step on or back.
  std::optional<int> lectureFigure() const;
  void openLectureFigure(int index);
  void stepLectureFigure(int step);
  void toggleHelp() { showHelp_ = !showHelp_; }
  void togglePlot();
  void keepSight();
  void zoomBy(double factor);
  void takeControllerStatus();
  void handleKeys();
  void keepViewStorable();
  core::Vec2 zoomAnchor() const;
  void drawCanvasOverlay();
  void drawPresentationMessage(ImDrawList& list) const;
  void drawSidePanel();
  /// An inspector number field showing `value` (none: "mixed"); returns the number typed, once, when the
  /// field is left after an edit.
  /// `widthFraction` of the panel's width wide.
  std::optional<double> numberField(const char* label, std::optional<double> value, bool enabled = true,
                                    float widthFraction = 0.5f);
  void drawStatusBar();
  void drawHelp();

  UiMetrics metrics_;
  KeyCodes keys_;
  Controller controller_;
  std::vector<StatusLine> statusLog_;
  bool pointerCaptured_ = false;
  core::Vec2 pointer_{0.0};  ///< The controller got a press and waits for its release.
  std::string path_;
  bool imported_ = false;

  render::View view_;
  SceneCache sceneCache_;  ///< The canvas's scene, following the controller's changes.
  std::optional<core::WorldRect> pendingView_;
  bool pendingFitAll_ = false;
  Layout layout_;
  bool presentation_ = false;
  bool showHelp_ = false;
  /// The file-name dialog of Save as or Export PNG, and its field's text.
  enum class NameDialog { None, SaveAs, Export } nameDialog_ = NameDialog::None;
  bool nameDialogOpened_ = false;
  int nameDialogSerial_ = 0;  ///< Counts the dialog's openings (its field's ImGui id).
  std::string nameField_;
  std::string replaceAsked_;  ///< The existing file the dialog asked about replacing (asked again: replaced).
  std::string importedFrom_;  ///< The file an imported document came from (never saved over).
  bool quit_ = false;
  /// What waits for the unsaved-changes question: quitting, a new document, or opening a file.
  struct PendingAction {
    enum class Kind { Quit, New, Open } kind = Kind::Quit;
    std::string path;
    bool asCopy = false;
  };
  std::optional<PendingAction> pending_;
  /// The action of a question answered "Save as…" (a document without a file): done once Save as saves.
  std::optional<PendingAction> afterSaveAs_;
  bool pendingOpened_ = false;
  std::unique_ptr<FileBrowser> browser_;
  enum class BrowserPurpose { Open, SaveAs, Export } browserPurpose_ = BrowserPurpose::Open;
  RecentFiles* recent_ = nullptr;
  Theme theme_ = Theme::Light;
  std::optional<StyleRequest> styleRequest_;
  bool showPlot_ = false;
  int toolbarRows_ = 1;
  /// The last view asked for (requestView) and the View it gave.
  std::optional<std::pair<core::WorldRect, render::View>>
      shownRequest_;        ///< The toolbar's rows in the last frame (it wraps when the window is narrow).
  bool playing_ = false;    ///< The cursor moves on by itself (Ctrl+P).
  double playSpeed_ = 1.0;  ///< Sweeps of the curve's parameter range per kCursorSecondsPerSweep.
  std::optional<PanelTab> pendingTab_;
  // The curvature plot: its samples (kept up to date incrementally), its widget state, the curve a click on it
  // chose, the point it pins, and where its cursor is on the canvas this frame.
  std::unique_ptr<PlotSeries> plotSeries_;
  std::unique_ptr<PlotState> plotState_;
  std::unique_ptr<std::array<PlotState, 3>> stackedStates_;  ///< Speed(t), κ(t), κ(s).
  std::unique_ptr<ComparedCurves> compared_;                 ///< The other curves the plots draw.
  std::optional<std::int64_t> plotCurve_;
  std::optional<std::pair<std::int64_t, core::SplineParam>> plotPinned_;
  std::optional<core::Vec2> plotMarker_;
  /// The inspector field being edited (its ImGui id) and the text typed so far, committed when it is left.
  std::optional<std::pair<unsigned, std::string>> editing_;
  std::map<std::string, render::ScreenRect> fieldRects_;
  std::string fieldScope_;  ///< Prefixed to the names of fieldRects_ ("in ", "out ", "start ").
  double time_ = 0.0;
  Message message_;
  std::vector<KeyPress> pendingKeys_;

  bool panning_ = false;
  int panButton_ = 0;
  std::optional<core::Vec2> cursorWorld_;
};

/// Opens `path` ("-" reads `standardInput`) into the editor: a document, or a spline imported as one. A file
/// that cannot be read or opened leaves an empty document and an error on the message line and returns
/// false; the editor never exits over a broken file.
bool openDocument(Editor& editor, const std::string& path, std::istream& standardInput);

/// Applies the command line: opens DOC (a failure is also reported on `err`), then the view (--view, else
/// the document's stored view) and presentation mode.
void startEditor(Editor& editor, const EditorOptions& options, std::istream& standardInput, std::ostream& err);

}  // namespace continuum::app
