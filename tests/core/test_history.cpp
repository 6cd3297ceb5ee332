// Tests of the undo history (core/history.hpp). Documents are built and changed by hand here; every
// expectation is a copy of the document taken before or after the change, compared bit for bit (the doubles
// by their bits, so -0.0 and 0.0 differ), or a count worked out by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "core/document.hpp"
#include "core/history.hpp"

namespace continuum::core {
namespace {

// ---- Building and comparing documents -------------------------------------------------------------------

Knot knotAt(std::int64_t id, double x, double y, double t) {
  return Knot{.id = id, .p = {x, y}, .in = {x - 0.25, y}, .out = {x + 0.25, y}, .t = t, .mode = KnotMode::C1};
}

/// A curve `id` of `n` knots with ids id + 1 ... id + n along y = row.
Curve lineCurve(std::int64_t id, int n, double row) {
  Curve c;
  c.id = id;
  for (int i = 0; i < n; ++i) c.knots.push_back(knotAt(id + 1 + i, i, row, i));
  return c;
}

/// Three curves: 10 (3 knots), 20 (4 knots), 30 (2 knots, closed is not possible with 2, so open).
Document threeCurves() {
  Document d;
  d.view = WorldRect{-4, -3, 4, 3};
  d.curves = {lineCurve(10, 3, 0), lineCurve(20, 4, 1), lineCurve(30, 2, 2)};
  d.curves[1].style.color = "#ff8800";
  d.curves[1].interpolation.startTangent = Vec2{1, 0};
  d.curves[2].comb.scale = 0.5;
  return d;
}

// Every double of a document, in a fixed order, so that two documents can be compared with memcmp.
void appendDoubles(std::vector<double>& out, const Curve& c) {
  for (const Knot& k : c.knots) {
    for (double v : {k.p.x, k.p.y, k.in.x, k.in.y, k.out.x, k.out.y, k.t}) out.push_back(v);
  }
  out.push_back(c.tClose);
  out.push_back(c.style.width);
  for (const auto& v : {c.interpolation.startTangent, c.interpolation.endTangent}) {
    if (v) {
      out.push_back(v->x);
      out.push_back(v->y);
    }
  }
  if (c.comb.scale) out.push_back(*c.comb.scale);
}

std::vector<double> doublesOf(const std::vector<Curve>& curves) {
  std::vector<double> out;
  for (const Curve& c : curves) appendDoubles(out, c);
  return out;
}

/// The same curves, bit for bit: equal by operator== and the same bits in every double.
bool sameCurves(const std::vector<Curve>& a, const std::vector<Curve>& b) {
  if (a != b) return false;
  const std::vector<double> x = doublesOf(a), y = doublesOf(b);
  // memcmp must not be given the null data() of an empty vector.
  return x.size() == y.size() && (x.empty() || std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0);
}

bool sameView(const WorldRect& a, const WorldRect& b) {
  const double x[] = {a.x0, a.y0, a.x1, a.y1};
  const double y[] = {b.x0, b.y0, b.x1, b.y1};
  return std::memcmp(x, y, sizeof x) == 0;
}

bool sameDocument(const Document& a, const Document& b) {
  return sameView(a.view, b.view) && a.caption == b.caption && sameCurves(a.curves, b.curves);
}

Curve* curveById(Document& d, std::int64_t id) {
  for (Curve& c : d.curves) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

std::vector<std::int64_t> ids(std::initializer_list<std::int64_t> l) {
  return l;
}

// ---- Empty changes --------------------------------------------------------------------------------------

TEST(History, NewHistoryIsEmptyAndClean) {
  History h;
  EXPECT_FALSE(h.canUndo());
  EXPECT_FALSE(h.canRedo());
  EXPECT_FALSE(h.dirty());
  EXPECT_EQ(h.size(), 0u);
  EXPECT_EQ(h.bytes(), 0u);
  EXPECT_EQ(h.undoLabel(), "");
  EXPECT_EQ(h.redoLabel(), "");
  Document d = threeCurves();
  const Document copy = d;
  EXPECT_FALSE(h.undo(d));
  EXPECT_FALSE(h.redo(d));
  EXPECT_TRUE(sameDocument(d, copy));
}

TEST(History, AnEmptyChangeRecordsNothing) {
  History h;
  const Document d = threeCurves();
  EXPECT_FALSE(h.record("Nothing", d, d, ids({10, 20, 30})));
  EXPECT_FALSE(h.record("Nothing", d, d, {}));
  Document panned = d;  // the view is not part of history
  panned.view = WorldRect{0, 0, 1, 1};
  EXPECT_FALSE(h.record("Pan", d, panned, ids({10})));
  EXPECT_FALSE(h.record("Absent", d, d, ids({999})));  // an id on neither side
  EXPECT_EQ(h.size(), 0u);
  EXPECT_EQ(h.bytes(), 0u);
  EXPECT_FALSE(h.canUndo());
  EXPECT_FALSE(h.dirty());
}

TEST(History, TheCaptionIsNotPartOfHistory) {
  // The caption says what a document shows; no edit changes it, so undo and redo leave it as it stands.
  History h;
  Document before = threeCurves();
  before.caption = "three lines";
  Document recaptioned = before;
  recaptioned.caption = "another caption";
  EXPECT_FALSE(h.record("Caption", before, recaptioned, ids({10})));
  Document after = before;
  after.curves[0].knots[1].p.y = 0.5;
  ASSERT_TRUE(h.record("Move knot 12", before, after, ids({10})));
  Document d = after;
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, before));
  d.caption = "changed between undo and redo";
  ASSERT_TRUE(h.redo(d));
  EXPECT_TRUE(sameCurves(d.curves, after.curves));
  EXPECT_EQ(d.caption, "changed between undo and redo");
}

TEST(History, TheOverlaysAreNotPartOfHistory) {
  // The cursor and the overlay toggles are not part of any curve: moving the cursor records nothing, and undo
  // and redo leave the overlays as they stand, like the view.
  History h;
  const Document before = threeCurves();
  Document cursor = before;
  cursor.overlays.curve = 10;
  cursor.overlays.t = 0.75;
  cursor.overlays.particle = true;
  EXPECT_FALSE(h.record("Cursor", before, cursor, ids({10})));
  Document after = cursor;
  after.curves[0].knots[1].p.y = 0.5;
  ASSERT_TRUE(h.record("Move knot 12", cursor, after, ids({10})));
  Document d = after;
  d.overlays.t = 0.25;
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameCurves(d.curves, before.curves));
  EXPECT_EQ(d.overlays.t, 0.25);
  EXPECT_TRUE(d.overlays.particle);
  ASSERT_TRUE(h.redo(d));
  EXPECT_TRUE(sameCurves(d.curves, after.curves));
  EXPECT_EQ(d.overlays.t, 0.25);
}

