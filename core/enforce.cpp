// Restoring the knots' modes after a change (MATH.md §4), and deriving an `interpolate` curve.
//
// How enforce works. A change marks segments as changed (a moved knot: both of its segments; a moved handle:
// its segment, and the opposite one once that handle is restored). Every G² knot next to a changed segment
// must set one handle's length so that the curvature on that side matches the other: it adjusts the handle
// on the side away from the change, which changes the segment beyond it, so the restoration travels outward
// as a wave until it meets a knot whose condition does not involve the far points (C⁰, G¹, C¹) or an end.
// A changed segment inside the stretch of a C² run re-solves the whole run (c2_runs), which changes all of
// the stretch, so the wave continues past the run. The plan (which G² knot adjusts which side, which runs
// are re-solved) is made first, then executed in dependency order: a G² knot needs the curvature of its
// fixed side final, and a run needs its clamping handles final. A G² knot whose adjusted handle clamps a
// run reads its far point from the run (solved first with the current handle: the far point's distance from
// the tangent does not depend on the handle's length, see g2Length).
// Two waves that face each other across one segment (or one run) cannot both be satisfied by one length
// each; the knot that would close the gap is left as it is and reported. A closed curve whose knots are all
// G² or C² (a ring, where a wave never stops) is planned in one direction round the loop, and the chain
// that closes on itself is solved by passes to its fixed point. After execution every knot next to a change
// is classified, and a mode that does not hold is reported as a degradation with its reason.
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>

#include <glm/geometric.hpp>

#include "core/c2_runs.hpp"
#include "core/detail/edit_support.hpp"
#include "core/io/fit_io.hpp"
#include "core/tolerances.hpp"

namespace continuum::core {

int segmentCount(const Curve& c) {
  const int n = static_cast<int>(c.knots.size());
  if (n < 2) return 0;
  return c.closed ? n : n - 1;
}

double intervalOf(const Curve& c, int i) {
  const int n = static_cast<int>(c.knots.size());
  return i + 1 < n ? c.knots[i + 1].t - c.knots[i].t : c.tClose - c.knots[n - 1].t;
}

Bezier2 segmentOf(const Curve& c, int i) {
  const int n = static_cast<int>(c.knots.size());
  const Knot& a = c.knots[i];
  const Knot& b = c.knots[(i + 1) % n];
  return Bezier2{{a.p, a.out, b.in, b.p}};
}

bool hasJoint(const Curve& c, int j) {
  const int n = static_cast<int>(c.knots.size());
  if (c.closed) return n >= 3;
  return j > 0 && j < n - 1;
}

JointReport jointAt(const Curve& c, int j) {
  const int n = static_cast<int>(c.knots.size());
  const int left = j > 0 ? j - 1 : n - 1;
  return classifyJoint(segmentOf(c, left), intervalOf(c, left), segmentOf(c, j), intervalOf(c, j));
}

bool meetsMode(KnotMode m, const JointReport& r) {
  switch (m) {
    case KnotMode::C0:
      return r.C >= 0;
    case KnotMode::G1:
      return r.G >= 1;
    case KnotMode::C1:
      return r.C >= 1;
    case KnotMode::G2:
      return r.G >= 2;
    case KnotMode::C2:
      return r.C >= 2;
  }
  return false;
}

KnotMode reachedMode(const JointReport& r) {
  if (r.C >= 2) return KnotMode::C2;
  if (r.G >= 2) return KnotMode::G2;
  if (r.C >= 1) return KnotMode::C1;
  if (r.G >= 1) return KnotMode::G1;
  return KnotMode::C0;
}

namespace detail {

namespace {

bool acceptable(double x) {
  return std::isfinite(x) && std::abs(x) <= kMaxInputMagnitude;
}

}  // namespace

Status checkCurveNumbers(const Curve& c) {
  auto bad = [&](const Knot& k) {
    return Error{"knot " + std::to_string(k.id) + " would get a number that is not finite or beyond ±1e15"};
  };
  for (const Knot& k : c.knots) {
    for (const Vec2& v : {k.p, k.in, k.out})
      if (!acceptable(v.x) || !acceptable(v.y)) return bad(k);
    if (!acceptable(k.t)) return bad(k);
  }
  if (c.closed && !acceptable(c.tClose))
    return Error{"curve " + std::to_string(c.id) + ": t_close would be not finite or beyond ±1e15"};
  return Ok{};
}

namespace {

enum class Side : std::uint8_t { In, Out };
/// What a G² knot does: nothing (not reached, or not G²), set the length of its out or in handle, nothing
/// because both of its sides are being adjusted from elsewhere (Blocked), or nothing because the user holds
/// both of its handles (Pinned).
enum class Plan : std::uint8_t { None, Out, In, Blocked, Pinned };

Side opposite(Side s) {
  return s == Side::In ? Side::Out : Side::In;
}
Plan planOf(Side s) {
  return s == Side::In ? Plan::In : Plan::Out;
}
Vec2& handleOf(Knot& k, Side s) {
  return s == Side::In ? k.in : k.out;
}
double cross(const Vec2& a, const Vec2& b) {
  return a.x * b.y - a.y * b.x;
}

/// Passes round a closed loop of G2 knots before giving up on its fixed point.
constexpr int kMaxLoopPasses = 60;

double extentOf(const Curve& c) {
  Box<2> box;
  for (const Knot& k : c.knots) {
    box.add(k.p);
    box.add(k.in);
    box.add(k.out);
  }
  return box.extent();
}

class Enforcer {
 public:
  explicit Enforcer(const Curve& c)
      : w_(c), n_(static_cast<int>(c.knots.size())), segs_(segmentCount(c)), closed_(c.closed) {}

