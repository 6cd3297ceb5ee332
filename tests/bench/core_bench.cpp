// Google Benchmark cases for the speed goals of issue 3 (the README's table comes from
// tests/scripts/bench_vs_scipy.py, which times `continuum bench` against scipy in one run):
//   BM_Fit/{2D,3D}/{natural,bessel,clamped,not-a-knot,quadratic,closed}/n   n = 1e3 ... 1e6, chordal
//       parameterization + solve + Bezier points written into buffers sized before timing (as `bench fit`).
//   BM_Drag/{2D,3D}/{natural,closed}/100000   IncrementalSpline::moveKnot of knot n/2 by +-1e-3 x extent.
//   BM_FlattenWithCurvature/{2D,3D}/10000     a polyline with curvature, 16 samples per segment, into a
//       preallocated buffer through core's Bezier evaluate() and curvature().
//   BM_FlattenWithCurvatureCubic/{2D,3D}/10000   the same work done inline for cubics (power-basis
//       derivatives, no allocation): the headroom a fixed-degree path in core would have.
// Inputs are deterministic random walks (steps of length 0.5 ... 1.5 in uniformly random directions).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/curvature.hpp"
#include "core/incremental_spline.hpp"
#include "core/interpolation.hpp"
#include "core/parameterization.hpp"