TEST(History, ASignOfZeroIsAChange) {
  History h;
  Document before = threeCurves();
  Document after = before;
  after.curves[0].knots[0].p.x = -0.0;  // == 0.0, but other bits
  ASSERT_TRUE(after == before);
  EXPECT_TRUE(h.record("Move knot 11", before, after, ids({10})));
  Document d = after;
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, before));
  EXPECT_FALSE(std::signbit(d.curves[0].knots[0].p.x));
  ASSERT_TRUE(h.redo(d));
  EXPECT_TRUE(sameDocument(d, after));
  EXPECT_TRUE(std::signbit(d.curves[0].knots[0].p.x));
}

// ---- Undo and redo of each kind of change ---------------------------------------------------------------

TEST(History, MoveKnotUndoesAndRedoesBitExactly) {
  History h;
  const Document before = threeCurves();
  Document d = before;
  Knot& k = d.curves[1].knots[2];
  k.p = {0.1 + 0.2, -0.0};  // 0.30000000000000004
  k.in = {std::nextafter(1.0, 2.0), 5e-324};
  k.out = {-1e300, 3};
  const Document after = d;
  ASSERT_TRUE(h.record("Move knot 23", before, after, ids({20})));
  EXPECT_EQ(h.size(), 1u);
  EXPECT_TRUE(h.canUndo());
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.undoLabel(), "Move knot 23");
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, before));
  EXPECT_FALSE(h.canUndo());
  EXPECT_TRUE(h.canRedo());
  EXPECT_EQ(h.redoLabel(), "Move knot 23");
  ASSERT_TRUE(h.redo(d));
  EXPECT_TRUE(sameDocument(d, after));
  const double x = d.curves[1].knots[2].p.x;
  EXPECT_EQ(std::bit_cast<std::uint64_t>(x), std::bit_cast<std::uint64_t>(0.1 + 0.2));
}

