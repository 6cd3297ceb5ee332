#include "core/c2_runs.hpp"

#include "core/interpolation.hpp"

namespace continuum::core {
namespace {

/// Interval i of a curve: t_{i+1} - t_i, the closing one tClose - t_{n-1}.
double interval(const Curve& c, int i) {
  const int n = static_cast<int>(c.knots.size());
  return i + 1 < n ? c.knots[i + 1].t - c.knots[i].t : c.tClose - c.knots[n - 1].t;
}

}  // namespace

std::vector<C2Run> findC2Runs(const Curve& c) {
  const int n = static_cast<int>(c.knots.size());
  auto isC2 = [&](int i) { return c.knots[((i % n) + n) % n].mode == KnotMode::C2; };
  std::vector<C2Run> runs;
  int total = 0;
  for (int i = 0; i < n; ++i) total += isC2(i);
  if (total == 0) return runs;
  if (c.closed && total == n) return {C2Run{0, n, true}};
  // Start at a non-C² knot when closed, so no run is split by the wrap.
  int start = 0;
  if (c.closed)
    while (isC2(start)) ++start;
  for (int s = 0; s < n;) {
    const int i = start + s;
    if (!isC2(i) || (!c.closed && i >= n)) {
      ++s;
      continue;
    }
    int count = 0;
    while (s + count < n && isC2(i + count) && (c.closed || i + count < n)) ++count;
    runs.push_back(C2Run{c.closed ? i % n : i, count, false});
    s += count;
  }
  return runs;
}

Status solveC2Run(Curve& c, const C2Run& run) {
  const int n = static_cast<int>(c.knots.size());
  auto at = [&](int i) -> Knot& { return c.knots[((i % n) + n) % n]; };
  if (run.count <= 0) return Ok{};
  // Only the intervals the run uses are checked, so that re-solving one short run of a long curve stays
  // proportional to the run.
  auto checkInterval = [&](int i) -> Status {
    if (i + 1 < n) {
      if (!(c.knots[i + 1].t > c.knots[i].t)) return Error{"knot " + std::to_string(i + 1) + ": t does not increase"};
    } else if (!(c.tClose > c.knots[n - 1].t)) {
      return Error{"t_close does not exceed the last knot's t"};
    }
    return Ok{};
  };

  if (run.wholeClosedCurve) {
    for (int i = 0; i < n; ++i)
      if (auto st = checkInterval(i); !st) return st;
    std::vector<Vec2> pts;
    std::vector<double> delta;
    for (int i = 0; i < n; ++i) {
      pts.push_back(c.knots[i].p);
      delta.push_back(interval(c, i));
    }
    auto s = interpolateCubicIntervals<2>(pts, delta, {}, {}, true);
    if (!s) return s.error();
    for (int i = 0; i < n; ++i) {
      c.knots[i].out = s->points[3 * i + 1];
      c.knots[i].in = s->points[(3 * i + 3 * n - 1) % (3 * n)];
    }
    return Ok{};
  }

  // The interpolated stretch runs from the non-C² neighbour before the run (if any) to the one after it.
  const int first = run.first, last = run.first + run.count - 1;
  const bool openStart = !c.closed && first == 0, openEnd = !c.closed && last == n - 1;
  const int from = openStart ? first : first - 1, to = openEnd ? last : last + 1;
  if (to == from) return Ok{};  // A lone C² knot that is the only knot: nothing to solve.
  for (int i = from; i < to; ++i)
    if (auto st = checkInterval(((i % n) + n) % n); !st) return st;
  std::vector<Vec2> pts;
  std::vector<double> delta;
  for (int i = from; i <= to; ++i) {
    pts.push_back(at(i).p);
    if (i < to) delta.push_back(interval(c, ((i % n) + n) % n));
  }
  EndSpec<2> start, end;
  if (openStart) {
    start.condition = c.interpolation.end[0];
    start.tangent = c.interpolation.startTangent;
  } else {
    // The neighbour's out handle sets the velocity there: m = 3 (out - k) / Delta.
    start.condition = EndCondition::Clamped;
    start.tangent = 3.0 * (at(from).out - at(from).p) / delta.front();
  }
  if (openEnd) {
    end.condition = c.interpolation.end[1];
    end.tangent = c.interpolation.endTangent;
  } else {
    end.condition = EndCondition::Clamped;
    end.tangent = 3.0 * (at(to).p - at(to).in) / delta.back();
  }
  auto s = interpolateCubicIntervals<2>(pts, delta, start, end, false);
  if (!s) return s.error();
  const int segments = to - from;
  for (int i = first; i <= last; ++i) {
    const int local = i - from;  // Knot index within the stretch.
    if (local < segments) at(i).out = s->points[3 * local + 1];
    if (local > 0) at(i).in = s->points[3 * local - 1];
  }
  return Ok{};
}

Status solveC2Runs(Curve& c) {
  Curve copy = c;
  for (const C2Run& run : findC2Runs(copy))
    if (auto st = solveC2Run(copy, run); !st) return st;
  c = std::move(copy);
  return Ok{};
}

}  // namespace continuum::core
