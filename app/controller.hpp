// The editing controller: turns plain input events (pointer down/move/up with a button and modifiers, key
// presses by name, typed characters) into document operations (core/edit.hpp) with undo (core/history.hpp),
// and keeps what the canvas shows of the editing state: the selection, the hovered point, the box being
// dragged, the pen's path. It owns the document. Hit testing runs on the CPU in world coordinates with a
// radius in pixels through the view (render::View): knots win over handles, handles over curves, and the
// topmost (last) curve first. Includes no GLFW, GL or ImGui header, so tests drive it directly; the Editor
// feeds it ImGui's input, and `continuum replay` drives that Editor.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "app/keys.hpp"
#include "core/document.hpp"
#include "core/edit.hpp"
#include "core/history.hpp"
#include "render/view.hpp"

namespace continuum::app {

enum class Severity { Info, Warning, Error };

enum class Button { Left, Middle, Right };

enum class Tool { Select, Pen };

/// What the pointer is over.
struct Hit {
  enum class Kind { None, Knot, Handle, Curve } kind = Kind::None;
  std::int64_t curve = 0;  ///< Curve id (every kind but None).
  std::int64_t knot = 0;   ///< Knot id (Knot, Handle).
  core::KnotPart part = core::KnotPart::Point;
  int segment = -1;  ///< Curve: the segment index and the local parameter of the nearest point.
  double u = 0.0;
  bool operator==(const Hit&) const = default;
};

/// Segments of one curve (by its index in Document::curves) whose Bezier points changed.
struct SegmentRange {
  int curve = 0;
  int first = 0;  ///< May wrap past the end on a closed curve.
  int count = 0;
};

/// What changed in the document since the canvas's scene was last brought up to date.
struct SceneChanges {
  bool all = false;  ///< Anything may have changed (an edit, undo, a new document): rebuild everything.
  std::vector<SegmentRange> ranges;
};

/// A status line: what a gesture did or why it could not.
struct StatusLine {
  std::string text;
  Severity severity = Severity::Info;
};

class Controller {
 public:
  /// Pointer radius of hit tests, in pixels at UI scale 1.
  static constexpr double kHitRadiusPx = 8.0;
  /// A press and release closer than this (pixels) are a click, not a drag.
  static constexpr double kClickSlopPx = 3.0;
  /// Two clicks closer than this in time (seconds) and kClickSlopPx in space are a double-click.
  static constexpr double kDoubleClickSeconds = 0.3;
  /// Shift while dragging constrains directions to multiples of this (degrees).
  static constexpr double kConstrainDegrees = 15.0;

  explicit Controller(double uiScale = 1.0);
  ~Controller();
  Controller(Controller&&) noexcept;
  Controller& operator=(Controller&&) noexcept;

  /// Replaces the document: history cleared (and clean), selection empty, the select tool.
  void setDocument(core::Document document);
  const core::Document& document() const { return doc_; }
  /// Changes the stored view (not an undoable change: panning is not undone).
  void setDocumentView(const core::WorldRect& view) { doc_.view = view; }
  /// Changes the overlays and the parameter cursor (stored in the document, not undone, like the view).
  void setOverlays(const core::OverlaySettings& overlays) { doc_.overlays = overlays; }

  // ---- Input. `view` maps the pointer's screen position (pixels, y down) to world units. -----------------
  /// `time` is the editor's clock in seconds (double-clicks).
  void pointerDown(const render::View& view, core::Vec2 screen, Button button, KeyMods mods, double time);
  /// A move with or without a button down. `freeHandle` is the backtick held (Alt's alternative).
  void pointerMove(const render::View& view, core::Vec2 screen, KeyMods mods, bool freeHandle = false);
  void pointerUp(const render::View& view, core::Vec2 screen, Button button, KeyMods mods);
  /// The pointer left the canvas (over a panel, a menu, or out of the window): nothing is hovered any more.
  /// A drag goes on (it follows the pointer wherever it goes).
  void pointerLeft();
  /// A key press by name (KeyCodes::names): the editing keys of the help overlay. False when not an editing
  /// key (the caller may use it for something else).
  bool keyPressed(const render::View& view, std::string_view key, KeyMods mods);
  /// A typed character: '#' toggles the grid, '%' snapping. False when not one of them.
  bool typed(char32_t c);