TEST(History, UndoAndRedoKeepTheView) {
  History h;
  const Document before = threeCurves();
  Document d = before;
  d.curves[0].style.width = 7;
  const Document after = d;
  ASSERT_TRUE(h.record("Set width", before, after, ids({10})));
  d.view = WorldRect{100, 200, 300, 400};  // panned after the edit
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameCurves(d.curves, before.curves));
  EXPECT_TRUE(sameView(d.view, WorldRect{100, 200, 300, 400}));
  d.view = WorldRect{-9, -9, 9, 9};
  ASSERT_TRUE(h.redo(d));
  EXPECT_TRUE(sameCurves(d.curves, after.curves));
  EXPECT_TRUE(sameView(d.view, WorldRect{-9, -9, 9, 9}));
}

TEST(History, AddedAndRemovedCurvesAreFoundWithoutBeingTouched) {
  History h;
  const Document s0 = threeCurves();
  Document d = s0;
  d.curves.insert(d.curves.begin() + 1, lineCurve(40, 5, 3));  // added in the middle
  const Document s1 = d;
  ASSERT_TRUE(h.record("Add curve", s0, s1, {}));
  d.curves.erase(d.curves.begin());  // curve 10 removed
  const Document s2 = d;
  ASSERT_TRUE(h.record("Delete curve", s1, s2, {}));
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, s1));
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, s0));
  ASSERT_TRUE(h.redo(d));
  EXPECT_TRUE(sameDocument(d, s1));
  ASSERT_TRUE(h.redo(d));
  EXPECT_TRUE(sameDocument(d, s2));
}

TEST(History, ReorderRoundTrips) {
  History h;
  const Document before = threeCurves();
  Document d = before;
  std::rotate(d.curves.begin(), d.curves.begin() + 1, d.curves.end());  // 20 30 10: 10 brought to the top
  const Document after = d;
  ASSERT_TRUE(h.record("Bring to front", before, after, {}));
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, before));
  EXPECT_EQ(d.curves[0].id, 10);
  ASSERT_TRUE(h.redo(d));
  EXPECT_TRUE(sameDocument(d, after));
  EXPECT_EQ(d.curves[2].id, 10);
}

TEST(History, BreakAndJoinRoundTrip) {
  History h;
  const Document s0 = threeCurves();
  Document d = s0;
  // Break curve 20 (knots 21 22 23 24) at knot 22: 20 keeps 21 22, a new curve 50 gets a copy 51 of 22, then
  // 23 24, and is drawn right after 20.
  Curve& c = *curveById(d, 20);
  Curve tail;
  tail.id = 50;
  tail.style = c.style;
  tail.knots.assign(c.knots.begin() + 1, c.knots.end());
  tail.knots[0].id = 51;
  tail.knots[0].mode = KnotMode::C0;
  c.knots.resize(2);
  c.knots[1].mode = KnotMode::C0;
  d.curves.insert(d.curves.begin() + 2, tail);
  const Document s1 = d;
  ASSERT_TRUE(h.record("Break at knot 22", s0, s1, ids({20, 50})));

  // Join 30 onto the end of 10: 10 gets 30's knots, 30 goes.
  Curve& a = *curveById(d, 10);
  const Curve b = *curveById(d, 30);
  a.knots.insert(a.knots.end(), b.knots.begin(), b.knots.end());
  for (std::size_t i = 0; i < a.knots.size(); ++i) a.knots[i].t = static_cast<double>(i);
  std::erase_if(d.curves, [](const Curve& x) { return x.id == 30; });
  const Document s2 = d;
  ASSERT_TRUE(h.record("Join curves 10 and 30", s1, s2, ids({10, 30})));

  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, s1));
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, s0));
  ASSERT_TRUE(h.redo(d));
  EXPECT_TRUE(sameDocument(d, s1));
  ASSERT_TRUE(h.redo(d));
  EXPECT_TRUE(sameDocument(d, s2));
}