  Result<EditReport> run(const EnforceRequest& request);
  Curve& result() { return w_; }

 private:
  int next(int j) const { return j + 1 < n_ ? j + 1 : 0; }
  int prev(int j) const { return j > 0 ? j - 1 : n_ - 1; }
  /// The segment on side s of knot j; -1 when there is none (the ends of an open curve).
  int segOn(int j, Side s) const {
    if (s == Side::Out) return j < segs_ ? j : -1;
    return j > 0 ? j - 1 : (closed_ ? n_ - 1 : -1);
  }
  int neighbour(int j, Side s) const { return s == Side::Out ? next(j) : prev(j); }
  bool g2Joint(int j) const { return w_.knots[j].mode == KnotMode::G2 && hasJoint(w_, j); }
  /// The run's clamping knots (the non-C² neighbours); -1 at an end of an open curve.
  int runFrom(const C2Run& r) const {
    if (r.wholeClosedCurve || (!closed_ && r.first == 0)) return -1;
    return (r.first - 1 + n_) % n_;
  }
  int runTo(const C2Run& r) const {
    const int last = r.first + r.count - 1;
    if (r.wholeClosedCurve || (!closed_ && last == n_ - 1)) return -1;
    return (last + 1) % n_;
  }
  /// Distances below this count as zero near knot j: kCoincidentRelative of the extent of its control points
  /// and of its neighbours.
  double localEps(int j) const {
    Box<2> box;
    for (int i : {prev(j), j, next(j)}) {
      const Knot& k = w_.knots[i];
      box.add(k.p);
      box.add(k.in);
      box.add(k.out);
    }
    return kCoincidentRelative * box.extent();
  }
  void note(int j, const char* why) { reasons_[j] = why; }

  void mark(int seg);
  bool conflicts(int j, Side s) const;
  void assign(int j, Side preferred);
  void restoreOpposite(int j, Side moved, bool pinned);
  bool needsAlign(int j, bool strict) const;
  void align(int j);
  void fixMode(int j, bool strict, std::vector<int>& preferred);
  Status solveRun(int r) { return solveC2Run(w_, runs_[r]); }
  Status g2Task(int j);
  /// Sets the length of knot j's planned handle for G2; dryRun: only finds why it cannot be, changing nothing.
  Status g2Length(int j, bool dryRun = false);
  Status execute();

