// The document operations of core/edit.hpp. Each works on copies of the curves it changes and commits them
// only when everything succeeded (the strong guarantee); the modes are restored by enforce
// (core/enforce.cpp), to which each operation says what it changed.
#include "core/edit.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include <glm/geometric.hpp>

#include "core/detail/edit_support.hpp"
#include "core/io/document_io.hpp"
#include "core/tolerances.hpp"

namespace continuum::core {

using detail::enforceCurve;
using detail::EnforceRequest;
using detail::intervalOf;
using detail::segmentCount;

namespace {

// A number in a message: the shortest text that reads back as it.
std::string shortest(double x) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

std::string knotName(std::int64_t id) {
  return "knot " + std::to_string(id);
}
std::string curveName(std::int64_t id) {
  return "curve " + std::to_string(id);
}

bool acceptable(double x) {
  return std::isfinite(x) && std::abs(x) <= kMaxInputMagnitude;
}
bool acceptable(const Vec2& v) {
  return acceptable(v.x) && acceptable(v.y);
}

/// The structural rules of a curve a document may hold: knot count, increasing t, t_close, numbers.
Status checkCurve(const Curve& c) {
  const std::size_t n = c.knots.size();
  if (n < 2 || (c.closed && n < 3))
    return Error{curveName(c.id) + " would keep " + std::to_string(n) + " knots (needs " + (c.closed ? "3" : "2") +
                 ")"};
  if (auto st = detail::checkCurveNumbers(c); !st) return st;
  for (std::size_t i = 1; i < n; ++i)
    if (!(c.knots[i].t > c.knots[i - 1].t))
      return Error{knotName(c.knots[i].id) + ": t would not increase (" + std::to_string(c.knots[i].t) + " after " +
                   std::to_string(c.knots[i - 1].t) + ")"};
  if (c.closed && !(c.tClose > c.knots.back().t))
    return Error{curveName(c.id) + ": t_close would not exceed the last t"};
  return Ok{};
}

/// `count` fresh ids from d.nextId(), refused beyond kMaxId.
Result<std::int64_t> freshIds(const Document& d, std::int64_t count) {
  const std::int64_t first = d.nextId();
  if (first + count - 1 > kMaxId) return Error{"no ids left (ids stop at 2^53)"};
  return first;
}

/// Appends what a curve's enforce reported to an operation's report.
void merge(EditReport& into, EditReport&& from) {
  for (auto& g : from.degradations) into.degradations.push_back(std::move(g));
  for (auto id : from.modesChanged) into.modesChanged.push_back(id);
  for (auto id : from.created) into.created.push_back(id);
}

void touch(EditReport& r, std::int64_t curveId) {
  if (std::find(r.curvesTouched.begin(), r.curvesTouched.end(), curveId) == r.curvesTouched.end())
    r.curvesTouched.push_back(curveId);
}

/// enforce after a change described by `request`, or the re-derivation of an `interpolate` curve.
Status restore(Curve& c, const EnforceRequest& request, EditReport& report) {
  auto r = enforceCurve(c, request);
  if (!r) return r.error();
  merge(report, std::move(*r));
  if (auto st = checkCurve(c); !st) return st;
  return Ok{};
}

/// The end of an operation on one curve: its modes restored after `request`, then the edited copy `c` put in
/// place of curve `index` of `d` (nothing in `d` changes on an error).
Result<EditReport> commitCurve(Document& d, int index, Curve c, const EnforceRequest& request, EditReport report) {
  if (auto st = restore(c, request, report); !st) return st.error();
  touch(report, c.id);
  d.curves[index] = std::move(c);
  return report;
}

Result<KnotLocation> locate(const Document& d, std::int64_t knotId) {
  auto loc = findKnot(d, knotId);
  if (!loc) return Error{knotName(knotId) + " does not exist"};
  return *loc;
}

Result<int> locateCurve(const Document& d, std::int64_t curveId) {
  auto i = findCurve(d, curveId);
  if (!i) return Error{curveName(curveId) + " does not exist"};
  return *i;
}

/// Extent of a curve's control points (knots and handles).
double extentOf(const Curve& c) {
  Box<2> box;
  for (const Knot& k : c.knots) {
    box.add(k.p);
    box.add(k.in);
    box.add(k.out);
  }
  return box.extent();
}

/// Rescales the handles of segment i about their knots by `factor` (a new Δ over the old one), which keeps the
/// velocities 3 (out - p) / Δ and 3 (p - in) / Δ at both ends.
void rescaleSegment(Curve& c, int i, double factor) {
  const int n = static_cast<int>(c.knots.size());
  Knot& a = c.knots[i];
  Knot& b = c.knots[(i + 1) % n];
  a.out = a.p + factor * (a.out - a.p);
  b.in = b.p + factor * (b.in - b.p);
}

/// The curve run backwards: knots reversed, in and out swapped, t negated (a valid increasing sequence).
void reverse(Curve& c) {
  std::reverse(c.knots.begin(), c.knots.end());
  for (Knot& k : c.knots) {
    std::swap(k.in, k.out);
    k.t = -k.t;
  }
}

/// Opens a closed curve where it closes (the closing segment goes; the unused end handles are kept). End
/// knots that were C² become C¹, so that the runs next to them stay what they were (clamped by those handles
/// instead of by the curve's end conditions) and the shape does not change.
void openCurve(Curve& c, EditReport& report) {
  c.closed = false;
  c.tClose = 0.0;
  for (Knot* k : {&c.knots.front(), &c.knots.back()})
    if (c.kind == CurveKind::Handles && k->mode == KnotMode::C2) {
      k->mode = KnotMode::C1;
      report.modesChanged.push_back(k->id);
    }
}

/// Closes an open curve: its ends merge when they coincide (kMeetRelative of its extent), else a closing
/// segment made of the stored unused handles joins the last knot to the first, t_close = t_last + chord.
Status closeCurve(Curve& c, EditReport& report) {
  const int n = static_cast<int>(c.knots.size());
  const Knot& first = c.knots.front();
  const Knot& last = c.knots.back();
  const double chord = glm::length(last.p - first.p);
  const bool coincide = chord <= kMeetRelative * extentOf(c);
  if (n - (coincide ? 1 : 0) < 3)
    return Error{curveName(c.id) + " has too few knots to close (a closed curve needs 3 distinct knots)"};
  EnforceRequest request;
  if (coincide) {
    // The last knot merges into the first: its in handle becomes the first knot's, t_close its t.
    c.knots.front().in = last.in;
    c.tClose = last.t;
    c.knots.pop_back();
    c.closed = true;
    request.modeFix.push_back(0);
    request.changedSegments.push_back(n - 2);
  } else {
    c.closed = true;
    c.tClose = last.t + chord;
    if (!(c.tClose > last.t)) return Error{curveName(c.id) + ": the closing segment is too short for its t"};
    // The drawn sides stay; the newly used handles are restored to the ends' modes.
    request.pinned.push_back({0, KnotPart::Out});
    request.pinned.push_back({n - 1, KnotPart::In});
    request.changedSegments.push_back(n - 1);
  }
  if (c.kind == CurveKind::Handles) request.lenientModeFix = true;
  return restore(c, request, report);
}

}  // namespace

// ---- Lookups ----------------------------------------------------------------------------------------------

std::optional<KnotLocation> findKnot(const Document& d, std::int64_t knotId) {
  for (std::size_t ci = 0; ci < d.curves.size(); ++ci) {
    const auto& knots = d.curves[ci].knots;
    for (std::size_t ki = 0; ki < knots.size(); ++ki)
      if (knots[ki].id == knotId) return KnotLocation{static_cast<int>(ci), static_cast<int>(ki)};
  }
  return std::nullopt;
}

std::optional<int> findCurve(const Document& d, std::int64_t curveId) {
  for (std::size_t ci = 0; ci < d.curves.size(); ++ci)
    if (d.curves[ci].id == curveId) return static_cast<int>(ci);
  return std::nullopt;
}

bool allFinite(const Document& d) {
  for (double x : {d.view.x0, d.view.y0, d.view.x1, d.view.y1})
    if (!acceptable(x)) return false;
  for (const Curve& c : d.curves) {
    if (!detail::checkCurveNumbers(c).ok()) return false;
    if (!c.closed && !acceptable(c.tClose)) return false;
    for (const auto& t : {c.interpolation.startTangent, c.interpolation.endTangent})
      if (t && !acceptable(*t)) return false;
    if (c.comb.scale && !acceptable(*c.comb.scale)) return false;
    if (!acceptable(c.style.width)) return false;
  }
  return true;
}

// ---- Curves -----------------------------------------------------------------------------------------------

Result<EditReport> addCurve(Document& d, Curve curve) {
  const std::size_t n = curve.knots.size();
  if (n < 2 || (curve.closed && n < 3))
    return Error{std::string("a new ") + (curve.closed ? "closed" : "open") + " curve needs at least " +
                 (curve.closed ? "3" : "2") + " knots (got " + std::to_string(n) + ")"};
  auto first = freshIds(d, static_cast<std::int64_t>(n) + 1);
  if (!first) return first.error();
  EditReport report;
  curve.id = *first;
  report.created.push_back(curve.id);
  for (std::size_t i = 0; i < n; ++i) {
    curve.knots[i].id = *first + 1 + static_cast<std::int64_t>(i);
    report.created.push_back(curve.knots[i].id);
  }
  for (std::size_t i = 1; i < n; ++i)
    if (!(curve.knots[i].t > curve.knots[i - 1].t))
      return Error{"the new curve's knot " + std::to_string(i) + ": t does not increase"};
  EnforceRequest request;
  request.all = true;
  if (auto st = restore(curve, request, report); !st) return st.error();
  Document alone;
  alone.curves.push_back(curve);
  if (auto st = validateDocument(alone); !st) return Error{"the new curve is not valid: " + st.error().message};
  touch(report, curve.id);
  d.curves.push_back(std::move(curve));
  return report;
}

Result<EditReport> appendKnot(Document& d, std::int64_t curveId, bool atStart, Vec2 p, std::optional<Vec2> handle) {
  auto ci = locateCurve(d, curveId);
  if (!ci) return ci.error();
  Curve c = d.curves[*ci];
  if (c.closed) return Error{curveName(curveId) + " is closed: the pen appends to open curves only"};
  if (c.knots.empty()) return Error{curveName(curveId) + " has no knots"};
  if (!acceptable(p) || (handle && !acceptable(*handle)))
    return Error{"the new point must be finite and at most 1e15 in magnitude"};
  const Knot end = atStart ? c.knots.front() : c.knots.back();
  const double chord = glm::length(p - end.p);
  Box<2> box;
  box.add(p);
  if (handle) box.add(*handle);
  const double extent = std::max(extentOf(c), box.extent());
  if (chord <= kCoincidentRelative * extent)
    return Error{"the new point coincides with " + knotName(end.id) + ", the end of " + curveName(curveId)};
  const double t = atStart ? end.t - chord : end.t + chord;
  if (t == end.t) return Error{"the new point is too close to " + knotName(end.id) + " for a distinct t"};
  auto id = freshIds(d, 1);
  if (!id) return id.error();
  Knot k;
  k.id = *id;
  k.p = p;
  k.t = t;
  if (c.kind == CurveKind::Interpolate) {
    k.mode = KnotMode::C2;  // Its handles are derived: only the position counts.
    k.in = k.out = p;
  } else if (handle) {
    k.mode = KnotMode::C1;
    (atStart ? k.in : k.out) = *handle;
    (atStart ? k.out : k.in) = 2.0 * p - *handle;
  } else {
    k.mode = KnotMode::C0;
    k.in = k.out = p;
  }
  EditReport report;
  report.created.push_back(k.id);
  EnforceRequest request;
  if (atStart) {
    c.knots.insert(c.knots.begin(), k);
    request.pinned.push_back({1, KnotPart::Out});  // The old first knot: its drawn side stays.
    request.changedSegments.push_back(0);
  } else {
    c.knots.push_back(k);
    const int e = static_cast<int>(c.knots.size()) - 2;
    request.pinned.push_back({e, KnotPart::In});
    request.changedSegments.push_back(e);
  }
  return commitCurve(d, *ci, std::move(c), request, std::move(report));
}

Result<EditReport> insertKnot(Document& d, std::int64_t curveId, int segment, double u) {
  auto ci = locateCurve(d, curveId);
  if (!ci) return ci.error();
  Curve c = d.curves[*ci];
  const int n = static_cast<int>(c.knots.size()), segs = segmentCount(c);
  if (segment < 0 || segment >= segs)
    return Error{curveName(curveId) + " has no segment " + std::to_string(segment) + " (it has " +
                 std::to_string(segs) + ")"};
  if (!(u > 0.0 && u < 1.0)) return Error{"a knot is inserted at u strictly between 0 and 1"};
  const int j = (segment + 1) % n;
  const double t0 = c.knots[segment].t, dt = intervalOf(c, segment);
  const double t1 = segment + 1 < n ? c.knots[segment + 1].t : c.tClose;
  const double t = t0 + u * dt;
  if (!(t > t0 && t < t1))
    return Error{"segment " + std::to_string(segment) + " of " + curveName(curveId) + " is too short to split at u"};
  auto id = freshIds(d, 1);
  if (!id) return id.error();
  const auto [left, right] = split(detail::segmentOf(c, segment), u);
  Knot k;
  k.id = *id;
  k.p = left.p[3];
  k.in = left.p[2];
  k.out = right.p[1];
  k.t = t;
  const bool bothC2 = c.knots[segment].mode == KnotMode::C2 && c.knots[j].mode == KnotMode::C2;
  k.mode = c.kind == CurveKind::Interpolate || bothC2 ? KnotMode::C2 : KnotMode::C1;
  EditReport report;
  report.created.push_back(k.id);
  c.knots[segment].out = left.p[1];
  c.knots[j].in = right.p[2];
  c.knots.insert(c.knots.begin() + segment + 1, k);
  if (c.kind == CurveKind::Interpolate) {
    if (auto st = deriveInterpolation(c); !st) return st.error();
  }
  if (auto st = checkCurve(c); !st) return st.error();
  touch(report, curveId);
  d.curves[*ci] = std::move(c);
  return report;
}

Result<EditReport> deleteKnots(Document& d, std::span<const std::int64_t> knotIds) {
  // Curve index -> ids to delete there.
  std::map<int, std::set<std::int64_t>> byCurve;
  for (std::int64_t id : knotIds) {
    auto loc = locate(d, id);
    if (!loc) return loc.error();
    byCurve[loc->curve].insert(id);
  }
  EditReport report;
  std::vector<std::pair<int, std::optional<Curve>>> results;  // none = the curve goes
  for (const auto& [ci, ids] : byCurve) {
    Curve c = d.curves[ci];
    touch(report, c.id);
    bool endDropped = false;
    std::set<std::int64_t> mergedAfter;  // Surviving knots whose following segment is a merged one.
    for (std::int64_t id : ids) {
      const int n = static_cast<int>(c.knots.size());
      const int j = static_cast<int>(
          std::find_if(c.knots.begin(), c.knots.end(), [&](const Knot& k) { return k.id == id; }) - c.knots.begin());
      mergedAfter.erase(id);
      if (n <= 1) {
        c.knots.clear();
        break;
      }
      if (!c.closed && (j == 0 || j == n - 1)) {
        c.knots.erase(c.knots.begin() + j);  // An end: its segment goes.
        endDropped = true;
        continue;
      }
      const int pj = (j - 1 + n) % n, nj = (j + 1) % n;
      const double before = intervalOf(c, pj), after = intervalOf(c, j), merged = before + after;
      if (c.kind == CurveKind::Handles) {
        Knot& a = c.knots[pj];
        Knot& b = c.knots[nj];
        a.out = a.p + (merged / before) * (a.out - a.p);
        b.in = b.p + (merged / after) * (b.in - b.p);
      }
      if (c.closed && j == 0) c.tClose += c.knots[1].t - c.knots[0].t;  // Knot 1 becomes the first.
      mergedAfter.insert(c.knots[pj].id);
      c.knots.erase(c.knots.begin() + j);
    }
    if (c.knots.size() < 2) {
      results.emplace_back(ci, std::nullopt);
      continue;
    }
    const bool opened = c.closed && c.knots.size() < 3;
    if (opened) openCurve(c, report);
    EnforceRequest request;
    for (std::int64_t id : mergedAfter) {
      const auto it = std::find_if(c.knots.begin(), c.knots.end(), [&](const Knot& k) { return k.id == id; });
      const int i = static_cast<int>(it - c.knots.begin());
      if (it != c.knots.end() && i < segmentCount(c)) request.changedSegments.push_back(i);
    }
    // A C2 end knot's run now ends at the new end (its end condition): re-solve it.
    if (endDropped || opened) {
      if (c.knots.front().mode == KnotMode::C2) request.changedSegments.push_back(0);
      if (c.knots.back().mode == KnotMode::C2) request.changedSegments.push_back(segmentCount(c) - 1);
    }
    if (auto st = restore(c, request, report); !st) return st.error();
    results.emplace_back(ci, std::move(c));
  }
  for (auto& [ci, c] : results)
    if (c) d.curves[ci] = std::move(*c);
  for (auto it = results.rbegin(); it != results.rend(); ++it)
    if (!it->second) d.curves.erase(d.curves.begin() + it->first);
  return report;
}

Result<EditReport> setMode(Document& d, std::span<const std::int64_t> knotIds, KnotMode mode) {
  std::map<int, std::vector<int>> byCurve;
  for (std::int64_t id : knotIds) {
    auto loc = locate(d, id);
    if (!loc) return loc.error();
    const Curve& c = d.curves[loc->curve];
    if (c.kind == CurveKind::Interpolate)
      return Error{knotName(id) + " belongs to " + curveName(c.id) +
                   ", an interpolate curve: its knots have no modes to set (switch it to handles first)"};
    byCurve[loc->curve].push_back(loc->knot);
  }
  EditReport report;
  std::vector<std::pair<int, Curve>> results;
  for (auto& [ci, indices] : byCurve) {
    Curve c = d.curves[ci];
    EnforceRequest request;
    for (int i : indices) {
      c.knots[i].mode = mode;
      request.modeFix.push_back(i);
    }
    if (auto st = restore(c, request, report); !st) return st.error();
    touch(report, c.id);
    results.emplace_back(ci, std::move(c));
  }
  for (auto& [ci, c] : results) d.curves[ci] = std::move(c);
  return report;
}

Result<EditReport> breakAt(Document& d, std::int64_t knotId) {
  auto loc = locate(d, knotId);
  if (!loc) return loc.error();
  Curve c = d.curves[loc->curve];
  const int n = static_cast<int>(c.knots.size()), j = loc->knot;
  if (!c.closed && (j == 0 || j == n - 1))
    return Error{knotName(knotId) + " is an end of an open curve: nothing to break"};
  EditReport report;
  // A C2 knot at a new end would change the runs next to it (an end condition instead of a clamp): it
  // becomes C1 so that the shape stays.
  auto endMode = [&](Knot& k) {
    if (c.kind == CurveKind::Handles && k.mode == KnotMode::C2) {
      k.mode = KnotMode::C1;
      return true;
    }
    return false;
  };
  if (c.closed) {
    auto id = freshIds(d, 1);
    if (!id) return id.error();
    const double period = c.tClose - c.knots[0].t;
    std::vector<Knot> knots;
    knots.reserve(n + 1);
    for (int s = 0; s < n; ++s) {
      Knot k = c.knots[(j + s) % n];
      if (j + s >= n) k.t += period;
      knots.push_back(k);
    }
    Knot copy = c.knots[j];
    copy.id = *id;
    copy.t = c.knots[j].t + period;
    knots.push_back(copy);
    if (endMode(knots.front())) report.modesChanged.push_back(knotId);
    endMode(knots.back());
    c.knots = std::move(knots);
    c.closed = false;
    c.tClose = 0.0;
    report.created.push_back(*id);
    if (c.kind == CurveKind::Interpolate)
      if (auto st = deriveInterpolation(c); !st) return st.error();
    if (auto st = checkCurve(c); !st) return st.error();
    touch(report, c.id);
    d.curves[loc->curve] = std::move(c);
    return report;
  }
  auto ids = freshIds(d, 2);
  if (!ids) return ids.error();
  Curve second = c;
  second.id = *ids;
  second.knots.assign(c.knots.begin() + j, c.knots.end());
  second.knots.front().id = *ids + 1;
  c.knots.resize(j + 1);
  if (endMode(c.knots.back())) report.modesChanged.push_back(knotId);
  endMode(second.knots.front());
  report.created.push_back(second.id);
  report.created.push_back(second.knots.front().id);
  if (c.kind == CurveKind::Interpolate) {
    if (auto st = deriveInterpolation(c); !st) return st.error();
    if (auto st = deriveInterpolation(second); !st) return st.error();
  }
  if (auto st = checkCurve(c); !st) return st.error();
  if (auto st = checkCurve(second); !st) return st.error();
  touch(report, c.id);
  touch(report, second.id);
  const int at = loc->curve;
  d.curves[at] = std::move(c);
  d.curves.insert(d.curves.begin() + at + 1, std::move(second));
  return report;
}

Result<EditReport> join(Document& d, std::int64_t knotA, std::int64_t knotB) {
  auto la = locate(d, knotA);
  if (!la) return la.error();
  auto lb = locate(d, knotB);
  if (!lb) return lb.error();
  if (knotA == knotB) return Error{"a knot cannot be joined to itself (" + knotName(knotA) + ")"};
  auto isEnd = [&](const KnotLocation& l) {
    const Curve& c = d.curves[l.curve];
    return !c.closed && (l.knot == 0 || l.knot + 1 == static_cast<int>(c.knots.size()));
  };
  for (const auto& [id, l] : {std::pair{knotA, *la}, std::pair{knotB, *lb}})
    if (!isEnd(l)) return Error{knotName(id) + " is not an end of an open curve: only ends join"};
  EditReport report;
  if (la->curve == lb->curve) {
    Curve c = d.curves[la->curve];
    if (auto st = closeCurve(c, report); !st) return st.error();
    touch(report, c.id);
    d.curves[la->curve] = std::move(c);
    return report;
  }
  Curve a = d.curves[la->curve];
  Curve b = d.curves[lb->curve];
  const bool append = la->knot != 0;  // knotA is the last knot of a: b follows it; else b comes before a.
  // Orient b so that knotB meets knotA: b's first knot when appending, its last when prepending.
  if ((lb->knot == 0) != append) reverse(b);
  Knot& ka = append ? a.knots.back() : a.knots.front();
  const Knot& kb = append ? b.knots.front() : b.knots.back();
  Box<2> box;
  for (const Curve* c : {&a, &b})
    for (const Knot& k : c->knots) {
      box.add(k.p);
      box.add(k.in);
      box.add(k.out);
    }
  const double chord = glm::length(kb.p - ka.p);
  const bool coincide = chord <= kMeetRelative * box.extent();
  const double shift = append ? ka.t + (coincide ? 0.0 : chord) - kb.t : ka.t - (coincide ? 0.0 : chord) - kb.t;
  for (Knot& k : b.knots) k.t += shift;
  EnforceRequest request;
  request.lenientModeFix = true;
  auto setC0 = [&](Knot& k) {
    if (k.mode != KnotMode::C0 && a.kind == CurveKind::Handles) {
      k.mode = KnotMode::C0;
      report.modesChanged.push_back(k.id);
    }
  };
  if (coincide) {
    // knotB merges into knotA: knotA takes knotB's handle on the far side.
    if (append) {
      ka.out = kb.out;
    } else {
      ka.in = kb.in;
    }
    if (append) {
      b.knots.erase(b.knots.begin());
    } else {
      b.knots.pop_back();
    }
  } else {
    // A straight segment between the two ends, which become corners so that it stays straight.
    Knot& kb2 = append ? b.knots.front() : b.knots.back();
    const Vec2 from = append ? ka.p : kb2.p, to = append ? kb2.p : ka.p;
    Vec2& h1 = append ? ka.out : kb2.out;
    Vec2& h2 = append ? kb2.in : ka.in;
    h1 = from + (to - from) / 3.0;
    h2 = from + 2.0 * (to - from) / 3.0;
    setC0(ka);
    setC0(kb2);
  }
  const int joinedAt = append ? static_cast<int>(a.knots.size()) - 1 : static_cast<int>(b.knots.size());
  std::vector<Knot> knots;
  knots.reserve(a.knots.size() + b.knots.size());
  const Curve& head = append ? a : b;
  const Curve& tail = append ? b : a;
  knots.insert(knots.end(), head.knots.begin(), head.knots.end());
  knots.insert(knots.end(), tail.knots.begin(), tail.knots.end());
  a.knots = std::move(knots);
  if (coincide) {
    request.modeFix.push_back(joinedAt);
  } else {
    request.changedSegments.push_back(append ? joinedAt : joinedAt - 1);
  }
  if (auto st = restore(a, request, report); !st) return st.error();
  touch(report, a.id);
  touch(report, b.id);
  const int ia = la->curve, ib = lb->curve;
  d.curves[ia] = std::move(a);
  d.curves.erase(d.curves.begin() + ib);
  return report;
}

Result<EditReport> setClosed(Document& d, std::int64_t curveId, bool closed) {
  auto ci = locateCurve(d, curveId);
  if (!ci) return ci.error();
  Curve c = d.curves[*ci];
  EditReport report;
  if (c.closed == closed) return report;
  if (closed) {
    if (auto st = closeCurve(c, report); !st) return st.error();
  } else {
    openCurve(c, report);
    if (c.kind == CurveKind::Interpolate)
      if (auto st = deriveInterpolation(c); !st) return st.error();
    if (auto st = checkCurve(c); !st) return st.error();
  }
  touch(report, c.id);
  d.curves[*ci] = std::move(c);
  return report;
}

Result<EditReport> movePoints(Document& d, std::span<const PointMove> moves) {
  std::map<int, std::vector<std::pair<int, const PointMove*>>> byCurve;
  for (const PointMove& m : moves) {
    auto loc = locate(d, m.knot);
    if (!loc) return loc.error();
    if (!acceptable(m.to)) return Error{knotName(m.knot) + ": a point must be finite and at most 1e15 in magnitude"};
    if (m.part != KnotPart::Point && d.curves[loc->curve].kind == CurveKind::Interpolate)
      return Error{knotName(m.knot) + " belongs to an interpolate curve: its handles are derived"};
    byCurve[loc->curve].emplace_back(loc->knot, &m);
  }
  EditReport report;
  std::vector<std::pair<int, Curve>> results;
  for (auto& [ci, list] : byCurve) {
    Curve c = d.curves[ci];
    EnforceRequest request;
    // Knots first (they carry their handles), then handles, so that a handle moved with its knot lands
    // exactly where it was put.
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& [i, m] : list) {
        if ((m->part == KnotPart::Point) != (pass == 0)) continue;
        Knot& k = c.knots[i];
        switch (m->part) {
          case KnotPart::Point: {
            const Vec2 offset = m->to - k.p;
            k.p = m->to;
            k.in += offset;
            k.out += offset;
            break;
          }
          case KnotPart::In:
            k.in = m->to;
            break;
          case KnotPart::Out:
            k.out = m->to;
            break;
        }
        request.moved.push_back({i, m->part});
      }
    if (auto st = restore(c, request, report); !st) return st.error();
    touch(report, c.id);
    results.emplace_back(ci, std::move(c));
  }
  for (auto& [ci, c] : results) d.curves[ci] = std::move(c);
  return report;
}