TEST(History, OnlyTheTouchedCurvesAreStored) {
  History h;
  Document before = threeCurves();
  before.curves.push_back(lineCurve(1000, 2000, 5));  // a large curve no change touches
  Document d = before;
  d.curves[0].knots[1].p.y = 0.5;
  const Document after = d;
  ASSERT_TRUE(h.record("Move knot 12", before, after, ids({10})));
  // Two copies of curve 10 (3 knots) and four ids of order: far below one copy of the large curve.
  EXPECT_GE(h.bytes(), 2 * 3 * sizeof(Knot));
  EXPECT_LT(h.bytes(), 2000 * sizeof(Knot));
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, before));
}

TEST(History, ANewRecordClearsTheRedoEntries) {
  History h;
  const Document s0 = threeCurves();
  Document d = s0;
  d.curves[0].knots[0].p.x = 1;
  const Document s1 = d;
  ASSERT_TRUE(h.record("A", s0, s1, ids({10})));
  d.curves[0].knots[0].p.x = 2;
  const Document s2 = d;
  ASSERT_TRUE(h.record("B", s1, s2, ids({10})));
  ASSERT_TRUE(h.undo(d));
  ASSERT_TRUE(h.canRedo());
  d.curves[1].knots[0].p.x = 3;
  const Document s3 = d;
  ASSERT_TRUE(h.record("C", s1, s3, ids({20})));
  EXPECT_FALSE(h.canRedo());
  EXPECT_EQ(h.size(), 2u);
  EXPECT_EQ(h.labels(), (std::vector<std::string>{"A", "C"}));
  EXPECT_EQ(h.position(), 2u);
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, s1));
  EXPECT_EQ(h.position(), 1u);
  EXPECT_EQ(h.undoLabel(), "A");
  EXPECT_EQ(h.redoLabel(), "C");
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, s0));
}

TEST(History, UndoOnAForeignDocumentChangesNothing) {
  History h;
  const Document before = threeCurves();
  Document d = before;
  d.curves.erase(d.curves.begin() + 1);  // delete curve 20
  ASSERT_TRUE(h.record("Delete curve", before, d, {}));
  Document other;  // curves 10 and 30 are not in it
  other.curves = {lineCurve(70, 2, 0)};
  const Document copy = other;
  EXPECT_FALSE(h.undo(other));
  EXPECT_TRUE(sameDocument(other, copy));
  EXPECT_TRUE(h.canUndo());  // still there for the right document
  ASSERT_TRUE(h.undo(d));
  EXPECT_TRUE(sameDocument(d, before));
}

// ---- The saved state ------------------------------------------------------------------------------------

/// Records `n` moves of knot 11 to x = 1, 2, ..., n on a fresh copy of threeCurves(); snapshots[i] is the
/// document after i of them.
struct Moves {
  std::vector<Document> snapshots;
  Document d;
};

Moves recordMoves(History& h, int n, int from = 1) {
  Moves m;
  m.d = threeCurves();
  m.snapshots.push_back(m.d);
  for (int i = 0; i < n; ++i) {
    const Document before = m.d;
    m.d.curves[0].knots[0].p.x = from + i;
    EXPECT_TRUE(h.record("Move " + std::to_string(from + i), before, m.d, ids({10})));
    m.snapshots.push_back(m.d);
  }
  return m;
}

TEST(HistorySaved, UndoingBackToTheSavedStateIsClean) {
  History h;
  Moves m = recordMoves(h, 1);
  EXPECT_TRUE(h.dirty());
  ASSERT_TRUE(h.undo(m.d));
  EXPECT_FALSE(h.dirty());  // the new document, never marked, is clean
  ASSERT_TRUE(h.redo(m.d));
  EXPECT_TRUE(h.dirty());
}

