// The editing controller driven directly with plain events (no GL, no ImGui): scenarios of every gesture,
// checked against positions and rules computed here by hand (MATH.md §3-4), never against the controller's
// own output.
#include "app/controller.hpp"

#include <cmath>
#include <cstring>

#include <gtest/gtest.h>

#include "core/continuity.hpp"
#include "core/spline.hpp"

namespace continuum::app {
namespace {

using core::KnotMode;
using core::Vec2;

/// 100 px per unit, world origin at the centre of an 800x600 canvas at the window's origin.
render::View testView() {
  return render::View(render::ScreenRect{0, 0, 800, 600}, Vec2{0.0}, 100.0);
}

core::Knot knot(std::int64_t id, Vec2 p, Vec2 in, Vec2 out, double t, KnotMode mode) {
  core::Knot k;
  k.id = id;
  k.p = p;
  k.in = in;
  k.out = out;
  k.t = t;
  k.mode = mode;
  return k;
}

/// An open handles curve of 5 knots along a wave, all C1 with mirrored handles (equal intervals).
core::Document wave(KnotMode interior = KnotMode::C1) {
  core::Document d;
  core::Curve c;
  c.id = 1;
  const double h = 0.3;
  for (int i = 0; i < 5; ++i) {
    const Vec2 p{-2.0 + i, i % 2 == 0 ? -0.5 : 0.5};
    const KnotMode m = i == 0 || i == 4 ? KnotMode::C1 : interior;
    c.knots.push_back(knot(10 + i, p, p - Vec2{h, 0.0}, p + Vec2{h, 0.0}, i, m));
  }
  d.curves.push_back(c);
  return d;
}

/// Bitwise equality of every double of two documents' curves (== would let -0.0 equal 0.0).
bool sameBits(const core::Document& a, const core::Document& b) {
  if (a.curves.size() != b.curves.size()) return false;
  for (std::size_t i = 0; i < a.curves.size(); ++i) {
    const core::Curve &x = a.curves[i], &y = b.curves[i];
    if (!(x == y) || std::memcmp(&x.tClose, &y.tClose, sizeof(double)) != 0) return false;
    for (std::size_t j = 0; j < x.knots.size(); ++j) {
      const core::Knot &p = x.knots[j], &q = y.knots[j];
      const double u[] = {p.p.x, p.p.y, p.in.x, p.in.y, p.out.x, p.out.y, p.t};
      const double v[] = {q.p.x, q.p.y, q.in.x, q.in.y, q.out.x, q.out.y, q.t};
      if (std::memcmp(u, v, sizeof u) != 0) return false;
    }
  }
  return true;
}

class ControllerTest : public ::testing::Test {
 protected:
  void SetUp() override { c.setDocument(wave()); }

  Vec2 screenOf(Vec2 world) const { return view.toScreen(world); }
  const core::Knot& knotById(std::int64_t id) const {
    const auto at = core::findKnot(c.document(), id);
    EXPECT_TRUE(at.has_value()) << "knot " << id;
    return c.document().curves[at->curve].knots[at->knot];
  }
  void press(Vec2 screen, KeyMods mods = {}) {
    time += 1.0;  // Far apart: never a double-click unless a test says so.
    c.pointerDown(view, screen, Button::Left, mods, time);
  }
  void drag(Vec2 from, Vec2 to, KeyMods mods = {}) {
    press(from, mods);
    c.pointerMove(view, 0.5 * (from + to), mods);
    c.pointerMove(view, to, mods);
    c.pointerUp(view, to, Button::Left, mods);
  }
  void click(Vec2 at, KeyMods mods = {}) {
    press(at, mods);
    c.pointerUp(view, at, Button::Left, mods);
  }
  bool key(std::string_view name, KeyMods mods = {}) { return c.keyPressed(view, name, mods); }