Result<EditReport> setKnotT(Document& d, std::int64_t knotId, double t) {
  auto loc = locate(d, knotId);
  if (!loc) return loc.error();
  Curve c = d.curves[loc->curve];
  if (c.kind == CurveKind::Interpolate)
    return Error{knotName(knotId) + " belongs to an interpolate curve: its t comes from the parameterization"};
  if (!acceptable(t)) return Error{knotName(knotId) + ": t must be finite and at most 1e15 in magnitude"};
  const int n = static_cast<int>(c.knots.size()), j = loc->knot;
  const double old = c.knots[j].t;
  const bool hasLeft = j > 0 || c.closed, hasRight = j + 1 < n || c.closed;
  const int leftSeg = j > 0 ? j - 1 : n - 1;
  const double leftOld = hasLeft ? intervalOf(c, leftSeg) : 1.0, rightOld = hasRight ? intervalOf(c, j) : 1.0;
  c.knots[j].t = t;
  // A closed curve's first knot moves the closing knot (t_close) with it, so both of its intervals change.
  if (c.closed && j == 0) c.tClose += t - old;
  const double leftNew = hasLeft ? intervalOf(c, leftSeg) : 1.0, rightNew = hasRight ? intervalOf(c, j) : 1.0;
  if (!(leftNew > 0.0) || !(rightNew > 0.0) || !acceptable(c.tClose)) {
    const Curve& before = d.curves[loc->curve];
    const std::string lo = j > 0 ? shortest(before.knots[j - 1].t) : c.closed ? "the last t - period" : "-inf";
    const std::string hi = j + 1 < n ? shortest(before.knots[j + 1].t) : c.closed ? "t_close" : "+inf";
    return Error{knotName(knotId) + ": t must stay strictly between its neighbours' t (" + lo + " < t < " + hi + ")"};
  }
  EnforceRequest request;
  if (hasLeft) {
    const int s = j > 0 ? j - 1 : n - 1;
    rescaleSegment(c, s, leftNew / leftOld);
    request.changedSegments.push_back(s);
  }
  if (hasRight) {
    rescaleSegment(c, j, rightNew / rightOld);
    request.changedSegments.push_back(j);
  }
  EditReport report;
  return commitCurve(d, loc->curve, std::move(c), request, std::move(report));
}