TEST(HistorySaved, MarkSavedInTheMiddle) {
  History h;
  Moves m = recordMoves(h, 2);
  h.markSaved();
  EXPECT_FALSE(h.dirty());
  ASSERT_TRUE(h.undo(m.d));
  EXPECT_TRUE(h.dirty());
  ASSERT_TRUE(h.undo(m.d));
  EXPECT_TRUE(h.dirty());
  ASSERT_TRUE(h.redo(m.d));
  ASSERT_TRUE(h.redo(m.d));
  EXPECT_FALSE(h.dirty());
  EXPECT_TRUE(sameDocument(m.d, m.snapshots[2]));
}

TEST(HistorySaved, ANewBranchLosesASavedStateAhead) {
  History h;
  Moves m = recordMoves(h, 2);
  h.markSaved();  // after 2
  ASSERT_TRUE(h.undo(m.d));
  const Document before = m.d;
  m.d.curves[2].knots[1].p.y = 9;  // a different second change: the saved state is in the redo part, lost
  ASSERT_TRUE(h.record("Other", before, m.d, ids({30})));
  EXPECT_EQ(h.position(), 2u);  // as many done as when saved, but another document
  EXPECT_TRUE(h.dirty());
  ASSERT_TRUE(h.undo(m.d));
  EXPECT_TRUE(h.dirty());
  ASSERT_TRUE(h.undo(m.d));
  EXPECT_TRUE(h.dirty());
  h.markSaved();
  EXPECT_FALSE(h.dirty());
}

TEST(HistorySaved, ANewBranchKeepsASavedStateBehind) {
  History h;
  Moves m = recordMoves(h, 2);
  ASSERT_TRUE(h.undo(m.d));
  h.markSaved();  // after 1
  ASSERT_TRUE(h.undo(m.d));
  ASSERT_TRUE(h.redo(m.d));
  EXPECT_FALSE(h.dirty());
  const Document before = m.d;
  m.d.curves[2].knots[1].p.y = 9;
  ASSERT_TRUE(h.record("Other", before, m.d, ids({30})));
  EXPECT_TRUE(h.dirty());
  ASSERT_TRUE(h.undo(m.d));
  EXPECT_FALSE(h.dirty());
}

TEST(HistorySaved, TrimmingTheSavedEntryAwayMakesItUnreachable) {
  History h(2);
  Moves m = recordMoves(h, 3);  // the never-marked start is clean; its entry is dropped by the third record
  EXPECT_EQ(h.size(), 2u);
  ASSERT_TRUE(h.undo(m.d));
  ASSERT_TRUE(h.undo(m.d));
  EXPECT_FALSE(h.canUndo());
  EXPECT_TRUE(sameDocument(m.d, m.snapshots[1]));
  EXPECT_TRUE(h.dirty());  // snapshots[0] is gone for good
  ASSERT_TRUE(h.redo(m.d));
  EXPECT_TRUE(h.dirty());
  h.markSaved();
  EXPECT_FALSE(h.dirty());
}

TEST(HistorySaved, TheOldestReachableStateCanBeTheSavedOne) {
  History h(2);
  Moves m = recordMoves(h, 1);
  h.markSaved();  // after 1
  Document before = m.d;
  m.d.curves[0].knots[0].p.x = 10;
  ASSERT_TRUE(h.record("Move 10", before, m.d, ids({10})));
  before = m.d;
  m.d.curves[0].knots[0].p.x = 11;
  ASSERT_TRUE(h.record("Move 11", before, m.d, ids({10})));  // drops the first entry; after-1 is still reachable
  EXPECT_EQ(h.size(), 2u);
  ASSERT_TRUE(h.undo(m.d));
  EXPECT_TRUE(h.dirty());
  ASSERT_TRUE(h.undo(m.d));
  EXPECT_FALSE(h.dirty());
  EXPECT_TRUE(sameDocument(m.d, m.snapshots[1]));
}