  Curve w_;
  int n_ = 0, segs_ = 0;
  bool closed_ = false;
  std::vector<C2Run> runs_;
  std::vector<int> segRun_;                   ///< The run whose stretch holds each segment, or -1.
  std::vector<std::pair<int, int>> stretch_;  ///< Each run's segments [first, second), indices mod n.
  std::vector<char> runAffected_, segChanged_, touched_, conflicted_;
  std::vector<Plan> plan_;
  std::deque<std::pair<int, Side>> events_;  ///< (knot, the side whose segment changed).
  std::unordered_map<int, const char*> reasons_;
  /// Set when the curve is a ring: closed, every knot G2 or C2, at least one G2 (no knot a wave stops at).
  /// Then every G2 knot adjusts the same side, this one.
  std::optional<Side> ring_;
  bool cycle_ = false;  ///< The tasks waited on each other round a loop (execute broke it).
  EditReport report_;
};

void Enforcer::mark(int seg) {
  if (seg < 0 || segChanged_[seg]) return;
  segChanged_[seg] = 1;
  const int a = seg, b = next(seg);
  touched_[a] = touched_[b] = 1;
  events_.emplace_back(a, Side::Out);
  events_.emplace_back(b, Side::In);
  const int r = segRun_[seg];
  if (r >= 0 && !runAffected_[r]) {
    runAffected_[r] = 1;
    for (int i = stretch_[r].first; i < stretch_[r].second; ++i) mark(((i % n_) + n_) % n_);
  }
}

bool Enforcer::conflicts(int j, Side s) const {
  const int seg = segOn(j, s);
  if (seg < 0) return true;
  const Plan facing = planOf(opposite(s));
  const int nb = neighbour(j, s);
  if (g2Joint(nb) && plan_[nb] == facing) return true;
  const int r = segRun_[seg];
  if (r >= 0) {
    const int far = s == Side::Out ? runTo(runs_[r]) : runFrom(runs_[r]);
    if (far >= 0 && far != j && g2Joint(far) && plan_[far] == facing) return true;
  }
  return false;
}

void Enforcer::assign(int j, Side preferred) {
  if (ring_) {
    // Round a ring every knot adjusts the same way; the chain closes on itself and execute() finds the fixed
    // point by passes.
    plan_[j] = planOf(*ring_);
    mark(segOn(j, *ring_));
    return;
  }
  for (Side s : {preferred, opposite(preferred)}) {
    if (!conflicts(j, s)) {
      plan_[j] = planOf(s);
      mark(segOn(j, s));
      return;
    }
  }
  plan_[j] = Plan::Blocked;
  note(j, "G2 cannot be restored here: both of its segments are being adjusted from their far ends");
}

void Enforcer::restoreOpposite(int j, Side moved, bool pinned) {
  Knot& k = w_.knots[j];
  const Side os = opposite(moved);
  const Vec2 m = handleOf(k, moved) - k.p;
  const double lm = glm::length(m);
  Vec2& oh = handleOf(k, os);
  const Vec2 before = oh;
  const double lo = glm::length(oh - k.p);
  const double ratio = intervalOf(w_, segOn(j, os)) / intervalOf(w_, segOn(j, moved));  // Δ_opposite / Δ_moved
  const double eps = localEps(j);
  switch (k.mode) {
    case KnotMode::C0:
    case KnotMode::C2:
      return;
    case KnotMode::C1:
      oh = k.p - ratio * m;
      break;
    case KnotMode::G1:
    case KnotMode::G2: {
      if (lm <= eps) {
        note(j, pinned ? "the handle is on the knot: it gives no direction"
                       : "the dragged handle is on the knot: it gives no direction");
        return;
      }
      double length = lo;
      if (length <= eps) {
        if (!pinned && k.mode == KnotMode::G1) {
          note(j, "the opposite handle is on the knot: G1 needs a length there");
          return;
        }
        length = lm * ratio;  // The C1 length, as G1 and G2 need one.
      }
      oh = k.p - (length / lm) * m;
      break;
    }
  }
  if (oh != before) mark(segOn(j, os));
}

bool Enforcer::needsAlign(int j, bool strict) const {
  const KnotMode mode = w_.knots[j].mode;
  if (mode == KnotMode::C0 || mode == KnotMode::C2) return false;
  const JointReport r = jointAt(w_, j);
  if (strict && r.retracted) return true;
  return mode == KnotMode::C1 ? r.C < 1 : r.G < 1;
}

void Enforcer::align(int j) {
  Knot& k = w_.knots[j];
  const double eps = localEps(j);
  const Vec2 pp = w_.knots[prev(j)].p, pn = w_.knots[next(j)].p;
  const double lin = glm::length(k.p - k.in), lout = glm::length(k.out - k.p);
  Vec2 tangent;
  if (lin > eps && lout > eps) {
    const Vec2 uin = (k.p - k.in) / lin, uout = (k.out - k.p) / lout;
    const Vec2 sum = uin + uout;
    // Handles on the same side (a cusp) have no bisector: keep the out handle's direction.
    tangent = glm::length(sum) > 1e-8 ? sum / glm::length(sum) : uout;
  } else if (lout > eps) {
    tangent = (k.out - k.p) / lout;
  } else if (lin > eps) {
    tangent = (k.p - k.in) / lin;
  } else if (const double d = glm::length(pn - pp); d > eps) {
    tangent = (pn - pp) / d;
  } else {
    note(j, "the knot and its neighbours coincide: no direction for the handles");
    return;
  }
  double a = lin > eps ? lin : glm::length(k.p - pp) / 3.0;
  double b = lout > eps ? lout : glm::length(pn - k.p) / 3.0;
  if (k.mode == KnotMode::C1) {
    const double din = intervalOf(w_, segOn(j, Side::In)), dout = intervalOf(w_, segOn(j, Side::Out));
    const double speed = 0.5 * (a / din + b / dout);
    a = speed * din;
    b = speed * dout;
  }
  k.in = k.p - a * tangent;
  k.out = k.p + b * tangent;
}

void Enforcer::fixMode(int j, bool strict, std::vector<int>& preferred) {
  touched_[j] = 1;
  if (!hasJoint(w_, j)) {
    // An end of an open curve: only a C² run's end condition can involve it.
    if (w_.knots[j].mode == KnotMode::C2) {
      mark(segOn(j, Side::In));
      mark(segOn(j, Side::Out));
    }
    return;
  }
  if (needsAlign(j, strict)) align(j);
  // Both segments are marked: the runs next to the knot may have split or merged by the mode change.
  mark(segOn(j, Side::In));
  mark(segOn(j, Side::Out));
  if (w_.knots[j].mode == KnotMode::G2 && jointAt(w_, j).G < 2) preferred.push_back(j);
}

Status Enforcer::g2Task(int j) {
  const int ar = segRun_[segOn(j, plan_[j] == Plan::Out ? Side::Out : Side::In)];
  if (auto st = g2Length(j); !st) return st;
  // The run clamped by the adjusted handle was solved with trial handles: leave it solved with the final one,
  // whatever order the tasks run in.
  return ar >= 0 ? solveRun(ar) : Status(Ok{});
}

Status Enforcer::g2Length(int j, bool dryRun) {
  reasons_.erase(j);                                            // The reason of this attempt replaces any earlier one.
  const Side s = plan_[j] == Plan::Out ? Side::Out : Side::In;  // The side whose handle length is set.
  const Side fs = opposite(s);
  Knot& k = w_.knots[j];
  const Vec2 p = k.p;
  const double eps = localEps(j);
  const Vec2 fixedHandle = handleOf(k, fs);
  const double lf = glm::length(fixedHandle - p);
  if (lf <= eps) {
    note(j, fs == Side::In ? "the in handle is on the knot: the curvature there is unbounded"
                           : "the out handle is on the knot: the curvature there is unbounded");
    return Ok{};
  }
  // The unit tangent (direction of travel) from the fixed handle, and the adjusted handle's direction.
  const Vec2 tangent = s == Side::Out ? (p - fixedHandle) / lf : (fixedHandle - p) / lf;
  const Vec2 dir = s == Side::Out ? tangent : -tangent;
  const int aseg = segOn(j, s);
  const int anb = neighbour(j, s), fnb = neighbour(j, fs);
  // The far points b+2 / b-1 of the adjusted and of the fixed side.
  auto farAdjusted = [&] { return s == Side::Out ? w_.knots[anb].in : w_.knots[anb].out; };
  auto farFixed = [&] { return fs == Side::Out ? w_.knots[fnb].in : w_.knots[fnb].out; };
  const double chord = glm::length(w_.knots[anb].p - p);
  if (chord <= eps) {
    note(j, "coincident knots: no handle length to choose");
    return Ok{};
  }
  Vec2& handle = handleOf(k, s);

  // G2 (MATH.md §3): e_adjusted / h² = e_fixed / lf², e the signed distances of the far points from the
  // tangent line (both sides' curvature is (2/3) e / length²). When the adjusted handle clamps a C2 run, the
  // far point is derived by the run; it moves with h, but only along the tangent (the interpolation is one
  // scalar system for every coordinate, so its response to the clamping velocity 3 h T / Δ is a multiple of
  // T), so its distance from the line does not depend on h: one solve with the current handle gives it.
  const int ar = segRun_[aseg];
  if (ar >= 0 && !dryRun)
    if (auto st = solveRun(ar); !st) return st;
  double eA = cross(tangent, farAdjusted() - p), eF = cross(tangent, farFixed() - p);
  if (std::abs(eA) <= eps) eA = 0.0;
  if (std::abs(eF) <= eps) eF = 0.0;
  if (eA == 0.0 && eF == 0.0) return Ok{};  // Both sides straight: any h; keep it.
  if (eF == 0.0) {
    note(j, "the fixed side is straight at the knot and the other is not: G2 would need an endless handle");
    return Ok{};
  }
  if (eA == 0.0) {
    note(j, "the far point lies on the tangent and the other side bends: G2 would need a handle of length 0");
    return Ok{};
  }
  if ((eA > 0.0) != (eF > 0.0)) {
    note(j, "the two sides bend opposite ways (an inflection at the knot): no handle length gives G2");
    return Ok{};
  }
  // h = sqrt(2 e / (3 |kappa_fixed|)) with kappa_fixed = (2/3) eF / lf².
  const double h = lf * std::sqrt(eA / eF);
  if (!(h <= 10.0 * chord)) {
    note(j, "the handle would exceed 10x the chord");
    return Ok{};
  }
  if (dryRun) {
    note(j, "G2 cannot be restored here: the G2 knots round the closed curve depend on each other in a loop");
    return Ok{};
  }
  handle = p + h * dir;
  return Ok{};
}

Status Enforcer::execute() {
  // Tasks: one per planned G2 knot, one per affected run; edges from what a task needs to the task.
  std::vector<int> taskOfKnot(n_, -1), taskOfRun(runs_.size(), -1);
  struct Task {
    int knot = -1, run = -1;
  };
  std::vector<Task> tasks;
  for (int j = 0; j < n_; ++j)
    if (plan_[j] == Plan::Out || plan_[j] == Plan::In) {
      taskOfKnot[j] = static_cast<int>(tasks.size());
      tasks.push_back({j, -1});
    }
  for (std::size_t r = 0; r < runs_.size(); ++r)
    if (runAffected_[r]) {
      taskOfRun[r] = static_cast<int>(tasks.size());
      tasks.push_back({-1, static_cast<int>(r)});
    }
  std::vector<std::vector<int>> after(tasks.size());
  std::vector<int> needs(tasks.size(), 0);
  auto edge = [&](int from, int to) {
    if (from < 0 || to < 0 || from == to) return;
    after[from].push_back(to);
    ++needs[to];
  };
  for (int j = 0; j < n_; ++j) {
    const int t = taskOfKnot[j];
    if (t < 0) continue;
    const Side s = plan_[j] == Plan::Out ? Side::Out : Side::In, fs = opposite(s);
    const int fnb = neighbour(j, fs);
    // The fixed side's curvature: its far point is the neighbour's handle (adjusted before, when that
    // neighbour adjusts in the same direction) or derived by a run.
    if (g2Joint(fnb) && plan_[fnb] == planOf(s)) edge(taskOfKnot[fnb], t);
    const int ar = segRun_[segOn(j, s)], fr = segRun_[segOn(j, fs)];
    if (fr >= 0 && fr != ar) edge(taskOfRun[fr], t);
    if (ar >= 0) edge(t, taskOfRun[ar]);
    // Two knots adjusting towards each other (across a segment or a run) each need the other's handle: the
    // one that runs first is undone by the other. Order such pairs and remember who loses.
    const Plan facing = planOf(fs);
    const int anb = neighbour(j, s);
    if (g2Joint(anb) && plan_[anb] == facing && s == Side::Out) {
      edge(t, taskOfKnot[anb]);
      conflicted_[j] = 1;
    }
    if (ar >= 0) {
      const int far = s == Side::Out ? runTo(runs_[ar]) : runFrom(runs_[ar]);
      if (far >= 0 && far != j && g2Joint(far) && plan_[far] == facing) conflicted_[j] = 1;
    }
  }
  std::deque<int> ready;
  for (std::size_t t = 0; t < tasks.size(); ++t)
    if (needs[t] == 0) ready.push_back(static_cast<int>(t));
  std::vector<char> done(tasks.size(), 0);
  std::vector<int> order;  // The order the tasks ran in.
  auto runTask = [&](int t) -> Status {
    done[t] = 1;
    order.push_back(t);
    return tasks[t].knot >= 0 ? g2Task(tasks[t].knot) : solveRun(tasks[t].run);
  };
  for (;;) {
    while (!ready.empty()) {
      const int t = ready.front();
      ready.pop_front();
      if (auto st = runTask(t); !st) return st;
      for (int u : after[t])
        if (--needs[u] == 0) ready.push_back(u);
    }
    // What is left waits on itself: the chain of G2 knots (and runs) goes round a closed curve. Break it at
    // the first task left, which then runs with the curvature of its fixed side as it stands.
    const auto left = std::find(done.begin(), done.end(), 0);
    if (left == done.end()) break;
    cycle_ = true;
    const int t = static_cast<int>(left - done.begin());
    if (auto st = runTask(t); !st) return st;
    for (int u : after[t])
      if (--needs[u] == 0 && !done[u]) ready.push_back(u);
  }
  if (!cycle_) return Ok{};
  // Round the loop again in the same order until the handles stop changing: each pass corrects the knot
  // where the chain was broken and the correction decays along the chain (each length is a square root of a
  // ratio of distances). If the passes do not settle, keep the first one (one knot left unrestored).
  const std::vector<Knot> firstPass = w_.knots;
  const auto firstReasons = reasons_;
  const double tolerance = 1e-14 * extentOf(w_);
  bool settled = false;
  for (int pass = 0; pass < kMaxLoopPasses && !settled; ++pass) {
    const std::vector<Knot> before = w_.knots;
    for (int t : order)
      if (auto st = tasks[t].knot >= 0 ? g2Task(tasks[t].knot) : solveRun(tasks[t].run); !st) return st;
    double change = 0.0;
    for (int i = 0; i < n_; ++i)
      change =
          std::max({change, glm::length(w_.knots[i].in - before[i].in), glm::length(w_.knots[i].out - before[i].out)});
    settled = change <= tolerance;
  }
  if (!settled) {
    w_.knots = firstPass;
    reasons_ = firstReasons;
  }
  return Ok{};
}

Result<EditReport> Enforcer::run(const EnforceRequest& request) {
  if (n_ < 2) return report_;
  for (int i = 0; i + 1 < n_; ++i)
    if (!(w_.knots[i + 1].t > w_.knots[i].t))
      return Error{"knot " + std::to_string(w_.knots[i + 1].id) + ": t does not increase"};
  if (closed_ && !(w_.tClose > w_.knots[n_ - 1].t))
    return Error{"curve " + std::to_string(w_.id) + ": t_close does not exceed the last knot's t"};
  // Bits per knot: 1 in handle, 2 out handle, 4 the knot itself.
  std::vector<std::uint8_t> moved(n_, 0), pinned(n_, 0);
  auto bit = [](KnotPart part) -> std::uint8_t { return part == KnotPart::In ? 1 : part == KnotPart::Out ? 2 : 4; };
  for (const auto* list : {&request.moved, &request.pinned})
    for (const MovedPoint& m : *list)
      if (m.index < 0 || m.index >= n_) return Error{"knot index " + std::to_string(m.index) + " is out of range"};
  for (const MovedPoint& m : request.moved) moved[m.index] |= bit(m.part);
  for (const MovedPoint& m : request.pinned) pinned[m.index] |= bit(m.part);

  // Dragging a derived handle (one that belongs to a segment) of a C2 knot makes the knot C1.
  for (int j = 0; j < n_; ++j) {
    Knot& k = w_.knots[j];
    if (k.mode != KnotMode::C2) continue;
    if (((moved[j] & 1) && segOn(j, Side::In) >= 0) || ((moved[j] & 2) && segOn(j, Side::Out) >= 0)) {
      k.mode = KnotMode::C1;
      report_.modesChanged.push_back(k.id);
    }
  }

  runs_ = findC2Runs(w_);
  segRun_.assign(segs_, -1);
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    const C2Run& run = runs_[r];
    const int last = run.first + run.count - 1;
    const int from = run.wholeClosedCurve || (!closed_ && run.first == 0) ? run.first : run.first - 1;
    const int to = run.wholeClosedCurve ? run.first + n_ : (!closed_ && last == n_ - 1) ? last : last + 1;
    stretch_.emplace_back(from, to);
    for (int i = from; i < to; ++i) segRun_[((i % n_) + n_) % n_] = static_cast<int>(r);
  }
  runAffected_.assign(runs_.size(), 0);
  segChanged_.assign(segs_, 0);
  touched_.assign(n_, 0);
  conflicted_.assign(n_, 0);
  plan_.assign(n_, Plan::None);