  // ---- Actions (menus call these too). ------------------------------------------------------------------
  void undo();
  void redo();
  void selectAll();
  void setTool(Tool tool);
  void setMode(core::KnotMode mode);
  void deleteSelection();
  void breakSelection();
  void joinSelection();
  void toggleClosed();
  void toggleComb();
  /// The comb scale of the target curves: none = automatic (held still while a drag goes on, see
  /// SceneCache). lockCombScale sets every curve of the document to one shared scale, the smallest of their
  /// automatic scales, so that all combs are comparable and none grows past its automatic length.
  void setCombScale(std::optional<double> scale);
  void lockCombScale();
  void setCombDensity(int density);
  /// Numeric entry (the inspector), each one undo entry: points moved to exact positions, a knot's t, the
  /// interval after a knot, a curve's kind and interpolation settings.
  bool movePoints(std::vector<core::PointMove> moves, const std::string& label);
  bool setKnotT(std::int64_t knot, double t);
  bool setInterval(std::int64_t knot, double delta);
  bool setCurveKind(std::int64_t curve, core::CurveKind kind);
  bool setClosed(std::int64_t curve, bool closed);
  bool setInterpolation(std::int64_t curve, const core::InterpolationSettings& settings);
  /// The Curve menu's settings, each ONE undo entry for all the curves it changes, labelled with their count
  /// ("Set parameterization of 3 curves to chordal"): the kind of `curves`; the parameterization, or the
  /// condition at one end (0 start, 1 end), of the target curves that interpolate (a clamped end without a
  /// tangent gets the curve's own there). A curve that refuses the change keeps its settings and is named in
  /// a warning; the others change. False when none changed (or a drag is on).
  bool setCurvesKind(const std::vector<std::int64_t>& curves, core::CurveKind kind);
  bool setParameterization(core::Parameterization p);
  bool setEndCondition(int end, core::EndCondition e);
  /// The curves curve-wide actions act on: those of the selected knots, else every curve (ids, in order).
  std::vector<std::int64_t> targetCurves() const;
  /// The modes that could not hold in recent edits, by knot (the last report of each knot that still
  /// exists); the continuity inspector lists those whose joint still falls short.
  const std::vector<core::Degradation>& degradations() const { return degradations_; }
  /// UI scale changed: hit radii follow.
  void setUiScale(double scale) { uiScale_ = scale; }
  /// The mode menu was asked for (V, or a right-click on a knot, which selects it) since the last call.
  bool takeModeMenuRequest() {
    const bool asked = modeMenu_;
    modeMenu_ = false;
    return asked;
  }
  /// Esc: cancels, in order, a drag (the document is restored bit for bit), a box selection, the pen's path,
  /// then the selection. False when there was nothing to cancel.
  bool cancel();

  // ---- State for drawing and for the panels. ------------------------------------------------------------
  Tool tool() const { return tool_; }
  const std::set<std::int64_t>& selection() const { return selection_; }
  void select(std::set<std::int64_t> knots) { selection_ = std::move(knots); }
  std::optional<std::int64_t> hoveredKnot() const;
  const Hit& hover() const { return hover_; }
  /// The box being dragged, in screen coordinates (two corners), while box selecting.
  std::optional<std::pair<core::Vec2, core::Vec2>> box() const;
  /// The pen's pending first point (before a curve exists) and the live handle of a click-drag, in world.
  std::optional<core::Vec2> penPending() const { return penFirst_; }
  std::optional<std::pair<core::Vec2, core::Vec2>> penHandle() const;
  /// The curve the pen appends to, if any.
  std::optional<std::int64_t> penCurve() const { return penCurve_; }
  bool dragging() const;
  /// While points are being dragged: the document as it was when the button went down (for the influence
  /// tint: how far each segment has moved in this drag). None otherwise.
  const core::Document* dragStart() const;
  bool gridOn() const { return grid_; }
  bool snapping() const { return snap_; }
  /// Snapping and nudging step in world units for `view` (the grid's minor spacing, about 25 px).
  static double gridStep(const render::View& view);