TEST(HistorySaved, ClearKeepsDirty) {
  History h;
  Moves m = recordMoves(h, 1);
  h.clear();
  EXPECT_EQ(h.size(), 0u);
  EXPECT_EQ(h.bytes(), 0u);
  EXPECT_FALSE(h.canUndo());
  EXPECT_TRUE(h.dirty());
  h.markSaved();
  h.clear();
  EXPECT_FALSE(h.dirty());
  const Document before = m.d;
  m.d.curves[0].knots[0].p.x = 42;
  ASSERT_TRUE(h.record("Move 42", before, m.d, ids({10})));
  EXPECT_TRUE(h.dirty());
  ASSERT_TRUE(h.undo(m.d));
  EXPECT_FALSE(h.dirty());
}

// ---- Bounds ---------------------------------------------------------------------------------------------

TEST(HistoryBounds, TheOldestEntriesGoFirstByCount) {
  History h(5);
  Moves m = recordMoves(h, 8);
  EXPECT_EQ(h.size(), 5u);
  EXPECT_EQ(h.labels(), (std::vector<std::string>{"Move 4", "Move 5", "Move 6", "Move 7", "Move 8"}));
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(h.undo(m.d));
  EXPECT_FALSE(h.canUndo());
  EXPECT_TRUE(sameDocument(m.d, m.snapshots[3]));
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(h.redo(m.d));
  EXPECT_TRUE(sameDocument(m.d, m.snapshots[8]));
}

TEST(HistoryBounds, TheOldestEntriesGoFirstByMemory) {
  // Each entry holds curve 20 with 200 knots on both sides: at least 2 × 200 × sizeof(Knot) bytes. A bound
  // of 7 × 200 × sizeof(Knot) therefore keeps at most 3 entries, and at least 1.
  const std::size_t perSide = 200 * sizeof(Knot);
  const std::size_t maxBytes = 7 * perSide;
  History h(History::kDefaultMaxEntries, maxBytes);
  Document d;
  d.curves = {lineCurve(10, 3, 0), lineCurve(1000, 200, 1)};
  std::vector<Document> snapshots{d};
  for (int i = 0; i < 20; ++i) {
    const Document before = d;
    d.curves[1].knots[static_cast<std::size_t>(i) % 200].p.y = 100 + i;
    ASSERT_TRUE(h.record("Move", before, d, ids({1000})));
    snapshots.push_back(d);
    EXPECT_LE(h.bytes(), maxBytes);
    EXPECT_GE(h.size(), 1u);
    EXPECT_LE(h.size(), 3u);
    EXPECT_GE(h.bytes(), h.size() * 2 * perSide);
  }
  const std::size_t kept = h.size();
  for (std::size_t i = 0; i < kept; ++i) ASSERT_TRUE(h.undo(d));
  EXPECT_FALSE(h.canUndo());
  EXPECT_TRUE(sameDocument(d, snapshots[20 - kept]));
  EXPECT_TRUE(h.dirty());
}

TEST(HistoryBounds, AnEntryLargerThanTheBoundIsNotKept) {
  History h(History::kDefaultMaxEntries, 10 * sizeof(Knot));
  const Document before = threeCurves();
  Document d = before;
  d.curves.push_back(lineCurve(500, 50, 4));
  EXPECT_TRUE(h.record("Add curve", before, d, ids({500})));  // recorded, then dropped
  EXPECT_EQ(h.size(), 0u);
  EXPECT_EQ(h.bytes(), 0u);
  EXPECT_FALSE(h.canUndo());
  EXPECT_TRUE(h.dirty());  // the document did change, and the clean state cannot be reached
}

// ---- Random sequences against a model of full snapshots -------------------------------------------------

class Random {
 public:
  explicit Random(std::uint64_t seed) : g_(seed) {}
  int below(int n) { return static_cast<int>(g_() % static_cast<std::uint64_t>(n)); }
  bool chance(int percent) { return below(100) < percent; }
  double value() {
    switch (below(5)) {
      case 0:
        return 0.0;
      case 1:
        return -0.0;
      case 2:
        return 1.5;
      default:
        return static_cast<double>(g_() % 2001) / 100.0 - 10.0;
    }
  }

 private:
  std::mt19937_64 g_;
};