  render::View view = testView();
  Controller c;
  double time = 0.0;
};

TEST_F(ControllerTest, DraggingAKnotPutsItExactlyUnderThePointerAndCarriesItsHandles) {
  const core::Knot before = knotById(12);
  const Vec2 to{431.25, 212.75};
  drag(screenOf(before.p), to);
  const core::Knot& after = knotById(12);
  EXPECT_EQ(after.p, view.toWorld(to));  // Bit for bit: the dragged point is exactly where it was put.
  const Vec2 offset = after.p - before.p;
  // A C¹ knot keeps its handles as they were, moved by the same offset (1e-15: one rounding of the sum).
  EXPECT_NEAR(after.in.x, before.in.x + offset.x, 1e-14);
  EXPECT_NEAR(after.out.y, before.out.y + offset.y, 1e-14);
  EXPECT_EQ(c.history().undoLabel(), "Move knot 12");
  EXPECT_TRUE(c.dirty());
}

TEST_F(ControllerTest, LeavingTheCanvasClearsTheHoverButNotADrag) {
  const Vec2 at = screenOf(knotById(12).p);
  c.pointerMove(view, at, {});
  EXPECT_EQ(c.hoveredKnot(), std::optional<std::int64_t>(12));
  c.pointerLeft();
  EXPECT_EQ(c.hoveredKnot(), std::nullopt) << "the hover ring stayed on a knot the pointer left";
  // During a drag the knot goes on following the pointer after it crossed a panel.
  press(at);
  c.pointerMove(view, at + Vec2{40.0, 0.0}, {});
  c.pointerLeft();
  c.pointerMove(view, at + Vec2{60.0, 10.0}, {});
  c.pointerUp(view, at + Vec2{60.0, 10.0}, Button::Left, {});
  EXPECT_EQ(knotById(12).p, view.toWorld(at + Vec2{60.0, 10.0}));
}

TEST_F(ControllerTest, UndoRestoresTheDocumentBitForBitAndRedoReappliesIt) {
  const core::Document original = c.document();
  drag(screenOf(knotById(13).p), {500.5, 100.5});
  const core::Document moved = c.document();
  ASSERT_FALSE(sameBits(original, moved));
  EXPECT_TRUE(key("Z", {.ctrl = true}));
  EXPECT_TRUE(sameBits(c.document(), original));
  EXPECT_FALSE(c.dirty());  // Back at the state that was opened: clean.
  EXPECT_TRUE(key("Z", {.shift = true, .ctrl = true}));
  EXPECT_TRUE(sameBits(c.document(), moved));
  EXPECT_TRUE(key("Z", {.ctrl = true}));
  EXPECT_TRUE(key("Y", {.ctrl = true}));
  EXPECT_TRUE(sameBits(c.document(), moved));
}

TEST_F(ControllerTest, EscapeDuringADragRestoresThePreDragDocumentBitForBit) {
  const core::Document original = c.document();
  press(screenOf(knotById(11).p));
  c.pointerMove(view, {300.5, 80.5}, {});
  c.pointerMove(view, {250.5, 60.5}, {});
  ASSERT_FALSE(sameBits(original, c.document()));
  EXPECT_TRUE(key("Escape"));
  EXPECT_TRUE(sameBits(c.document(), original));
  EXPECT_FALSE(c.dragging());
  c.pointerUp(view, {250.5, 60.5}, Button::Left, {});
  EXPECT_TRUE(sameBits(c.document(), original));
  EXPECT_FALSE(c.history().canUndo());  // A cancelled drag leaves no entry.
  // Esc then clears the selection.
  EXPECT_FALSE(c.selection().empty());
  EXPECT_TRUE(key("Escape"));
  EXPECT_TRUE(c.selection().empty());
  EXPECT_FALSE(key("Escape"));
}

TEST_F(ControllerTest, ClickSelectsShiftClickTogglesAndEmptyClickDeselects) {
  click(screenOf(knotById(10).p));
  EXPECT_EQ(c.selection(), (std::set<std::int64_t>{10}));
  click(screenOf(knotById(12).p), {.shift = true});
  EXPECT_EQ(c.selection(), (std::set<std::int64_t>{10, 12}));
  click(screenOf(knotById(10).p), {.shift = true});
  EXPECT_EQ(c.selection(), (std::set<std::int64_t>{12}));
  click({790.5, 590.5});
  EXPECT_TRUE(c.selection().empty());
  EXPECT_TRUE(key("A", {.ctrl = true}));
  EXPECT_EQ(c.selection().size(), 5u);
}

TEST_F(ControllerTest, BoxSelectionIsLiveAndTheSelectionMovesTogether) {
  // Knots 11 (x=-1, y=0.5) and 13 (x=1, y=0.5) lie in the box y in [0.2, 0.8], x in [-1.5, 1.5].
  const Vec2 a = screenOf({-1.5, 0.8}), b = screenOf({1.5, 0.2});
  press(a);
  c.pointerMove(view, 0.5 * (a + b), {});
  c.pointerMove(view, b, {});
  EXPECT_TRUE(c.box().has_value());
  EXPECT_EQ(c.selection(), (std::set<std::int64_t>{11, 13}));  // Before the release: live.
  c.pointerUp(view, b, Button::Left, {});
  EXPECT_FALSE(c.box().has_value());
  const Vec2 p11 = knotById(11).p, p13 = knotById(13).p;
  const Vec2 to = screenOf(p11) + Vec2{40.0, -30.0};
  drag(screenOf(p11), to);
  EXPECT_EQ(knotById(11).p, view.toWorld(to));
  const Vec2 offset = knotById(11).p - p11;
  EXPECT_NEAR(knotById(13).p.x, p13.x + offset.x, 1e-15);
  EXPECT_NEAR(knotById(13).p.y, p13.y + offset.y, 1e-15);
  EXPECT_EQ(c.history().undoLabel(), "Move 2 knots");
}

TEST_F(ControllerTest, ShiftConstrainsAKnotDragTo15DegreeSteps) {
  const Vec2 start = knotById(12).p;
  // 100 px right and 20 px up on screen is 11.3 degrees: constrained to 15 degrees, same length.
  drag(screenOf(start), screenOf(start) + Vec2{100.0, -20.0}, {.shift = true});
  const Vec2 d = knotById(12).p - start;
  EXPECT_NEAR(std::atan2(d.y, d.x) * 180.0 / 3.141592653589793, 15.0, 1e-9);
  EXPECT_NEAR(std::hypot(d.x, d.y), std::hypot(1.0, 0.2), 1e-12);
}

TEST_F(ControllerTest, DraggingAHandleOfAC1KnotKeepsTheOppositeHandleByTheIntervalRatio) {
  // Make the intervals unequal first: t of knot 12 from 2 to 2.5 (Δ⁻ = 1.5, Δ⁺ = 0.5).
  core::Document d = wave();
  d.curves[0].knots[2].t = 2.5;
  d.curves[0].knots[2].in = d.curves[0].knots[2].p - Vec2{0.45, 0.0};
  d.curves[0].knots[2].out = d.curves[0].knots[2].p + Vec2{0.15, 0.0};
  c.setDocument(d);
  const core::Knot k = knotById(12);
  const Vec2 to = screenOf(k.out) + Vec2{10.0, -25.0};
  drag(screenOf(k.out), to);
  const core::Knot& after = knotById(12);
  EXPECT_EQ(after.out, view.toWorld(to));
  // MATH.md §3: (k - in)/Δ⁻ = (out - k)/Δ⁺.
  const Vec2 vIn = (after.p - after.in) / 1.5, vOut = (after.out - after.p) / 0.5;
  EXPECT_NEAR(vIn.x, vOut.x, 1e-12);
  EXPECT_NEAR(vIn.y, vOut.y, 1e-12);
  EXPECT_EQ(c.history().undoLabel(), "Move handle of knot 12");
}

TEST_F(ControllerTest, AltDragOfAHandleMakesItsKnotC0AsOneUndoStep) {
  const core::Document original = c.document();
  const core::Knot k = knotById(12);
  const Vec2 to = screenOf(k.out) + Vec2{0.0, -60.0};
  drag(screenOf(k.out), to, {.alt = true});
  EXPECT_EQ(knotById(12).mode, KnotMode::C0);
  EXPECT_EQ(knotById(12).out, view.toWorld(to));
  EXPECT_EQ(knotById(12).in, k.in);  // Free: the other handle stays.
  EXPECT_TRUE(key("Z", {.ctrl = true}));
  EXPECT_TRUE(sameBits(c.document(), original));
  EXPECT_FALSE(c.history().canUndo());
}

TEST_F(ControllerTest, KnotsWinOverHandlesAndHandlesOverCurves) {
  // A handle 2 px from its knot: pressing between them picks the knot.
  core::Document d = wave();
  d.curves[0].knots[2].out = d.curves[0].knots[2].p + Vec2{0.02, 0.0};
  c.setDocument(d);
  const Hit onKnot = c.hitTest(view, screenOf(d.curves[0].knots[2].p) + Vec2{1.5, 0.0});
  EXPECT_EQ(onKnot.kind, Hit::Kind::Knot);
  EXPECT_EQ(onKnot.knot, 12);
  const Hit onHandle = c.hitTest(view, screenOf(d.curves[0].knots[1].out));
  EXPECT_EQ(onHandle.kind, Hit::Kind::Handle);
  EXPECT_EQ(onHandle.part, core::KnotPart::Out);
  const core::BezierSpline2 s = core::toSpline(d.curves[0]);
  const Hit onCurve = c.hitTest(view, screenOf(core::evaluate(s, 0.5)));
  EXPECT_EQ(onCurve.kind, Hit::Kind::Curve);
  EXPECT_EQ(onCurve.segment, 0);
  EXPECT_NEAR(onCurve.u, 0.5, 1e-3);
  EXPECT_EQ(c.hitTest(view, {5.5, 5.5}).kind, Hit::Kind::None);
}

TEST_F(ControllerTest, DoubleClickOnTheCurveInsertsAKnotWithoutChangingTheShape) {
  const core::BezierSpline2 before = core::toSpline(c.document().curves[0]);
  const Vec2 at = screenOf(core::evaluate(before, 1.37));
  c.pointerDown(view, at, Button::Left, {}, 10.0);
  c.pointerUp(view, at, Button::Left, {});
  c.pointerDown(view, at, Button::Left, {}, 10.2);
  c.pointerUp(view, at, Button::Left, {});
  ASSERT_EQ(c.document().curves[0].knots.size(), 6u);
  const core::BezierSpline2 after = core::toSpline(c.document().curves[0]);
  // The same curve at every global t (MATH.md §4: Δ splits into uΔ and (1 − u)Δ), to 1e-12 of the extent.
  double worst = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double t = 4.0 * i / 1000.0;
    const Vec2 d = core::evaluate(after, t) - core::evaluate(before, t);
    worst = std::max(worst, std::hypot(d.x, d.y));
  }
  EXPECT_LT(worst, 1e-12 * 4.0) << "worst deviation " << worst;
  EXPECT_EQ(c.selection().size(), 1u);
  EXPECT_EQ(c.history().undoLabel(), "Insert knot");
}

TEST_F(ControllerTest, DeleteRemovesTheSelectedKnotsAndTheNeighboursKeepTheirModes) {
  click(screenOf(knotById(12).p));
  EXPECT_TRUE(key("Delete"));
  const core::Curve& curve = c.document().curves[0];
  ASSERT_EQ(curve.knots.size(), 4u);
  EXPECT_FALSE(core::findKnot(c.document(), 12).has_value());
  EXPECT_EQ(knotById(11).mode, KnotMode::C1);
  EXPECT_EQ(knotById(13).mode, KnotMode::C1);
  EXPECT_TRUE(c.selection().empty());
  EXPECT_TRUE(key("Z", {.ctrl = true}));
  EXPECT_EQ(c.document().curves[0].knots.size(), 5u);
}

TEST_F(ControllerTest, ModeKeysSetTheModeOfTheSelectionAndTheClassifierAgrees) {
  EXPECT_TRUE(key("A", {.ctrl = true}));
  EXPECT_TRUE(key("G", {.shift = true}));
  for (const core::Knot& k : c.document().curves[0].knots) EXPECT_EQ(k.mode, KnotMode::G2) << "knot " << k.id;
  EXPECT_EQ(c.history().undoLabel(), "Set mode G\u00b2 on 5 knots");
  const std::vector<StatusLine> lines = c.takeStatus();
  bool degraded = false;
  for (const StatusLine& l : lines) degraded = degraded || l.severity == Severity::Warning;
  if (!degraded) {
    for (const core::JointReport& r : core::classifyJoints(core::toSpline(c.document().curves[0])))
      EXPECT_GE(r.G, 2) << "joint " << r.index;
  }
  EXPECT_TRUE(key("C", {.shift = true}));
  for (const core::Knot& k : c.document().curves[0].knots) EXPECT_EQ(k.mode, KnotMode::C0);
}

TEST_F(ControllerTest, AC2RunDragSatisfiesTheC2ConditionsAtEveryJointOfTheRun) {
  c.setDocument(wave(KnotMode::C2));
  const Vec2 to = screenOf(knotById(12).p) + Vec2{17.0, -44.0};
  drag(screenOf(knotById(12).p), to);
  const core::Curve& curve = c.document().curves[0];
  EXPECT_EQ(curve.knots[2].p, view.toWorld(to));
  // MATH.md §3 at each C² knot j (unit intervals here): C¹ (k - in = out - k) and the A-frame d⁻ = d⁺ with
  // d⁻ = in + (in - out_{j-1}), d⁺ = out - (in_{j+1} - out).
  for (int j = 1; j <= 3; ++j) {
    const core::Knot &k = curve.knots[j], &prev = curve.knots[j - 1], &next = curve.knots[j + 1];
    const Vec2 c1 = (k.p - k.in) - (k.out - k.p);
    const Vec2 dMinus = k.in + (k.in - prev.out), dPlus = k.out - (next.in - k.out);
    EXPECT_NEAR(std::hypot(c1.x, c1.y), 0.0, 1e-12) << "knot " << k.id;
    EXPECT_NEAR(std::hypot(dMinus.x - dPlus.x, dMinus.y - dPlus.y), 0.0, 1e-12) << "knot " << k.id;
  }
  // The run is clamped by the handles of the C¹ ends, which did not move.
  EXPECT_EQ(curve.knots[0].out, wave().curves[0].knots[0].out);
  EXPECT_EQ(curve.knots[4].in, wave().curves[0].knots[4].in);
}

TEST_F(ControllerTest, BreakCutsTheCurveAndJoinMergesItBack) {
  click(screenOf(knotById(12).p));
  EXPECT_TRUE(key("B", {.shift = true}));
  ASSERT_EQ(c.document().curves.size(), 2u);
  EXPECT_EQ(c.document().curves[0].knots.size(), 3u);
  EXPECT_EQ(c.document().curves[1].knots.size(), 3u);
  EXPECT_EQ(c.document().curves[0].knots.back().p, c.document().curves[1].knots.front().p);
  // Join the two ends that met.
  c.select({c.document().curves[0].knots.back().id, c.document().curves[1].knots.front().id});
  EXPECT_TRUE(key("J", {.shift = true}));
  ASSERT_EQ(c.document().curves.size(), 1u);
  EXPECT_EQ(c.document().curves[0].knots.size(), 5u);
  // Undo twice: the original document.
  EXPECT_TRUE(key("Z", {.ctrl = true}));
  EXPECT_TRUE(key("Z", {.ctrl = true}));
  EXPECT_TRUE(sameBits(c.document(), wave()));
}

TEST_F(ControllerTest, AltCClosesAndOpensTheCurve) {
  click(screenOf(knotById(10).p));
  EXPECT_TRUE(key("C", {.alt = true}));
  EXPECT_TRUE(c.document().curves[0].closed);
  EXPECT_GT(c.document().curves[0].tClose, c.document().curves[0].knots.back().t);
  EXPECT_TRUE(key("C", {.alt = true}));
  EXPECT_FALSE(c.document().curves[0].closed);
}

TEST_F(ControllerTest, ThePenAppendsC0KnotsOnClickAndC1KnotsOnClickDrag) {
  c.setDocument(core::Document{});
  EXPECT_TRUE(key("P"));
  EXPECT_EQ(c.tool(), Tool::Pen);
  const Vec2 a{0.0, 0.0}, b{1.0, 0.0}, h{1.0, 0.5}, e{2.0, 1.0};
  click(screenOf(a));
  EXPECT_TRUE(c.document().curves.empty());  // One knot is not a curve yet.
  drag(screenOf(b), screenOf(h));            // Click-drag: a C¹ knot with mirrored handles.
  ASSERT_EQ(c.document().curves.size(), 1u);
  click(screenOf(e));
  EXPECT_TRUE(key("Enter"));
  const core::Curve& curve = c.document().curves[0];
  ASSERT_EQ(curve.knots.size(), 3u);
  EXPECT_EQ(curve.knots[0].mode, KnotMode::C0);
  EXPECT_EQ(curve.knots[1].mode, KnotMode::C1);
  EXPECT_EQ(curve.knots[2].mode, KnotMode::C0);
  // t = t_prev + chord.
  EXPECT_DOUBLE_EQ(curve.knots[1].t - curve.knots[0].t, 1.0);
  EXPECT_DOUBLE_EQ(curve.knots[2].t - curve.knots[1].t, std::hypot(1.0, 1.0));
  // The in handle is the mirror of the dragged one.
  const Vec2 hw = view.toWorld(screenOf(h));
  EXPECT_NEAR(curve.knots[1].in.x, 2.0 * b.x - hw.x, 1e-12);
  EXPECT_NEAR(curve.knots[1].in.y, 2.0 * b.y - hw.y, 1e-12);
  // C¹ holds at the knot with the intervals' ratio (MATH.md §3).
  const core::JointReport r = core::classifyJoints(core::toSpline(curve))[0];
  EXPECT_GE(r.C, 1);
  EXPECT_EQ(c.penCurve(), std::nullopt);
}

TEST_F(ControllerTest, ThePenClosesThePathOnItsFirstKnot) {
  c.setDocument(core::Document{});
  key("P");
  for (Vec2 p : {Vec2{0, 0}, Vec2{1, 0}, Vec2{1, 1}}) click(screenOf(p));
  click(screenOf({0, 0}));
  ASSERT_EQ(c.document().curves.size(), 1u);
  EXPECT_TRUE(c.document().curves[0].closed);
  EXPECT_EQ(c.document().curves[0].knots.size(), 3u);
}

TEST_F(ControllerTest, NudgeMovesTheSelectionByGridStepsOrOnePixel) {
  click(screenOf(knotById(12).p));
  const Vec2 p = knotById(12).p;
  const double step = Controller::gridStep(view);
  EXPECT_DOUBLE_EQ(step, 0.5);  // 25 px at 100 px per unit: 0.25 rounds up to 0.5 (1, 2, 5 steps).
  key("Right");
  EXPECT_DOUBLE_EQ(knotById(12).p.x, p.x + step);
  key("Up", {.shift = true});
  EXPECT_DOUBLE_EQ(knotById(12).p.y, p.y + 10 * step);
  key("Left", {.alt = true});
  EXPECT_DOUBLE_EQ(knotById(12).p.x, p.x + step - 0.01);
}

TEST_F(ControllerTest, DraggingAKnotOfAnInterpolateCurveReinterpolatesIt) {
  core::Document d;
  core::Curve curve;
  curve.id = 1;
  curve.kind = core::CurveKind::Interpolate;
  for (int i = 0; i < 7; ++i) {
    const Vec2 p{-1.5 + 0.5 * i, 0.4 * std::sin(i)};
    curve.knots.push_back(knot(10 + i, p, p, p, i, KnotMode::C2));
  }
  d.curves.push_back(curve);
  ASSERT_TRUE(core::deriveInterpolation(d.curves[0]).ok());
  c.setDocument(d);
  const Vec2 to = screenOf(knotById(13).p) + Vec2{12.0, 30.0};
  drag(screenOf(knotById(13).p), to);
  // The result equals a full re-interpolation of the moved knots (to 1e-12 of the extent).
  core::Curve expected = c.document().curves[0];
  ASSERT_TRUE(core::deriveInterpolation(expected).ok());
  const core::Curve& got = c.document().curves[0];
  EXPECT_EQ(got.knots[3].p, view.toWorld(to));
  for (std::size_t i = 0; i < got.knots.size(); ++i) {
    EXPECT_NEAR(got.knots[i].t, expected.knots[i].t, 1e-12) << i;
    EXPECT_NEAR(std::hypot(got.knots[i].out.x - expected.knots[i].out.x, got.knots[i].out.y - expected.knots[i].out.y),
                0.0, 3e-12)
        << i;
    EXPECT_NEAR(std::hypot(got.knots[i].in.x - expected.knots[i].in.x, got.knots[i].in.y - expected.knots[i].in.y), 0.0,
                3e-12)
        << i;
  }
  // Derived handles are not draggable.
  EXPECT_NE(c.hitTest(view, screenOf(got.knots[3].out)).kind, Hit::Kind::Handle);
}

TEST_F(ControllerTest, AClampedEndTangentOfAnInterpolateCurveIsADraggableHandle) {
  core::Document d;
  core::Curve curve;
  curve.id = 1;
  curve.kind = core::CurveKind::Interpolate;
  curve.interpolation.end[0] = core::EndCondition::Clamped;
  curve.interpolation.startTangent = Vec2{1.0, 0.0};
  for (int i = 0; i < 5; ++i) {
    const Vec2 p{-2.0 + i, 0.3 * (i % 2)};
    curve.knots.push_back(knot(10 + i, p, p, p, i, KnotMode::C2));
  }
  d.curves.push_back(curve);
  ASSERT_TRUE(core::deriveInterpolation(d.curves[0]).ok());
  c.setDocument(d);
  const core::Knot first = c.document().curves[0].knots[0];
  const Hit hit = c.hitTest(view, screenOf(first.out));
  ASSERT_EQ(hit.kind, Hit::Kind::Handle);
  const Vec2 to = screenOf(first.out) + Vec2{10.0, -40.0};
  drag(screenOf(first.out), to);
  const core::Curve& got = c.document().curves[0];
  EXPECT_EQ(got.knots[0].out, view.toWorld(to));
  // The tangent is 3 (out − k) / Δ (MATH.md §5, Bezier form), and the curve is the interpolation with it.
  const double delta = got.knots[1].t - got.knots[0].t;
  ASSERT_TRUE(got.interpolation.startTangent.has_value());
  const Vec2 expectedTangent = 3.0 * (view.toWorld(to) - got.knots[0].p) / delta;
  EXPECT_NEAR(got.interpolation.startTangent->x, expectedTangent.x, 1e-12);
  EXPECT_NEAR(got.interpolation.startTangent->y, expectedTangent.y, 1e-12);
  core::Curve expected = got;
  ASSERT_TRUE(core::deriveInterpolation(expected).ok());
  for (std::size_t i = 1; i < got.knots.size(); ++i)
    EXPECT_NEAR(std::hypot(got.knots[i].in.x - expected.knots[i].in.x, got.knots[i].in.y - expected.knots[i].in.y), 0.0,
                1e-12);
  EXPECT_TRUE(key("Z", {.ctrl = true}));
  EXPECT_EQ(c.document().curves[0], d.curves[0]);
}

// The Curve menu's settings on several curves: one undo entry for all, naming how many curves changed; a
// setting only interpolate curves have leaves a handles curve alone (and out of the count).
TEST_F(ControllerTest, CurveSettingsOnSeveralCurvesAreOneUndoStep) {
  core::Document d = wave();
  for (std::int64_t id : {2, 3}) {
    core::Curve curve = d.curves[0];
    curve.id = id;
    for (core::Knot& k : curve.knots) {
      k.id += 10 * id;
      k.p.y += id;
    }
    d.curves.push_back(curve);
  }
  c.setDocument(d);
  ASSERT_TRUE(c.setCurvesKind({2, 3}, core::CurveKind::Interpolate));
  EXPECT_EQ(c.history().size(), 1u);
  EXPECT_EQ(c.history().undoLabel(), "Set kind of 2 curves to interpolate");
  const core::Document interpolated = c.document();
  c.select({10, 30, 40});  // Knots of all three curves: curve 1 is a handles curve.
  ASSERT_TRUE(c.setParameterization(core::Parameterization::Centripetal));
  EXPECT_EQ(c.history().size(), 2u);
  EXPECT_EQ(c.history().undoLabel(), "Set parameterization of 2 curves to centripetal");
  EXPECT_EQ(c.document().curves[0], interpolated.curves[0]);
  for (int i : {1, 2}) {
    EXPECT_EQ(c.document().curves[i].interpolation.parameterization, core::Parameterization::Centripetal);
    EXPECT_NE(c.document().curves[i].knots, interpolated.curves[i].knots);  // Re-derived: the handles moved.
  }
  ASSERT_TRUE(c.setEndCondition(1, core::EndCondition::Bessel));
  EXPECT_EQ(c.history().undoLabel(), "Set end condition of 2 curves to bessel");
  // Two undos: both curves as they were, bit for bit.
  c.undo();
  c.undo();
  EXPECT_TRUE(sameBits(c.document(), interpolated));
  EXPECT_EQ(c.history().position(), 1u);
  // One curve: named by its id.
  c.select({30});
  ASSERT_TRUE(c.setParameterization(core::Parameterization::Foley));
  EXPECT_EQ(c.history().undoLabel(), "Set parameterization of curve 2 to foley");
  // Only handles curves targeted: nothing to change, nothing recorded.
  c.select({10});
  const std::size_t entries = c.history().size();
  EXPECT_FALSE(c.setParameterization(core::Parameterization::Affine));
  EXPECT_EQ(c.history().size(), entries);
}

TEST_F(ControllerTest, ARightClickOnAKnotSelectsItAndAsksForTheModeMenu) {
  c.pointerDown(view, screenOf(knotById(13).p), Button::Right, {}, 1.0);
  EXPECT_EQ(c.selection(), (std::set<std::int64_t>{13}));
  EXPECT_TRUE(c.takeModeMenuRequest());
  EXPECT_FALSE(c.takeModeMenuRequest());
  c.pointerDown(view, {5.5, 5.5}, Button::Right, {}, 2.0);  // Empty canvas: no menu.
  EXPECT_FALSE(c.takeModeMenuRequest());
  EXPECT_TRUE(key("V"));
  EXPECT_TRUE(c.takeModeMenuRequest());
}

}  // namespace
}  // namespace continuum::app