  // Sources: moved and pinned handles restore the opposite handle (G1, C1; G2 then sets its length).
  std::vector<std::pair<int, Side>> forced;
  std::vector<int> preferred;  // G2 knots that restore on their out side unless that conflicts.
  for (int j = 0; j < n_; ++j) {
    const std::uint8_t handles = (moved[j] | pinned[j]) & 3;
    if (handles == 0) continue;
    touched_[j] = 1;
    if (handles & 1) mark(segOn(j, Side::In));
    if (handles & 2) mark(segOn(j, Side::Out));
    if (!hasJoint(w_, j)) continue;
    if (handles == 3) {
      if (g2Joint(j)) plan_[j] = Plan::Pinned;
      continue;
    }
    const Side ms = (handles & 1) ? Side::In : Side::Out;
    const bool isPinned = (moved[j] & (handles & 1 ? 1 : 2)) == 0;
    restoreOpposite(j, ms, isPinned);
    if (g2Joint(j)) forced.emplace_back(j, opposite(ms));
  }
  for (int j = 0; j < n_; ++j) {
    if (!(moved[j] & 4)) continue;
    touched_[j] = 1;
    mark(segOn(j, Side::In));
    mark(segOn(j, Side::Out));
    if (g2Joint(j) && ((moved[j] | pinned[j]) & 3) == 0) preferred.push_back(j);
  }
  for (int j : request.modeFix) {
    if (j < 0 || j >= n_) return Error{"knot index " + std::to_string(j) + " is out of range"};
    fixMode(j, !request.lenientModeFix, preferred);
  }
  for (int s : request.changedSegments) {
    if (s < 0 || s >= segs_) return Error{"segment index " + std::to_string(s) + " is out of range"};
    mark(s);
  }
  if (request.all) {
    for (int j = 0; j < n_; ++j)
      if (hasJoint(w_, j) && w_.knots[j].mode != KnotMode::C2 && !meetsMode(w_.knots[j].mode, jointAt(w_, j)))
        fixMode(j, false, preferred);
    for (int s = 0; s < segs_; ++s)
      if (segRun_[s] >= 0) mark(s);
  }

