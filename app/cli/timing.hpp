// The timing rule of the `bench` verbs (FORMAT.md): the median of at least 5 samples and at least 0.5 s in all.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <vector>

namespace continuum::cli {

using Clock = std::chrono::steady_clock;

inline double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

/// The median of `times` (which it reorders; not empty).
inline double median(std::vector<double>& times) {
  std::nth_element(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(times.size() / 2), times.end());
  return times[times.size() / 2];
}

/// The median seconds per operation of `once` (which performs `perCall` operations), timed in samples of
/// enough calls to last about a millisecond each (one call of a small input takes well under a microsecond,
/// below what a clock reading resolves), until there are >= 5 samples and >= 0.5 s in all.
template <class F>
double medianSeconds(F&& once, int perCall = 1) {
  constexpr double kSampleSeconds = 1e-3;
  constexpr double kTotalSeconds = 0.5;
  constexpr std::size_t kMinSamples = 5;
  const auto first = Clock::now();
  once();
  const double single = std::max(seconds(Clock::now() - first), 1e-9);
  const int calls = static_cast<int>(std::clamp(kSampleSeconds / single, 1.0, 1e6));
  std::vector<double> times;
  const auto begin = Clock::now();
  while (times.size() < kMinSamples || seconds(Clock::now() - begin) < kTotalSeconds) {
    const auto t0 = Clock::now();
    for (int i = 0; i < calls; ++i) once();
    times.push_back(seconds(Clock::now() - t0) / (static_cast<double>(calls) * perCall));
  }
  return median(times);
}

}  // namespace continuum::cli