Result<EditReport> setInterval(Document& d, std::int64_t knotId, double delta) {
  auto loc = locate(d, knotId);
  if (!loc) return loc.error();
  Curve c = d.curves[loc->curve];
  if (c.kind == CurveKind::Interpolate)
    return Error{knotName(knotId) + " belongs to an interpolate curve: its intervals come from the parameterization"};
  const int n = static_cast<int>(c.knots.size()), j = loc->knot;
  if (!c.closed && j == n - 1)
    return Error{knotName(knotId) + " is the last knot of open " + curveName(c.id) + ": no interval after it"};
  if (!(delta > 0.0) || !acceptable(delta))
    return Error{knotName(knotId) + ": an interval must be positive, finite and at most 1e15"};
  const double old = intervalOf(c, j), change = delta - old;
  for (int i = j + 1; i < n; ++i) c.knots[i].t += change;
  if (c.closed) c.tClose = j + 1 < n ? c.tClose + change : c.knots[j].t + delta;
  const double now = intervalOf(c, j);
  if (!(now > 0.0)) return Error{knotName(knotId) + ": the interval is too short for the knots' t"};
  rescaleSegment(c, j, now / old);
  EnforceRequest request;
  request.changedSegments.push_back(j);
  EditReport report;
  return commitCurve(d, loc->curve, std::move(c), request, std::move(report));
}