  // The plan: forced sides first, then the preferred out sides, then the waves.
  bool anyG2 = false, onlyG2C2 = closed_;
  for (const Knot& k : w_.knots) {
    anyG2 |= k.mode == KnotMode::G2;
    onlyG2C2 &= k.mode == KnotMode::G2 || k.mode == KnotMode::C2;
  }
  if (onlyG2C2 && anyG2 && n_ >= 3) ring_ = forced.empty() ? Side::Out : forced.front().second;
  for (const auto& [j, side] : forced) {
    if (conflicts(j, side) && !ring_) {
      plan_[j] = Plan::Blocked;
      note(j, "G2 cannot be restored here: the neighbouring knot adjusts the same segment");
    } else {
      plan_[j] = planOf(side);
      mark(segOn(j, side));
    }
  }
  std::sort(preferred.begin(), preferred.end());
  preferred.erase(std::unique(preferred.begin(), preferred.end()), preferred.end());
  for (int j : preferred)
    if (plan_[j] == Plan::None) assign(j, Side::Out);
  while (!events_.empty()) {
    const auto [j, changed] = events_.front();
    events_.pop_front();
    if (!g2Joint(j) || plan_[j] != Plan::None) continue;
    assign(j, opposite(changed));
  }

  if (auto st = execute(); !st) return st.error();

