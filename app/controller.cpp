#include "app/controller.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>

#include "app/scene_builder.hpp"
#include "core/bezier.hpp"
#include "core/curvature.hpp"
#include "core/incremental_spline.hpp"

namespace continuum::app {

namespace {

using core::KnotMode;
using core::KnotPart;
using core::Vec2;

/// The maths' name of a mode ("G²"), as the legend and the glyphs show it.
const char* modeSymbol(KnotMode m) {
  return modeStyle(m).symbol;
}

std::string knotsLabel(std::size_t n) {
  return n == 1 ? std::string("1 knot") : std::to_string(n) + " knots";
}

/// The tangent dx/dt at one end (0 start, 1 end) of `c` as it is drawn: what a clamped end starts from.
std::optional<Vec2> ownEndTangent(const core::Curve& c, int end) {
  if (c.knots.size() < 2) return std::nullopt;
  const core::BezierSpline2 spline = core::toSpline(c);
  if (spline.segments.empty()) return std::nullopt;
  const core::Bezier2& seg = end == 0 ? spline.segments.front() : spline.segments.back();
  const double dt =
      end == 0 ? spline.knots[1] - spline.knots[0] : spline.knots.back() - spline.knots[spline.knots.size() - 2];
  return end == 0 ? 3.0 * (seg.p[1] - seg.p[0]) / dt : 3.0 * (seg.p[3] - seg.p[2]) / dt;
}

Vec2 pointOf(const core::Knot& k, KnotPart part) {
  return part == KnotPart::Point ? k.p : part == KnotPart::In ? k.in : k.out;
}

/// Whether a knot's handle on that side is drawn and can be picked: the first knot's `in` and the last knot's
/// `out` of an open curve are unused; an interpolate curve's handles are derived, except a clamped end's.
bool handleEditable(const core::Curve& c, int i, KnotPart part) {
  const int n = static_cast<int>(c.knots.size());
  const bool exists = c.closed || (part == KnotPart::In ? i > 0 : i + 1 < n);
  if (!exists) return false;
  if (c.kind == core::CurveKind::Handles) return true;
  if (c.closed) return false;
  return (part == KnotPart::Out && i == 0 && c.interpolation.end[0] == core::EndCondition::Clamped) ||
         (part == KnotPart::In && i == n - 1 && c.interpolation.end[1] == core::EndCondition::Clamped);
}

/// The nearest point of a cubic to `q`: the parameter and the squared distance (sampling, then bisection on
/// the derivative of the squared distance around the best sample).
std::pair<double, double> nearestOnCubic(const core::Bezier2& b, Vec2 q) {
  constexpr int kSamples = 32;
  auto dist2 = [&](double u) {
    const Vec2 d = core::evaluate(b, u) - q;
    return d.x * d.x + d.y * d.y;
  };
  int best = 0;
  double bestD = dist2(0.0);
  for (int i = 1; i <= kSamples; ++i) {
    const double d = dist2(static_cast<double>(i) / kSamples);
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  // Golden-section search on the bracket around the best sample.
  double lo = std::max(0.0, (best - 1.0) / kSamples), hi = std::min(1.0, (best + 1.0) / kSamples);
  constexpr double kGolden = 0.6180339887498949;
  double a = hi - kGolden * (hi - lo), c = lo + kGolden * (hi - lo);
  double fa = dist2(a), fc = dist2(c);
  for (int it = 0; it < 60; ++it) {
    if (fa < fc) {
      hi = c;
      c = a;
      fc = fa;
      a = hi - kGolden * (hi - lo);
      fa = dist2(a);
    } else {
      lo = a;
      a = c;
      fa = fc;
      c = lo + kGolden * (hi - lo);
      fc = dist2(c);
    }
  }
  const double u = 0.5 * (lo + hi);
  const double du = dist2(u);
  return du < bestD ? std::pair{u, du} : std::pair{static_cast<double>(best) / kSamples, bestD};
}

/// The world direction of an arrow key (y up); none for any other key.
std::optional<Vec2> arrowDirection(std::string_view key) {
  if (key == "Left") return Vec2{-1, 0};
  if (key == "Right") return Vec2{1, 0};
  if (key == "Up") return Vec2{0, 1};
  if (key == "Down") return Vec2{0, -1};
  return std::nullopt;
}

/// `v` turned to the nearest multiple of `degrees`, keeping its length.
Vec2 constrainAngle(Vec2 v, double degrees) {
  const double len = std::hypot(v.x, v.y);
  if (len == 0.0) return v;
  const double step = degrees * std::numbers::pi / 180.0;
  const double a = std::round(std::atan2(v.y, v.x) / step) * step;
  return {len * std::cos(a), len * std::sin(a)};
}

}  // namespace

/// A drag in progress: of points (knots and handles), of a selection box, or of the pen's handle.
struct Controller::Drag {
  enum class Kind { Points, Box };
  Kind kind = Kind::Points;
  core::Document before;  ///< The document when the button went down (Esc restores it).
  Vec2 startScreen{0.0}, startWorld{0.0};
  std::vector<Target> targets;
  std::size_t primary = 0;  ///< The target under the pointer (Shift constrains its motion).
  bool moved = false;
  bool toggleOnClick = false;  ///< Shift+press on a knot: toggle its selection on release if not moved.
  std::string label;
  std::set<std::int64_t> touched;
  std::vector<core::Degradation> degradations;
  std::vector<std::int64_t> modesChanged;
  // A lone knot of an interpolate curve follows through the incremental solver.
  std::unique_ptr<core::IncrementalSpline<2>> incremental;
  int incrementalCurve = -1, incrementalKnot = -1;
  // Box selection.
  Vec2 boxCorner{0.0};
  std::set<std::int64_t> boxBase;
  // An Alt-drag of a handle made its knot C⁰ at the start of the drag.
  bool freed = false;
};

Controller::Controller(double uiScale) : uiScale_(uiScale) {}

const core::Document* Controller::dragStart() const {
  return drag_ && drag_->kind == Drag::Kind::Points && drag_->moved ? &drag_->before : nullptr;
}
Controller::~Controller() = default;
Controller::Controller(Controller&&) noexcept = default;
Controller& Controller::operator=(Controller&&) noexcept = default;

void Controller::setDocument(core::Document document) {
  drag_.reset();
  doc_ = std::move(document);
  history_.clear();
  history_.markSaved();  // What was opened is the saved state.
  selection_.clear();
  hover_ = {};
  tool_ = Tool::Select;
  penFirst_.reset();
  penCurve_.reset();
  penPress_.reset();
  changedAll();
}

void Controller::post(std::string text, Severity severity) {
  status_.push_back({std::move(text), severity});
}

SceneChanges Controller::takeSceneChanges() {
  SceneChanges out;
  std::swap(out, changes_);
  return out;
}

std::vector<StatusLine> Controller::takeStatus() {
  std::vector<StatusLine> out;
  out.swap(status_);
  return out;
}

void Controller::report(const std::vector<core::Degradation>& degradations) {
  for (const core::Degradation& d : degradations) {
    std::erase_if(degradations_, [&](const core::Degradation& old) { return old.knot == d.knot; });
    degradations_.push_back(d);
    std::string text = "Knot " + std::to_string(d.knot) + ": ";
    text += modeSymbol(d.asked);
    text += " cannot hold, kept ";
    text += modeSymbol(d.reached);
    post(text + " (" + d.why + ")", Severity::Warning);
  }
}

void Controller::pruneSelection() {
  std::erase_if(degradations_, [&](const core::Degradation& d) { return !core::findKnot(doc_, d.knot); });
  // Knots that no longer exist (deleted, merged, undone) leave the selection.
  for (auto it = selection_.begin(); it != selection_.end();)
    it = core::findKnot(doc_, *it) ? std::next(it) : selection_.erase(it);
}

template <class Op>
bool Controller::apply(const std::string& label, Op&& op) {
  core::Document before = doc_;
  core::Result<core::EditReport> r = op(doc_);
  if (!r) {
    post(r.error().message, Severity::Error);
    return false;
  }
  finishEdit(label, before, *r);
  return true;
}

void Controller::finishEdit(const std::string& label, const core::Document& before, const core::EditReport& r) {
  history_.record(label, before, doc_, r.curvesTouched);
  changedAll();
  report(r.degradations);
  pruneSelection();
  if (r.degradations.empty()) post(label);
}

bool Controller::editEachCurve(const std::string& what, const std::string& to, const std::vector<std::int64_t>& ids,
                               const CurveEdit& change) {
  if (drag_ || ids.empty()) return false;
  const core::Document before = doc_;
  core::EditReport all;
  std::vector<std::string> refused;
  std::vector<std::int64_t> changed;
  for (std::int64_t id : ids) {
    // Each edit leaves the document as it was when it fails (core/edit.hpp), so the others still apply.
    core::Result<core::EditReport> r = change(doc_, id);
    if (!r) {
      refused.push_back("Curve " + std::to_string(id) + ": " + r.error().message);
      continue;
    }
    changed.push_back(id);
    all.degradations.insert(all.degradations.end(), r->degradations.begin(), r->degradations.end());
    all.modesChanged.insert(all.modesChanged.end(), r->modesChanged.begin(), r->modesChanged.end());
    all.created.insert(all.created.end(), r->created.begin(), r->created.end());
    all.curvesTouched.insert(all.curvesTouched.end(), r->curvesTouched.begin(), r->curvesTouched.end());
  }
  if (changed.empty()) {
    for (std::string& why : refused) post(std::move(why), Severity::Error);
    return false;
  }
  std::string label = what + " of ";
  label +=
      changed.size() == 1 ? "curve " + std::to_string(changed.front()) : std::to_string(changed.size()) + " curves";
  if (!to.empty()) label += " to " + to;
  finishEdit(label, before, all);
  for (std::string& why : refused) post(std::move(why), Severity::Warning);
  return true;
}

// ---- Hit testing ---------------------------------------------------------------------------------------------

Hit Controller::hitTest(const render::View& view, Vec2 screen) const {
  const Vec2 q = view.toWorld(screen);
  const double r = radius(view), r2 = r * r;
  auto d2 = [&](Vec2 p) { return (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y); };
  // Knots, topmost curve first; the nearest within the radius.
  Hit best;
  double bestD = r2;
  for (int ci = static_cast<int>(doc_.curves.size()) - 1; ci >= 0; --ci) {
    const core::Curve& c = doc_.curves[ci];
    for (const core::Knot& k : c.knots) {
      const double d = d2(k.p);
      if (d <= bestD) {
        bestD = d;
        best = {Hit::Kind::Knot, c.id, k.id, KnotPart::Point};
      }
    }
    if (best.kind != Hit::Kind::None) return best;
  }
  for (int ci = static_cast<int>(doc_.curves.size()) - 1; ci >= 0; --ci) {
    const core::Curve& c = doc_.curves[ci];
    for (int i = 0; i < static_cast<int>(c.knots.size()); ++i) {
      for (KnotPart part : {KnotPart::In, KnotPart::Out}) {
        if (!handleEditable(c, i, part)) continue;
        const double d = d2(pointOf(c.knots[i], part));
        if (d <= bestD) {
          bestD = d;
          best = {Hit::Kind::Handle, c.id, c.knots[i].id, part};
        }
      }
    }
    if (best.kind != Hit::Kind::None) return best;
  }
  for (int ci = static_cast<int>(doc_.curves.size()) - 1; ci >= 0; --ci) {
    const core::Curve& c = doc_.curves[ci];
    // Segment si runs knot si, its out handle, the next knot's in handle, the next knot (core::toSpline's
    // segments, without copying the spline on every pointer move).
    const int n = static_cast<int>(c.knots.size()), segments = n < 2 ? 0 : c.closed ? n : n - 1;
    for (int si = 0; si < segments; ++si) {
      const core::Knot &a = c.knots[si], &e = c.knots[(si + 1) % n];
      // The curve lies inside its control points' box: reject segments whose box is out of reach.
      core::Box<2> box;
      for (const Vec2& p : {a.p, a.out, e.in, e.p}) box.add(p);
      if (q.x < box.lo.x - r || q.x > box.hi.x + r || q.y < box.lo.y - r || q.y > box.hi.y + r) continue;
      const auto [u, d] = nearestOnCubic(core::Bezier2{{a.p, a.out, e.in, e.p}}, q);
      if (d <= bestD) {
        bestD = d;
        best = {Hit::Kind::Curve, c.id, 0, KnotPart::Point, si, u};
      }
    }
    if (best.kind != Hit::Kind::None) return best;
  }
  return best;
}

std::optional<std::int64_t> Controller::hoveredKnot() const {
  if (hover_.kind == Hit::Kind::Knot) return hover_.knot;
  return std::nullopt;
}

std::optional<std::pair<Vec2, Vec2>> Controller::box() const {
  if (!drag_ || drag_->kind != Drag::Kind::Box || !drag_->moved) return std::nullopt;
  return std::pair{drag_->startScreen, drag_->boxCorner};
}

std::optional<std::pair<Vec2, Vec2>> Controller::penHandle() const {
  if (!penPress_ || !penPointer_) return std::nullopt;
  return std::pair{*penPress_, *penPointer_};
}

bool Controller::dragging() const {
  return drag_ != nullptr || penPress_.has_value();
}

double Controller::gridStep(const render::View& view) {
  // The grid's minor spacing: a power of ten times 1, 2 or 5, the first at least 25 pixels.
  const double target = 25.0 / view.scale();
  const double decade = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= target) return m * decade;
  return 10.0 * decade;
}

Vec2 Controller::snapped(const render::View& view, Vec2 world) const {
  if (!snap_) return world;
  const double step = gridStep(view);
  return {std::round(world.x / step) * step, std::round(world.y / step) * step};
}

// ---- Pointer -------------------------------------------------------------------------------------------------

void Controller::pointerDown(const render::View& view, Vec2 screen, Button button, KeyMods mods, double time) {
  if (drag_ || penPress_) return;  // A second button during a gesture is ignored.
  if (button == Button::Right) {
    // A right-click on a knot opens the mode menu for the selection, which then holds that knot.
    const Hit hit = hitTest(view, screen);
    if (hit.kind == Hit::Kind::Knot && tool_ == Tool::Select) {
      if (!selection_.count(hit.knot)) selection_ = {hit.knot};
      modeMenu_ = true;
    }
    return;
  }
  if (button != Button::Left) return;
  const Hit hit = hitTest(view, screen);
  if (tool_ == Tool::Pen) {
    penDown(view, screen, hit);
    return;
  }
  const bool doubleClick = lastClick_ && time - lastClickTime_ < kDoubleClickSeconds &&
                           std::hypot(screen.x - lastClick_->x, screen.y - lastClick_->y) <= kClickSlopPx;
  lastClick_ = screen;
  lastClickTime_ = time;
  if (doubleClick && hit.kind == Hit::Kind::Curve) {
    lastClick_.reset();
    const std::int64_t curve = hit.curve;
    std::int64_t created = 0;
    const bool ok = apply("Insert knot", [&](core::Document& d) {
      auto r = core::insertKnot(d, curve, hit.segment, hit.u);
      if (r && !r->created.empty()) created = r->created.front();
      return r;
    });
    if (ok && created != 0) selection_ = {created};
    return;
  }
  // Ctrl+click on empty canvas appends to the selected end knot (Inkscape's habit).
  if (mods.ctrl && hit.kind == Hit::Kind::None && selection_.size() == 1) {
    if (const auto at = core::findKnot(doc_, *selection_.begin())) {
      const core::Curve& c = doc_.curves[at->curve];
      const int n = static_cast<int>(c.knots.size());
      if (!c.closed && (at->knot == 0 || at->knot == n - 1)) {
        penCurve_ = c.id;
        penAtStart_ = at->knot == 0 && n > 1;
        penDown(view, screen, hit);  // penUp appends once and ends there (the tool stays select).
        return;
      }
    }
  }
  beginDrag(view, screen, hit, mods);
}

void Controller::beginDrag(const render::View& view, Vec2 screen, const Hit& hit, KeyMods mods) {
  auto drag = std::make_unique<Drag>();
  drag->startScreen = screen;
  drag->boxCorner = screen;
  drag->startWorld = view.toWorld(screen);
  if (hit.kind == Hit::Kind::None) {
    drag->kind = Drag::Kind::Box;
    if (mods.shift) drag->boxBase = selection_;
    drag_ = std::move(drag);
    return;
  }
  drag->before = doc_;
  if (hit.kind == Hit::Kind::Knot) {
    if (mods.shift) {
      drag->toggleOnClick = true;
    } else if (!selection_.count(hit.knot)) {
      selection_ = {hit.knot};
    }
    // Every selected knot moves, the one under the pointer first (it leads a constrained drag).
    std::vector<std::int64_t> ids{hit.knot};
    for (std::int64_t id : selection_)
      if (id != hit.knot) ids.push_back(id);
    for (std::int64_t id : ids)
      if (const auto at = core::findKnot(doc_, id))
        drag->targets.push_back({id, KnotPart::Point, doc_.curves[at->curve].knots[at->knot].p});
    drag->label = drag->targets.size() == 1 ? "Move knot " + std::to_string(hit.knot)
                                            : "Move " + knotsLabel(drag->targets.size());
  } else if (hit.kind == Hit::Kind::Handle) {
    const auto at = core::findKnot(doc_, hit.knot);
    drag->targets.push_back({hit.knot, hit.part, pointOf(doc_.curves[at->curve].knots[at->knot], hit.part)});
    drag->label = "Move handle of knot " + std::to_string(hit.knot);
    if (!selection_.count(hit.knot)) selection_ = {hit.knot};
  } else {
    // A press on a curve selects its knots and drags the whole curve.
    const int ci = *core::findCurve(doc_, hit.curve);
    if (!mods.shift) selection_.clear();
    for (const core::Knot& k : doc_.curves[ci].knots) {
      selection_.insert(k.id);
      drag->targets.push_back({k.id, KnotPart::Point, k.p});
    }
    drag->label = "Move curve " + std::to_string(hit.curve);
  }
  for (const Target& t : drag->targets) {
    const auto at = core::findKnot(doc_, t.knot);
    drag->touched.insert(doc_.curves[at->curve].id);
  }
  drag_ = std::move(drag);
}

void Controller::pointerLeft() {
  if (!drag_) hover_ = Hit{};
}

void Controller::pointerMove(const render::View& view, Vec2 screen, KeyMods mods, bool freeHandle) {
  if (penPress_) {
    penPointer_ = snapped(view, view.toWorld(screen));
    return;
  }
  if (!drag_) {
    hover_ = hitTest(view, screen);
    return;
  }
  Drag& d = *drag_;
  if (!d.moved && std::hypot(screen.x - d.startScreen.x, screen.y - d.startScreen.y) <= kClickSlopPx) return;
  if (d.kind == Drag::Kind::Box) {
    d.moved = true;
    updateBox(view, screen);
    return;
  }
  if (!d.moved) {
    d.moved = true;
    // Alt-drag (or backtick-drag) of a handle frees it: its knot becomes C⁰ for good, in this drag's entry.
    const Target& t = d.targets[d.primary];
    if (t.part != KnotPart::Point && (mods.alt || freeHandle)) {
      const std::int64_t id = t.knot;
      auto r = core::setMode(doc_, std::span<const std::int64_t>(&id, 1), KnotMode::C0);
      if (r) {
        d.freed = true;
        d.label = "Free handle of knot " + std::to_string(id);
        d.modesChanged.push_back(id);
      }
    }
  }
  dragTo(view, screen, mods);
}

void Controller::dragTo(const render::View& view, Vec2 screen, KeyMods mods) {
  Drag& d = *drag_;
  const Target& lead = d.targets[d.primary];
  Vec2 to = snapped(view, view.toWorld(screen));
  if (mods.shift) {
    // A knot moves along multiples of 15° from where it started; a handle turns about its knot in 15° steps.
    if (lead.part == KnotPart::Point) {
      to = lead.origin + constrainAngle(to - lead.origin, kConstrainDegrees);
    } else if (const auto at = core::findKnot(doc_, lead.knot)) {
      const Vec2 k = doc_.curves[at->curve].knots[at->knot].p;
      to = k + constrainAngle(to - k, kConstrainDegrees);
    }
  }
  const Vec2 offset = to - lead.origin;

  // A lone knot of an interpolate curve: the incremental solver (the cost of a move does not grow with n).
  if (d.targets.size() == 1 && lead.part == KnotPart::Point) {
    // Once the solver follows the knot its place is known (looking it up would cost O(n) a move).
    const bool followed = d.incremental && doc_.curves[d.incrementalCurve].knots[d.incrementalKnot].id == lead.knot;
    const auto at = followed ? std::optional(core::KnotLocation{d.incrementalCurve, d.incrementalKnot})
                             : core::findKnot(doc_, lead.knot);
    core::Curve& c = doc_.curves[at->curve];
    if (c.kind == core::CurveKind::Interpolate && c.interpolation.parameterization != core::Parameterization::Affine) {
      if (!d.incremental) {
        std::vector<Vec2> pts;
        pts.reserve(c.knots.size());
        for (const core::Knot& k : c.knots) pts.push_back(k.p);
        core::EndSpec<2> start{c.interpolation.end[0], c.interpolation.startTangent};
        core::EndSpec<2> end{c.interpolation.end[1], c.interpolation.endTangent};
        auto s =
            core::IncrementalSpline<2>::create(std::move(pts), c.interpolation.parameterization, start, end, c.closed);
        if (s) {
          d.incremental = std::make_unique<core::IncrementalSpline<2>>(std::move(s).value());
          d.incrementalCurve = at->curve;
          d.incrementalKnot = at->knot;
        }
      }
      if (d.incremental) {
        auto up = d.incremental->moveKnot(d.incrementalKnot, to);
        if (!up) {
          post(up.error().message, Severity::Warning);
          return;
        }
        const auto b = d.incremental->bezierPoints();
        const int n = static_cast<int>(c.knots.size()), segs = d.incremental->segmentCount();
        c.knots[d.incrementalKnot].p = to;
        const int first = up->full ? 0 : up->firstSegment, count = up->full ? segs : up->segmentCount;
        for (int s = first; s < first + count; ++s) {
          const int i = s % segs, j = (i + 1) % n;
          c.knots[i].out = b[3 * i + 1];
          c.knots[j].in = b[3 * i + 2];
        }
        ++revision_;
        changes_.ranges.push_back({d.incrementalCurve, first, count});
        return;
      }
    }
  }

  // A clamped end tangent of an interpolate curve: the handle sets the tangent, m = 3 (out − k) / Δ at the
  // start and 3 (k − in) / Δ at the end, and the curve is re-interpolated with it.
  if (d.targets.size() == 1 && lead.part != KnotPart::Point) {
    const auto at = core::findKnot(doc_, lead.knot);
    const core::Curve& c = doc_.curves[at->curve];
    if (c.kind == core::CurveKind::Interpolate && c.knots.size() >= 2) {
      core::InterpolationSettings s = c.interpolation;
      const int n = static_cast<int>(c.knots.size());
      if (lead.part == KnotPart::Out && at->knot == 0) {
        s.startTangent = 3.0 * (to - c.knots[0].p) / (c.knots[1].t - c.knots[0].t);
      } else if (lead.part == KnotPart::In && at->knot == n - 1) {
        s.endTangent = 3.0 * (c.knots[n - 1].p - to) / (c.knots[n - 1].t - c.knots[n - 2].t);
      }
      auto r = core::setInterpolation(doc_, c.id, s);
      if (!r) {
        post(r.error().message, Severity::Warning);
        return;
      }
      core::Knot& k = doc_.curves[at->curve].knots[at->knot];
      (lead.part == KnotPart::Out ? k.out : k.in) = to;  // Exactly under the pointer (the solve rounds).
      d.touched.insert(c.id);
      changedAll();
      return;
    }
  }

  std::vector<core::PointMove> moves;
  moves.reserve(d.targets.size());
  for (const Target& t : d.targets) moves.push_back({t.knot, t.part, t.origin + offset});
  moves[d.primary].to = to;  // The dragged point lands exactly under the pointer (no rounding of the sum).
  auto r = core::movePoints(doc_, moves);
  if (!r) {
    post(r.error().message, Severity::Warning);
    return;
  }
  d.degradations = r->degradations;
  for (std::int64_t id : r->modesChanged) d.modesChanged.push_back(id);
  for (std::int64_t id : r->curvesTouched) d.touched.insert(id);
  changedAll();
}

void Controller::updateBox(const render::View& view, Vec2 screen) {
  Drag& d = *drag_;
  d.boxCorner = screen;
  const Vec2 a = view.toWorld(d.startScreen), b = view.toWorld(screen);
  const double lx = std::min(a.x, b.x), hx = std::max(a.x, b.x), ly = std::min(a.y, b.y), hy = std::max(a.y, b.y);
  selection_ = d.boxBase;
  for (const core::Curve& c : doc_.curves)
    for (const core::Knot& k : c.knots)
      if (k.p.x >= lx && k.p.x <= hx && k.p.y >= ly && k.p.y <= hy) selection_.insert(k.id);
}

void Controller::pointerUp(const render::View& view, Vec2 screen, Button button, KeyMods /*mods*/) {
  if (button != Button::Left) return;
  if (penPress_) {
    penUp(view, screen);
    return;
  }
  if (!drag_) return;
  Drag& d = *drag_;
  if (d.kind == Drag::Kind::Box) {
    if (!d.moved && d.boxBase.empty()) selection_.clear();  // A click on empty canvas deselects.
    drag_.reset();
    return;
  }
  if (!d.moved) {
    if (d.toggleOnClick) {
      const std::int64_t id = d.targets[d.primary].knot;
      if (!selection_.erase(id)) selection_.insert(id);
    }
    drag_.reset();
    return;
  }
  endDrag();
}

void Controller::endDrag() {
  Drag& d = *drag_;
  if (d.incremental) {
    // The knots' t under the parameterization, from the solver's intervals (t_0 kept).
    core::Curve& c = doc_.curves[d.incrementalCurve];
    const std::vector<double> t = d.incremental->knots();
    const double t0 = c.knots.front().t;
    for (std::size_t i = 0; i < c.knots.size(); ++i) c.knots[i].t = t0 + t[i];
    if (c.closed) c.tClose = t0 + t.back();
  }
  std::vector<std::int64_t> touched(d.touched.begin(), d.touched.end());
  history_.record(d.label, d.before, doc_, touched);
  changedAll();
  report(d.degradations);
  std::sort(d.modesChanged.begin(), d.modesChanged.end());
  d.modesChanged.erase(std::unique(d.modesChanged.begin(), d.modesChanged.end()), d.modesChanged.end());
  std::string text = d.label;
  for (std::int64_t id : d.modesChanged) {
    const auto at = core::findKnot(doc_, id);
    if (!at) continue;
    text += "; knot " + std::to_string(id) + " is now ";
    text += modeSymbol(doc_.curves[at->curve].knots[at->knot].mode);
  }
  if (d.degradations.empty()) post(text);
  drag_.reset();
}

bool Controller::cancel() {
  if (drag_) {
    if (drag_->kind == Drag::Kind::Points) {
      if (drag_->moved) {
        doc_ = std::move(drag_->before);
        changedAll();
      }
      post("Drag cancelled");
    } else {
      selection_ = drag_->boxBase;
    }
    drag_.reset();
    return true;
  }
  if (penPress_) {
    penPress_.reset();
    penPointer_.reset();
    return true;
  }
  if (penFirst_ || penCurve_) {
    endPath();
    return true;
  }
  if (!selection_.empty()) {
    selection_.clear();
    return true;
  }
  return false;
}

// ---- The pen ------------------------------------------------------------------------------------------------

void Controller::penDown(const render::View& view, Vec2 screen, const Hit& hit) {
  // A click on the first knot of the path being drawn closes it.
  if (penCurve_ && hit.kind == Hit::Kind::Knot) {
    if (const auto ci = core::findCurve(doc_, *penCurve_)) {
      const core::Curve& c = doc_.curves[*ci];
      const core::Knot& other = penAtStart_ ? c.knots.back() : c.knots.front();
      if (hit.knot == other.id && c.knots.size() >= 3) {
        const std::int64_t id = c.id;
        apply("Close curve " + std::to_string(id), [&](core::Document& d) { return core::setClosed(d, id, true); });
        endPath();
        return;
      }
    }
  }
  penPress_ = snapped(view, view.toWorld(screen));
  penPointer_ = penPress_;
}

void Controller::penUp(const render::View& view, Vec2 screen) {
  const Vec2 p = *penPress_;
  const Vec2 release = snapped(view, view.toWorld(screen));
  const bool dragged = std::hypot((release.x - p.x) * view.scale(), (release.y - p.y) * view.scale()) > kClickSlopPx;
  penPress_.reset();
  penPointer_.reset();
  const std::optional<Vec2> handle = dragged ? std::optional<Vec2>(release) : std::nullopt;
  if (!penCurve_ && !penFirst_) {
    penFirst_ = p;
    penFirstHandle_ = handle;
    post(dragged ? "Pen: first knot (C\u00b9); click to add the next"
                 : "Pen: first knot (C\u2070); click to add the next");
    return;
  }
  if (!penCurve_) {
    // The second knot makes the curve: the first knot as it was placed, then this one.
    core::Curve c;
    core::Knot a, b;
    a.p = *penFirst_;
    a.in = a.out = a.p;
    a.mode = KnotMode::C0;
    if (penFirstHandle_) {
      a.out = *penFirstHandle_;
      a.in = 2.0 * a.p - a.out;
      a.mode = KnotMode::C1;
    }
    b.p = p;
    b.in = b.out = p;
    b.mode = KnotMode::C0;
    b.t = std::hypot(p.x - a.p.x, p.y - a.p.y);
    if (handle) {
      b.out = *handle;
      b.in = 2.0 * p - b.out;
      b.mode = KnotMode::C1;
    }
    c.knots = {a, b};
    std::int64_t id = 0;
    if (b.t == 0.0) {
      post("The second knot coincides with the first", Severity::Warning);
      return;
    }
    const bool ok = apply("Add curve", [&](core::Document& d) {
      auto r = core::addCurve(d, c);
      if (r && !r->created.empty()) id = r->created.front();
      return r;
    });
    if (ok) {
      penCurve_ = id;
      penAtStart_ = false;
      penFirst_.reset();
      const core::Curve& made = doc_.curves[*core::findCurve(doc_, id)];
      selection_ = {made.knots.back().id};
    }
    return;
  }
  const std::int64_t curve = *penCurve_;
  std::int64_t created = 0;
  const bool ok = apply("Add knot", [&](core::Document& d) {
    auto r = core::appendKnot(d, curve, penAtStart_, p, handle);
    if (r && !r->created.empty()) created = r->created.front();
    return r;
  });
  if (ok && created != 0) selection_ = {created};
  if (tool_ != Tool::Pen) penCurve_.reset();  // Ctrl+click in the select tool appends once.
}

void Controller::endPath() {
  penFirst_.reset();
  penFirstHandle_.reset();
  penCurve_.reset();
  penPress_.reset();
  penPointer_.reset();
}

void Controller::setTool(Tool tool) {
  if (drag_) return;
  if (tool != Tool::Pen) endPath();
  tool_ = tool;
  post(tool == Tool::Pen ? "Pen: click to add a C\u2070 knot, drag for a C\u00b9 knot; Enter or Esc ends the path"
                         : "Select");
}

// ---- Keys and actions --------------------------------------------------------------------------------------

bool Controller::typed(char32_t c) {
  if (c == U'#') {
    grid_ = !grid_;
    post(grid_ ? "Grid on" : "Grid off");
    return true;
  }
  if (c == U'%') {
    snap_ = !snap_;
    post(snap_ ? "Snapping to the grid on" : "Snapping off");
    return true;
  }
  return false;
}

bool Controller::keyPressed(const render::View& view, std::string_view key, KeyMods m) {
  const bool plain = !m.ctrl && !m.alt && !m.super;
  if (key == "Escape" && plain) return cancel();
  if (drag_) return false;  // Keys other than Esc wait for the gesture to end.
  if (m.ctrl && !m.alt && !m.super) {
    if (key == "Z") {
      m.shift ? redo() : undo();
      return true;
    }
    if (key == "Y" && !m.shift) {
      redo();
      return true;
    }
    if (key == "A" && !m.shift) {
      selectAll();
      return true;
    }
    if (key == "K" && !m.shift) {
      toggleComb();
      return true;
    }
    return false;
  }
  if (m.alt && !m.ctrl && !m.super && !m.shift && key == "C") {
    toggleClosed();
    return true;
  }
  // Arrows nudge, with Shift (ten steps) or Alt (one pixel).
  if (!m.ctrl && !m.super) {
    if (const std::optional<Vec2> dir = arrowDirection(key)) {
      nudge(view, *dir, m);
      return true;
    }
  }
  if (!plain) return false;
  if (m.shift) {
    if (key == "C") return setMode(KnotMode::C0), true;
    if (key == "S") return setMode(KnotMode::G1), true;
    if (key == "Y") return setMode(KnotMode::C1), true;
    if (key == "G") return setMode(KnotMode::G2), true;
    if (key == "A") return setMode(KnotMode::C2), true;
    if (key == "B") return breakSelection(), true;
    if (key == "J") return joinSelection(), true;
    if (key == "Tab") return stepSelection(-1), true;
  } else {
    if (key == "V" && !selection_.empty()) return modeMenu_ = true, true;
    if (key == "P") return setTool(Tool::Pen), true;
    if (key == "S") return setTool(Tool::Select), true;
    if (key == "Enter" && tool_ == Tool::Pen) return endPath(), true;
    if (key == "Tab") return stepSelection(1), true;
    if (key == "Delete" || key == "Backspace") return deleteSelection(), true;
  }
  return false;
}

void Controller::undo() {
  if (drag_) return;
  const std::string label = history_.undoLabel();
  if (!history_.undo(doc_)) {
    post("Nothing to undo");
    return;
  }
  changedAll();
  pruneSelection();
  post("Undo: " + label);
}

void Controller::redo() {
  if (drag_) return;
  const std::string label = history_.redoLabel();
  if (!history_.redo(doc_)) {
    post("Nothing to redo");
    return;
  }
  changedAll();
  pruneSelection();
  post("Redo: " + label);
}

void Controller::selectAll() {
  selection_.clear();
  for (const core::Curve& c : doc_.curves)
    for (const core::Knot& k : c.knots) selection_.insert(k.id);
  post("Selected " + knotsLabel(selection_.size()));
}

void Controller::setMode(KnotMode mode) {
  if (selection_.empty()) {
    post("Select knots first", Severity::Warning);
    return;
  }
  const std::vector<std::int64_t> ids(selection_.begin(), selection_.end());
  std::string label = "Set mode ";
  label += modeSymbol(mode);
  label += " on " + knotsLabel(ids.size());
  apply(label, [&](core::Document& d) { return core::setMode(d, ids, mode); });
}

void Controller::deleteSelection() {
  if (selection_.empty()) {
    post("Select knots first", Severity::Warning);
    return;
  }
  const std::vector<std::int64_t> ids(selection_.begin(), selection_.end());
  if (apply("Delete " + knotsLabel(ids.size()), [&](core::Document& d) { return core::deleteKnots(d, ids); }))
    selection_.clear();
}

void Controller::breakSelection() {
  if (selection_.size() != 1) {
    post("Break: select one knot", Severity::Warning);
    return;
  }
  const std::int64_t id = *selection_.begin();
  apply("Break at knot " + std::to_string(id), [&](core::Document& d) { return core::breakAt(d, id); });
}

void Controller::joinSelection() {
  if (selection_.size() != 2) {
    post("Join: select two end knots", Severity::Warning);
    return;
  }
  const std::int64_t a = *selection_.begin(), b = *std::next(selection_.begin());
  apply("Join knots " + std::to_string(a) + " and " + std::to_string(b),
        [&](core::Document& d) { return core::join(d, a, b); });
}

void Controller::toggleClosed() {
  std::set<std::int64_t> curves;
  for (std::int64_t id : selection_)
    if (const auto at = core::findKnot(doc_, id)) curves.insert(doc_.curves[at->curve].id);
  if (curves.size() != 1) {
    post("Close or open: select knots of one curve", Severity::Warning);
    return;
  }
  const std::int64_t id = *curves.begin();
  setClosed(id, !doc_.curves[*core::findCurve(doc_, id)].closed);
}

bool Controller::setClosed(std::int64_t curve, bool closed) {
  if (drag_) return false;
  return apply((closed ? "Close curve " : "Open curve ") + std::to_string(curve),
               [&](core::Document& d) { return core::setClosed(d, curve, closed); });
}

void Controller::toggleComb() {
  // The selection's curves, or every curve when nothing is selected.
  std::set<std::int64_t> ids;
  for (std::int64_t id : selection_)
    if (const auto at = core::findKnot(doc_, id)) ids.insert(doc_.curves[at->curve].id);
  if (ids.empty())
    for (const core::Curve& c : doc_.curves) ids.insert(c.id);
  if (ids.empty()) return;
  bool anyOff = false;
  for (const core::Curve& c : doc_.curves) anyOff = anyOff || (ids.count(c.id) && !c.comb.on);
  apply(anyOff ? "Comb on" : "Comb off", [&](core::Document& d) -> core::Result<core::EditReport> {
    core::EditReport r;
    for (core::Curve& c : d.curves)
      if (ids.count(c.id)) {
        c.comb.on = anyOff;
        r.curvesTouched.push_back(c.id);
      }
    return r;
  });
}

void Controller::nudge(const render::View& view, Vec2 direction, KeyMods m) {
  if (selection_.empty()) return;
  const double step = m.alt ? 1.0 / view.scale() : gridStep(view) * (m.shift ? 10.0 : 1.0);
  std::vector<core::PointMove> moves;
  for (std::int64_t id : selection_)
    if (const auto at = core::findKnot(doc_, id))
      moves.push_back({id, KnotPart::Point, doc_.curves[at->curve].knots[at->knot].p + step * direction});
  apply("Nudge " + knotsLabel(moves.size()), [&](core::Document& d) { return core::movePoints(d, moves); });
}

void Controller::stepSelection(int direction) {
  std::vector<std::int64_t> all;
  for (const core::Curve& c : doc_.curves)
    for (const core::Knot& k : c.knots) all.push_back(k.id);
  if (all.empty()) return;
  std::size_t at = direction > 0 ? all.size() - 1 : 0;  // Nothing selected: Tab starts at the first knot.
  if (selection_.size() == 1)
    if (auto it = std::find(all.begin(), all.end(), *selection_.begin()); it != all.end()) at = it - all.begin();
  const std::size_t next = (at + all.size() + (direction > 0 ? 1 : all.size() - 1)) % all.size();
  selection_ = {all[next]};
}

// ---- Curve settings and numeric entry ------------------------------------------------------------------------

std::vector<std::int64_t> Controller::targetCurves() const {
  std::set<std::int64_t> ids;
  for (std::int64_t id : selection_)
    if (const auto at = core::findKnot(doc_, id)) ids.insert(doc_.curves[at->curve].id);
  std::vector<std::int64_t> out;
  for (const core::Curve& c : doc_.curves)
    if (ids.empty() || ids.count(c.id)) out.push_back(c.id);
  return out;
}

bool Controller::editCurves(const std::string& label, const std::vector<std::int64_t>& ids,
                            const std::function<void(core::Curve&)>& change) {
  if (ids.empty()) return false;
  return apply(label, [&](core::Document& d) -> core::Result<core::EditReport> {
    core::EditReport r;
    for (core::Curve& c : d.curves) {
      if (std::find(ids.begin(), ids.end(), c.id) == ids.end()) continue;
      change(c);
      r.curvesTouched.push_back(c.id);
    }
    return r;
  });
}

void Controller::setCombScale(std::optional<double> scale) {
  editCurves(scale ? "Comb scale" : "Comb scale automatic", targetCurves(),
             [&](core::Curve& c) { c.comb.scale = scale; });
}

void Controller::lockCombScale() {
  std::optional<double> shared;
  for (const core::Curve& c : doc_.curves) {
    const core::BezierSpline2 s = core::toSpline(c);
    if (s.segments.empty()) continue;
    const double scale = core::autoCombScale(s, c.comb.density);
    if (std::isfinite(scale) && scale > 0.0) shared = shared ? std::min(*shared, scale) : scale;
  }
  if (!shared) {
    post("No curve has a curvature to scale a comb by", Severity::Warning);
    return;
  }
  std::vector<std::int64_t> all;
  for (const core::Curve& c : doc_.curves) all.push_back(c.id);
  editCurves("Comb scale locked for all curves", all, [&](core::Curve& c) { c.comb.scale = shared; });
}

void Controller::setCombDensity(int density) {
  if (density < 1) return;
  editCurves("Comb density " + std::to_string(density), targetCurves(),
             [&](core::Curve& c) { c.comb.density = density; });
}

bool Controller::movePoints(std::vector<core::PointMove> moves, const std::string& label) {
  if (moves.empty() || drag_) return false;
  return apply(label, [&](core::Document& d) { return core::movePoints(d, moves); });
}

bool Controller::setKnotT(std::int64_t knot, double t) {
  if (drag_) return false;
  return apply("Set t", [&](core::Document& d) { return core::setKnotT(d, knot, t); });
}

bool Controller::setInterval(std::int64_t knot, double delta) {
  if (drag_) return false;
  return apply("Set \u0394", [&](core::Document& d) { return core::setInterval(d, knot, delta); });
}

bool Controller::setCurveKind(std::int64_t curve, core::CurveKind kind) {
  return setCurvesKind({curve}, kind);
}

bool Controller::setInterpolation(std::int64_t curve, const core::InterpolationSettings& settings) {
  return editEachCurve("Set interpolation", "", {curve},
                       [&](core::Document& d, std::int64_t id) { return core::setInterpolation(d, id, settings); });
}

bool Controller::setCurvesKind(const std::vector<std::int64_t>& curves, core::CurveKind kind) {
  return editEachCurve("Set kind", core::name(kind), curves,
                       [&](core::Document& d, std::int64_t id) { return core::setKind(d, id, kind); });
}

std::vector<std::int64_t> Controller::interpolatedTargets() const {
  std::vector<std::int64_t> ids;
  for (std::int64_t id : targetCurves())
    if (const auto at = core::findCurve(doc_, id); at && doc_.curves[*at].kind == core::CurveKind::Interpolate)
      ids.push_back(id);
  return ids;
}

bool Controller::setParameterization(core::Parameterization p) {
  return editEachCurve("Set parameterization", core::name(p), interpolatedTargets(),
                       [&](core::Document& d, std::int64_t id) {
                         core::InterpolationSettings s = d.curves[*core::findCurve(d, id)].interpolation;
                         s.parameterization = p;
                         return core::setInterpolation(d, id, s);
                       });
}

bool Controller::setEndCondition(int end, core::EndCondition e) {
  return editEachCurve(end == 0 ? "Set start condition" : "Set end condition", core::name(e), interpolatedTargets(),
                       [&](core::Document& d, std::int64_t id) {
                         const core::Curve& c = d.curves[*core::findCurve(d, id)];
                         core::InterpolationSettings s = c.interpolation;
                         s.end[end] = e;
                         std::optional<Vec2>& tangent = end == 0 ? s.startTangent : s.endTangent;
                         if (e == core::EndCondition::Clamped && !tangent) tangent = ownEndTangent(c, end);
                         return core::setInterpolation(d, id, s);
                       });
}

}  // namespace continuum::app