  const core::History& history() const { return history_; }
  bool dirty() const { return history_.dirty(); }
  void markSaved() { history_.markSaved(); }
  /// The status lines posted since the last call (oldest first); the last one is what the status bar shows.
  std::vector<StatusLine> takeStatus();
  /// Bumped on every change of the document (edits, undo, redo, drag moves): the scene is rebuilt when it
  /// differs from the last build.
  std::uint64_t revision() const { return revision_; }
  /// The changes since the last call (all, after construction).
  SceneChanges takeSceneChanges();

  /// What is under `screen` (knots, then handles, then curves; topmost curve first).
  Hit hitTest(const render::View& view, core::Vec2 screen) const;

 private:
  struct Target {
    std::int64_t knot = 0;
    core::KnotPart part = core::KnotPart::Point;
    core::Vec2 origin{0.0};  ///< Where the point was when the drag began.
  };
  struct Drag;

  double radius(const render::View& view) const { return kHitRadiusPx * uiScale_ / view.scale(); }
  void post(std::string text, Severity severity = Severity::Info);
  /// Posts each mode that could not hold, with the level kept and why.
  void report(const std::vector<core::Degradation>& degradations);
  void pruneSelection();
  /// Runs an operation on the document as one undo entry labelled `label`; posts its error or degradations.
  template <class Op>
  bool apply(const std::string& label, Op&& op);
  /// Records an edit that changed doc_ from `before` as one undo entry and posts what it did.
  void finishEdit(const std::string& label, const core::Document& before, const core::EditReport& report);
  using CurveEdit = std::function<core::Result<core::EditReport>(core::Document&, std::int64_t curve)>;
  /// One undo entry, labelled "<what> of curve 7 [to <to>]" or "<what> of 3 curves [to <to>]": `change`
  /// applied to each curve of `ids` in turn; one that fails is left out (and named in a warning).
  bool editEachCurve(const std::string& what, const std::string& to, const std::vector<std::int64_t>& ids,
                     const CurveEdit& change);
  /// The target curves (targetCurves) of kind interpolate.
  std::vector<std::int64_t> interpolatedTargets() const;
  /// One undo entry: `change` applied to each curve of `ids` (none: nothing recorded).
  bool editCurves(const std::string& label, const std::vector<std::int64_t>& ids,
                  const std::function<void(core::Curve&)>& change);
  void beginDrag(const render::View& view, core::Vec2 screen, const Hit& hit, KeyMods mods);
  void dragTo(const render::View& view, core::Vec2 screen, KeyMods mods);
  void endDrag();
  void updateBox(const render::View& view, core::Vec2 screen);
  void penDown(const render::View& view, core::Vec2 screen, const Hit& hit);
  void penUp(const render::View& view, core::Vec2 screen);
  void endPath();
  void nudge(const render::View& view, core::Vec2 direction, KeyMods mods);
  void stepSelection(int direction);
  core::Vec2 snapped(const render::View& view, core::Vec2 world) const;

  /// The document changed in ways a scene cannot follow piecemeal.
  void changedAll() {
    ++revision_;
    changes_.all = true;
  }

  double uiScale_ = 1.0;
  SceneChanges changes_{true, {}};
  core::Document doc_;
  core::History history_;
  std::set<std::int64_t> selection_;
  Tool tool_ = Tool::Select;
  Hit hover_;
  bool grid_ = true;
  bool snap_ = false;
  bool modeMenu_ = false;
  std::uint64_t revision_ = 0;
  std::vector<StatusLine> status_;
  std::vector<core::Degradation> degradations_;

  std::unique_ptr<Drag> drag_;
  // Last click (double-click detection).
  std::optional<core::Vec2> lastClick_;
  double lastClickTime_ = -1e9;
  // The pen.
  std::optional<core::Vec2> penFirst_, penFirstHandle_;
  std::optional<std::int64_t> penCurve_;
  bool penAtStart_ = false;
  std::optional<core::Vec2> penPress_, penPointer_;
};

}  // namespace continuum::app