  // C2 knots are left out: a touched one lies in a run that was re-solved, which makes it C2 by construction
  // (classifying every knot of a long run would cost as much as solving it).
  for (int j = 0; j < n_; ++j) {
    if (!touched_[j] || !hasJoint(w_, j) || w_.knots[j].mode == KnotMode::C2) continue;
    const Knot& k = w_.knots[j];
    const JointReport r = jointAt(w_, j);
    if (meetsMode(k.mode, r)) continue;
    // A knot where a loop of G2 knots was broken ran on geometry that changed after it: say why it fails
    // now, from the final geometry.
    if (conflicted_[j]) {
      note(j, "G2 cannot be restored here: both of its segments are being adjusted from their far ends");
    } else if (cycle_ && (plan_[j] == Plan::Out || plan_[j] == Plan::In)) {
      if (auto st = g2Length(j, true); !st) return st.error();
    }
    const auto reason = reasons_.find(j);
    report_.degradations.push_back(Degradation{
        k.id, k.mode, reachedMode(r), reason != reasons_.end() ? reason->second : "the mode could not be restored"});
  }
  if (auto st = checkCurveNumbers(w_); !st) return st.error();
  return report_;
}

}  // namespace

Result<EditReport> enforceCurve(Curve& c, const EnforceRequest& request) {
  if (c.kind == CurveKind::Interpolate) {
    if (auto st = deriveInterpolation(c); !st) return st.error();
    return EditReport{};
  }
  Enforcer e(c);
  auto report = e.run(request);
  if (report) c = std::move(e.result());
  return report;
}

}  // namespace detail