Result<EditReport> setKind(Document& d, std::int64_t curveId, CurveKind kind) {
  auto ci = locateCurve(d, curveId);
  if (!ci) return ci.error();
  Curve c = d.curves[*ci];
  EditReport report;
  if (c.kind == kind) return report;
  c.kind = kind;
  for (Knot& k : c.knots)
    if (k.mode != KnotMode::C2) {
      k.mode = KnotMode::C2;
      report.modesChanged.push_back(k.id);
    }
  if (kind == CurveKind::Interpolate) {
    if (auto st = deriveInterpolation(c); !st) return st.error();
  }
  // To handles: every knot C2 with the derived handles as they are, which is already the C2 spline of those
  // knots and end conditions, so nothing is re-solved and the shape is kept bit for bit.
  if (auto st = checkCurve(c); !st) return st.error();
  touch(report, c.id);
  d.curves[*ci] = std::move(c);
  return report;
}

Result<EditReport> setInterpolation(Document& d, std::int64_t curveId, const InterpolationSettings& settings) {
  auto ci = locateCurve(d, curveId);
  if (!ci) return ci.error();
  for (const auto& t : {settings.startTangent, settings.endTangent})
    if (t && !acceptable(*t)) return Error{"a clamped tangent must be finite and at most 1e15 in magnitude"};
  Curve c = d.curves[*ci];
  c.interpolation = settings;
  EditReport report;
  EnforceRequest request;
  if (!c.closed && c.kind == CurveKind::Handles) {
    // The end conditions act on C2 runs that reach an end of the curve.
    if (c.knots.front().mode == KnotMode::C2) request.changedSegments.push_back(0);
    if (c.knots.back().mode == KnotMode::C2) request.changedSegments.push_back(segmentCount(c) - 1);
  }
  return commitCurve(d, *ci, std::move(c), request, std::move(report));
}

}  // namespace continuum::core