/// One random edit of `d`, by hand; returns the ids it touched (added and removed curves sometimes left out:
/// the history must find them itself).
std::vector<std::int64_t> randomEdit(Document& d, Random& r) {
  std::vector<std::int64_t> touched;
  const int n = static_cast<int>(d.curves.size());
  const int kind = n == 0 ? 2 : r.below(8);
  switch (kind) {
    case 0:
    case 1: {  // move a knot or a handle (sometimes to where it already is)
      Curve& c = d.curves[static_cast<std::size_t>(r.below(n))];
      Knot& k = c.knots[static_cast<std::size_t>(r.below(static_cast<int>(c.knots.size())))];
      Vec2& p = r.below(3) == 0 ? k.p : (r.chance(50) ? k.in : k.out);
      if (r.chance(80)) p = {r.value(), r.value()};
      touched.push_back(c.id);
      break;
    }
    case 2: {  // add a curve somewhere
      const std::int64_t id = d.nextId();
      Curve c = lineCurve(id, 2 + r.below(5), r.value());
      if (r.chance(30)) c.style.color = std::string(static_cast<std::size_t>(r.below(40)), 'x');
      d.curves.insert(d.curves.begin() + r.below(n + 1), c);
      if (r.chance(50)) touched.push_back(id);
      break;
    }
    case 3: {  // remove a curve
      const auto at = d.curves.begin() + r.below(n);
      if (r.chance(50)) touched.push_back(at->id);
      d.curves.erase(at);
      break;
    }
    case 4: {  // reorder: swap two curves (maybe the same one: no change)
      std::swap(d.curves[static_cast<std::size_t>(r.below(n))], d.curves[static_cast<std::size_t>(r.below(n))]);
      break;
    }
    case 5: {  // break a curve at an inner knot: a new curve after it
      const int i = r.below(n);
      Curve& c = d.curves[static_cast<std::size_t>(i)];
      if (c.knots.size() < 3) break;
      const std::size_t at = 1 + static_cast<std::size_t>(r.below(static_cast<int>(c.knots.size()) - 2));
      Curve tail;
      tail.id = d.nextId();
      tail.knots.assign(c.knots.begin() + static_cast<std::ptrdiff_t>(at), c.knots.end());
      tail.knots[0].id = tail.id + 1;
      c.knots.resize(at + 1);
      touched = {c.id, tail.id};
      d.curves.insert(d.curves.begin() + i + 1, tail);
      break;
    }
    case 6: {  // join two curves: the second's knots appended to the first, the second removed
      if (n < 2) break;
      const int i = r.below(n);
      const int j = (i + 1 + r.below(n - 1)) % n;
      Curve& a = d.curves[static_cast<std::size_t>(i)];
      const Curve b = d.curves[static_cast<std::size_t>(j)];
      a.knots.insert(a.knots.end(), b.knots.begin(), b.knots.end());
      touched = {a.id, b.id};
      d.curves.erase(d.curves.begin() + j);
      break;
    }
    default: {  // an inspector edit of the style or a setting
      Curve& c = d.curves[static_cast<std::size_t>(r.below(n))];
      if (r.chance(50)) {
        c.style.color = std::string(static_cast<std::size_t>(r.below(12)), 'a' + static_cast<char>(r.below(26)));
      } else {
        c.comb.scale = r.chance(20) ? std::nullopt : std::optional<double>(r.value());
      }
      touched.push_back(c.id);
      break;
    }
  }
  return touched;
}

/// The reference: every state as a full document, a cursor, the saved index, dropping the oldest states
/// beyond `maxEntries` changes.
struct Model {
  std::vector<Document> states;
  std::size_t cursor = 0;
  std::optional<std::size_t> saved = 0;
  std::size_t maxEntries;

  void push(const Document& d) {
    states.resize(cursor + 1);
    if (saved && *saved > cursor) saved.reset();
    states.push_back(d);
    ++cursor;
    while (states.size() - 1 > maxEntries) {
      states.erase(states.begin());
      --cursor;
      if (saved) saved = *saved == 0 ? std::nullopt : std::optional<std::size_t>(*saved - 1);
    }
  }
};