Result<EditReport> enforce(Curve& c, std::span<const MovedPoint> moved) {
  detail::EnforceRequest request;
  request.moved.assign(moved.begin(), moved.end());
  request.all = moved.empty();
  return detail::enforceCurve(c, request);
}

Status deriveInterpolation(Curve& c) {
  const int n = static_cast<int>(c.knots.size());
  const std::string where = "curve " + std::to_string(c.id) + ": ";
  std::vector<Vec2> pts;
  pts.reserve(n);
  Box<2> box;
  for (const Knot& k : c.knots) {
    pts.push_back(k.p);
    box.add(k.p);
  }
  const InterpolationSettings& s = c.interpolation;
  // Coincident neighbours named by their ids (fit itself would give 0-based indices).
  if (s.parameterization != Parameterization::Uniform && n >= 2) {
    const double eps = kFitCoincidentRelative * box.extent();
    for (int i = 0; i < n; ++i) {
      if (i + 1 == n && !c.closed) break;
      const Knot& a = c.knots[i];
      const Knot& b = c.knots[(i + 1) % n];
      if (glm::length(b.p - a.p) <= eps)
        return Error{where + "knots " + std::to_string(a.id) + " and " + std::to_string(b.id) + " coincide"};
    }
  }
  FitInput input;
  input.points = pts;
  input.parameterization = s.parameterization;
  input.end[0] = s.end[0];
  input.end[1] = s.end[1];
  input.closed = c.closed;
  if (s.startTangent) input.startTangent = std::vector<double>{s.startTangent->x, s.startTangent->y};
  if (s.endTangent) input.endTangent = std::vector<double>{s.endTangent->x, s.endTangent->y};
  FitSettings settings;
  settings.parameterization = s.parameterization;
  settings.end[0] = s.end[0];
  settings.end[1] = s.end[1];
  settings.closed = c.closed;
  auto fitted = fit(input, settings);
  if (!fitted) return Error{where + fitted.error().message};
  const CubicSpline<2>& spline = std::get<0>(*fitted);
  Curve w = c;
  const double t0 = c.knots.front().t;
  const int segments = spline.segmentCount();
  for (int i = 0; i < n; ++i) {
    Knot& k = w.knots[i];
    k.t = t0 + spline.knots[i];
    // b_{3i+1} is the out handle, b_{3i-1} the in handle; an open curve's unused end handles sit on the knot.
    k.out = i < segments ? spline.points[3 * i + 1] : k.p;
    k.in = i > 0 ? spline.points[3 * i - 1] : (c.closed ? spline.points[3 * segments - 1] : k.p);
    if (i > 0 && !(k.t > w.knots[i - 1].t))
      return Error{where + "the knots' t do not increase when added to t0 = " + std::to_string(t0) +
                   " (the intervals are too short for it)"};
  }
  if (c.closed) {
    w.tClose = t0 + spline.knots.back();
    if (!(w.tClose > w.knots.back().t)) return Error{where + "t_close does not exceed the last knot's t"};
  }
  if (auto st = detail::checkCurveNumbers(w); !st) return Error{where + st.error().message};
  c = std::move(w);
  return Ok{};
}

}  // namespace continuum::core