namespace {

using continuum::core::EndCondition;
using continuum::core::EndSpec;
using continuum::core::Parameterization;
using continuum::core::Vec;

/// SplitMix64: a tiny generator whose output does not depend on the standard library's distributions.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

/// A random walk of n points, cached per (dimension, n) so every case at that size times the same data.
template <int D>
const std::vector<Vec<D>>& randomWalk(std::int64_t n) {
  static std::map<std::int64_t, std::vector<Vec<D>>> cache;
  auto [it, inserted] = cache.try_emplace(n);
  if (!inserted) return it->second;
  SplitMix rng{0x5eed0000ULL + static_cast<std::uint64_t>(D)};
  auto& points = it->second;
  points.resize(static_cast<size_t>(n));
  Vec<D> p(0.0);
  for (auto& q : points) {
    q = p;
    const double length = 0.5 + rng.uniform();
    Vec<D> step(0.0);
    if constexpr (D == 2) {
      const double a = 2.0 * std::numbers::pi * rng.uniform();
      step = Vec<D>(std::cos(a), std::sin(a));
    } else {
      const double z = 2.0 * rng.uniform() - 1.0, a = 2.0 * std::numbers::pi * rng.uniform();
      const double r = std::sqrt(1.0 - z * z);
      step = Vec<D>(r * std::cos(a), r * std::sin(a), z);
    }
    p += length * step;
  }
  return points;
}

struct FitCase {
  const char* name;
  EndCondition end;
  bool closed;
};

constexpr FitCase kFitCases[] = {
    {"natural", EndCondition::Natural, false},     {"bessel", EndCondition::Bessel, false},
    {"clamped", EndCondition::Clamped, false},     {"not-a-knot", EndCondition::NotAKnot, false},
    {"quadratic", EndCondition::Quadratic, false}, {"closed", EndCondition::Natural, true},
};

/// End specs for an open fit; clamped ends get the unit chord directions (dx/dt under chordal knots).
template <int D>
void endSpecs(const std::vector<Vec<D>>& points, EndCondition c, EndSpec<D>& start, EndSpec<D>& end) {
  start.condition = end.condition = c;
  if (c != EndCondition::Clamped) return;
  const size_t n = points.size();
  start.tangent = glm::normalize(points[1] - points[0]);
  end.tangent = glm::normalize(points[n - 1] - points[n - 2]);
}

/// What `bench fit` times: parameterization + solve + Bezier points, buffers grown by a warm-up solve.
template <int D>
void BM_Fit(benchmark::State& state, FitCase fc) {
  const auto& points = randomWalk<D>(state.range(0));
  EndSpec<D> start, end;
  endSpecs<D>(points, fc.end, start, end);
  const size_t segments = fc.closed ? points.size() : points.size() - 1;
  std::vector<double> delta;
  delta.reserve(segments);
  continuum::core::InterpolationWorkspace<D> work;
  std::vector<Vec<D>> out(3 * segments + 1);
  auto solve = [&] {
    const auto st = continuum::core::parameterIntervalsInto<D>(points, Parameterization::Chordal, fc.closed, delta);
    if (!st) return false;
    continuum::core::interpolateCubicInto<D>(points, delta, start, end, fc.closed, work, out);
    return true;
  };
  if (!solve()) {
    state.SkipWithError("the parameterization refused the data");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

/// `bench drag`'s loop: knot n/2 moved by +-1e-3 x extent alternately, spline brought up to date.
template <int D>
void BM_Drag(benchmark::State& state, bool closed) {
  const auto& points = randomWalk<D>(state.range(0));
  EndSpec<D> start, end;
  auto spline = continuum::core::IncrementalSpline<D>::create(points, Parameterization::Chordal, start, end, closed);
  if (!spline) {
    state.SkipWithError(spline.error().message.c_str());
    return;
  }
  continuum::core::Box<D> box;
  for (const auto& p : points) box.add(p);
  const int j = static_cast<int>(points.size() / 2);
  Vec<D> offset(0.0);
  offset[0] = 1e-3 * box.extent();
  const Vec<D> home = points[j];
  bool plus = false;
  long rows = 0;
  for (auto _ : state) {
    plus = !plus;
    auto up = spline->moveKnot(j, plus ? home + offset : home - offset);
    if (!up) {
      state.SkipWithError("the move was refused");
      return;
    }
    rows += up->rows;
    benchmark::DoNotOptimize(spline->bezierPoints().data());
  }
  state.counters["rows"] = benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kAvgIterations);
}

template <int D>
struct FlatSample {
  Vec<D> point;
  double kappa;
};

/// A fitted spline of `segments` segments in the general (per-segment) form, built once per size.
template <int D>
const continuum::core::BezierSpline<D>& fittedSpline(std::int64_t segments) {
  static std::map<std::int64_t, continuum::core::BezierSpline<D>> cache;
  auto [it, inserted] = cache.try_emplace(segments);
  if (inserted) {
    const auto& points = randomWalk<D>(segments + 1);
    auto delta = continuum::core::parameterIntervals<D>(points, Parameterization::Chordal, false);
    auto c = continuum::core::interpolateCubicIntervals<D>(points, *delta, {}, {}, false);
    it->second = continuum::core::toBezierSpline(*c);
  }
  return it->second;
}

constexpr int kSamplesPerSegment = 16;

/// Polyline + curvature through core's general-degree evaluate() and curvature().
template <int D>
void BM_FlattenWithCurvature(benchmark::State& state) {
  const auto& spline = fittedSpline<D>(state.range(0));
  const int n = spline.segmentCount();
  std::vector<FlatSample<D>> out(static_cast<size_t>(kSamplesPerSegment) * n + 1);
  for (auto _ : state) {
    FlatSample<D>* o = out.data();
    for (const auto& seg : spline.segments) {
      for (int s = 0; s < kSamplesPerSegment; ++s) {
        const double u = static_cast<double>(s) / kSamplesPerSegment;
        *o++ = {continuum::core::evaluate(seg, u), continuum::core::curvature(seg, u).value_or(0.0)};
      }
    }
    const auto& last = spline.segments.back();
    *o = {last.p.back(), continuum::core::curvature(last, 1.0).value_or(0.0)};
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
}

/// kappa = |x' x x''| / |x'|^3 (signed in 2D); 0 where the velocity vanishes.
inline double kappaOf(const Vec<2>& v, const Vec<2>& a) {
  const double speed = glm::length(v);
  return speed > 0.0 ? (v.x * a.y - v.y * a.x) / (speed * speed * speed) : 0.0;
}
inline double kappaOf(const Vec<3>& v, const Vec<3>& a) {
  const double speed = glm::length(v);
  return speed > 0.0 ? glm::length(glm::cross(v, a)) / (speed * speed * speed) : 0.0;
}

/// The same samples from the flat 3n + 1 Bezier points: per segment the power basis
/// x(u) = p0 + u (c1 + u (c2 + u c3)), x' = c1 + u (2 c2 + 3 u c3), x'' = 2 c2 + 6 u c3.
template <int D>
void BM_FlattenWithCurvatureCubic(benchmark::State& state) {
  const auto& spline = fittedSpline<D>(state.range(0));
  std::vector<Vec<D>> b;
  b.reserve(3 * spline.segments.size() + 1);
  for (const auto& seg : spline.segments) b.insert(b.end(), seg.p.begin(), seg.p.end() - 1);
  b.push_back(spline.segments.back().p.back());
  const int n = spline.segmentCount();
  std::vector<FlatSample<D>> out(static_cast<size_t>(kSamplesPerSegment) * n + 1);
  for (auto _ : state) {
    FlatSample<D>* o = out.data();
    Vec<D> lastV(0.0), lastA(0.0);
    for (int i = 0; i < n; ++i) {
      const Vec<D>& p0 = b[3 * i];
      const Vec<D> c1 = 3.0 * (b[3 * i + 1] - p0);
      const Vec<D> c2 = 3.0 * (b[3 * i + 2] - 2.0 * b[3 * i + 1] + p0);
      const Vec<D> c3 = b[3 * i + 3] - p0 + 3.0 * (b[3 * i + 1] - b[3 * i + 2]);
      for (int s = 0; s < kSamplesPerSegment; ++s) {
        const double u = static_cast<double>(s) / kSamplesPerSegment;
        const Vec<D> v = c1 + u * (2.0 * c2 + (3.0 * u) * c3);
        const Vec<D> a = 2.0 * c2 + (6.0 * u) * c3;
        *o++ = {p0 + u * (c1 + u * (c2 + u * c3)), kappaOf(v, a)};
      }
      lastV = c1 + 2.0 * c2 + 3.0 * c3;
      lastA = 2.0 * c2 + 6.0 * c3;
    }
    *o = {b.back(), kappaOf(lastV, lastA)};
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(out.size()));
}

template <int D>
void registerAll() {
  const std::string dim = std::to_string(D) + "D";
  for (const FitCase& fc : kFitCases) {
    benchmark::RegisterBenchmark(("BM_Fit/" + dim + "/" + fc.name).c_str(), BM_Fit<D>, fc)
        ->RangeMultiplier(10)
        ->Range(1000, 1000000)
        ->Unit(benchmark::kMillisecond)
        ->MinTime(0.05);
  }
  for (bool closed : {false, true}) {
    benchmark::RegisterBenchmark(("BM_Drag/" + dim + (closed ? "/closed" : "/natural")).c_str(), BM_Drag<D>, closed)
        ->Arg(100000)
        ->Unit(benchmark::kMicrosecond)
        ->MinTime(0.05);
  }
  benchmark::RegisterBenchmark(("BM_FlattenWithCurvature/" + dim).c_str(), BM_FlattenWithCurvature<D>)
      ->Arg(10000)
      ->Unit(benchmark::kMillisecond)
      ->MinTime(0.05);
  benchmark::RegisterBenchmark(("BM_FlattenWithCurvatureCubic/" + dim).c_str(), BM_FlattenWithCurvatureCubic<D>)
      ->Arg(10000)
      ->Unit(benchmark::kMillisecond)
      ->MinTime(0.05);
}

}  // namespace

int main(int argc, char** argv) {
  registerAll<2>();
  registerAll<3>();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