void runRandom(std::uint64_t seed, std::size_t maxEntries) {
  SCOPED_TRACE("seed " + std::to_string(seed) + ", max entries " + std::to_string(maxEntries));
  Random r(seed);
  History h(maxEntries);
  Document d = threeCurves();
  Model m{.states = {d}, .maxEntries = maxEntries};
  int recorded = 0, undone = 0, redone = 0;
  int cleanAgain = 0;  // undos or redos that came back to the saved state
  bool lastUndo = false;
  for (int step = 0; step < 200; ++step) {
    SCOPED_TRACE("step " + std::to_string(step));
    // After undos, a redo often follows (else an edit would mostly clear the redo entries).
    const int what = lastUndo && r.chance(50) ? 25 : r.below(100);
    lastUndo = what < 20;
    if (what < 20) {  // a run of one to three undos
      for (int k = 1 + r.below(3); k > 0; --k) {
        const bool expected = m.cursor > 0;
        ASSERT_EQ(h.undo(d), expected);
        if (expected) {
          --m.cursor;
          ++undone;
        }
        ASSERT_TRUE(sameCurves(d.curves, m.states[m.cursor].curves));
      }
    } else if (what < 34) {  // a run of one to three redos
      for (int k = 1 + r.below(3); k > 0; --k) {
        const bool expected = m.cursor + 1 < m.states.size();
        ASSERT_EQ(h.redo(d), expected);
        if (expected) {
          ++m.cursor;
          ++redone;
        }
        ASSERT_TRUE(sameCurves(d.curves, m.states[m.cursor].curves));
      }
    } else if (what < 39) {
      h.markSaved();
      m.saved = m.cursor;
    } else if (what < 44) {
      d.view = WorldRect{r.value() - 20, r.value() - 20, r.value() + 20, r.value() + 20};  // a pan: not history
    } else {
      const Document before = d;
      const std::vector<std::int64_t> touched = randomEdit(d, r);
      const bool changed = !sameCurves(before.curves, d.curves);
      ASSERT_EQ(h.record("Edit " + std::to_string(step), before, d, touched), changed);
      if (changed) {
        m.push(d);
        ++recorded;
      }
    }
    ASSERT_TRUE(sameCurves(d.curves, m.states[m.cursor].curves));
    ASSERT_EQ(h.size(), m.states.size() - 1);
    ASSERT_EQ(h.position(), m.cursor);
    ASSERT_EQ(h.canUndo(), m.cursor > 0);
    ASSERT_EQ(h.canRedo(), m.cursor + 1 < m.states.size());
    ASSERT_EQ(h.dirty(), m.saved != m.cursor);
    if (what < 34 && !h.dirty()) ++cleanAgain;
  }
  // The sequence exercised every path.
  EXPECT_GT(recorded, 40);
  EXPECT_GT(undone, 30);
  EXPECT_GT(redone, 15);
  EXPECT_GT(cleanAgain, 0);
  // All the way back and forward again, keeping whatever view the document has.
  const WorldRect view = d.view;
  while (m.cursor > 0) {
    ASSERT_TRUE(h.undo(d));
    --m.cursor;
    ASSERT_TRUE(sameCurves(d.curves, m.states[m.cursor].curves));
  }
  EXPECT_FALSE(h.undo(d));
  while (m.cursor + 1 < m.states.size()) {
    ASSERT_TRUE(h.redo(d));
    ++m.cursor;
    ASSERT_TRUE(sameCurves(d.curves, m.states[m.cursor].curves));
  }
  EXPECT_FALSE(h.redo(d));
  EXPECT_TRUE(sameView(d.view, view));
}

TEST(HistoryRandom, MatchesSnapshotsUnbounded) {
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) runRandom(seed, History::kDefaultMaxEntries);
}

TEST(HistoryRandom, MatchesSnapshotsWithFewEntries) {
  for (std::uint64_t seed : {11u, 12u, 13u, 14u, 15u, 16u, 17u, 18u}) runRandom(seed, 7);
}

}  // namespace
}  // namespace continuum::core
