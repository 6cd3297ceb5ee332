// `continuum bench fit FILE ...` and `continuum bench drag FILE ...` (FORMAT.md): timings of the fit and of
// an incremental drag, each against the baseline FORMAT.md names, measured in the same run.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <variant>

#include <glm/geometric.hpp>

#include "app/cli/args.hpp"
#include "app/cli/timing.hpp"
#include "app/cli/verbs.hpp"
#include "core/incremental_spline.hpp"
#include "core/io/fit_io.hpp"
#include "core/parameterization.hpp"

namespace continuum::cli {
namespace {

constexpr const char* kBenchUsage =
    "usage: continuum bench fit FILE [--param P] [--end E] [--closed]\n"
    "       continuum bench drag FILE [--param P] [--end E] [--closed]\n"
    "\n"
    "FILE is a fit input (see `continuum fit --help`); it is read once, outside the timing.\n"
    "  fit    times parameterization + solve + writing the Bezier points into buffers allocated before the\n"
    "         timing (a warm-up solve excluded): median of >= 5 repetitions and >= 0.5 s in all.\n"
    "         Prints: fit n=<points> median_s=<seconds>\n"
    "  drag   moves knot floor(n/2) by +-1e-3 x extent alternately and brings the spline up to date\n"
    "         incrementally; checks the result against a full re-solve (1e-12 x extent) and times that full\n"
    "         re-solve too. Prints: drag n=<points> median_s=<seconds per move> full_s=<seconds>\n"
    "  edit   (continuum bench edit --help) one pointer move of a drag in the editor, model and scene\n"
    "Exit codes: 0 success, 2 usage or input error, 1 internal failure (including a failed check).\n";

using core::Vec;

template <int D>
struct FullSolver {
  std::vector<Vec<D>> const* points;
  const core::FitSettings* settings;
  core::EndSpec<D> ends[2];
  std::vector<double> delta;
  core::InterpolationWorkspace<D> work;
  std::vector<Vec<D>> out;

  core::Status run() {
    auto st = core::parameterIntervalsInto<D>(*points, settings->parameterization, settings->closed, delta);
    if (!st) return st;
    core::interpolateCubicInto<D>(*points, delta, ends[0], ends[1], settings->closed, work, out);
    return core::Ok{};
  }
};

template <int D>
int benchFit(const std::vector<Vec<D>>& points, const core::FitInput& in, const core::FitSettings& s, std::ostream& out,
             std::ostream& err) {
  // The full checks once, outside the timing (they also refuse bad input with the fit's messages).
  auto checked = core::fit(in, s);
  if (!checked) {
    err << "bench: " << checked.error().message << "\n";
    return 2;
  }
  auto ends = core::fitEnds<D>(in, s);
  if (!ends) {
    err << "bench: " << ends.error().message << "\n";
    return 2;
  }
  FullSolver<D> solver{&points, &s, {(*ends)[0], (*ends)[1]}, {}, {}, {}};
  const size_t segments = s.closed ? points.size() : points.size() - 1;
  solver.out.resize(3 * segments + 1);
  solver.delta.reserve(segments);
  if (!solver.run()) return 1;  // Warm-up: sizes every buffer, touches every page.
  const double median = medianSeconds([&] { (void)solver.run(); });
  char line[128];
  std::snprintf(line, sizeof line, "fit n=%zu median_s=%.6e\n", points.size(), median);
  out << line;
  return 0;
}

template <int D>
int benchDrag(const std::vector<Vec<D>>& points, const core::FitInput& in, const core::FitSettings& s,
              std::ostream& out, std::ostream& err) {
  if (s.knots) {
    err << "bench: drag needs a parameterization, not explicit knots (remove the file's knots or give --param)\n";
    return 2;
  }
  auto ends = core::fitEnds<D>(in, s);
  if (!ends) {
    err << "bench: " << ends.error().message << "\n";
    return 2;
  }
  auto spline = core::IncrementalSpline<D>::create(points, s.parameterization, (*ends)[0], (*ends)[1], s.closed);
  if (!spline) {
    err << "bench: " << spline.error().message << "\n";
    return 2;
  }
  core::Box<D> box;
  for (const auto& p : points) box.add(p);
  const double extent = box.extent();
  const int j = static_cast<int>(points.size() / 2);
  Vec<D> offset(0.0);
  offset[0] = 1e-3 * extent;
  const Vec<D> home = points[j];
  int parity = 0;
  auto moveOnce = [&]() {
    parity ^= 1;
    auto up = spline->moveKnot(j, parity ? home + offset : home - offset);
    return up.ok();
  };
  for (int warm = 0; warm < 4; ++warm)
    if (!moveOnce()) {
      err << "bench: the drag was refused\n";
      return 2;
    }
  constexpr int kMovesPerCall = 50;
  const double median = medianSeconds(
      [&] {
        for (int i = 0; i < kMovesPerCall; ++i) moveOnce();
      },
      kMovesPerCall);

  // The full re-solve of the same (moved) data, timed the same way, and the check against it.
  std::vector<Vec<D>> moved(spline->knotPoints().begin(), spline->knotPoints().end());
  FullSolver<D> full{&moved, &s, {(*ends)[0], (*ends)[1]}, {}, {}, {}};
  full.out.resize(spline->bezierPoints().size());
  if (!full.run()) return 1;
  const double fullSeconds = medianSeconds([&] { (void)full.run(); });
  core::Box<D> polygon;
  double worst = 0.0;
  for (size_t i = 0; i < full.out.size(); ++i) {
    polygon.add(full.out[i]);
    worst = std::max(worst, glm::length(full.out[i] - spline->bezierPoints()[i]));
  }
  if (worst > 1e-12 * polygon.extent()) {
    err << "bench: the incremental result differs from a full re-solve by " << worst << " (> 1e-12 x extent "
        << polygon.extent() << ")\n";
    return 1;
  }
  char line[160];
  std::snprintf(line, sizeof line, "drag n=%zu median_s=%.6e full_s=%.6e\n", points.size(), median, fullSeconds);
  out << line;
  return 0;
}

}  // namespace

core::Result<core::FitSettings> resolveFitSettings(const ParsedArgs& args, const core::FitInput& input);

int runBench(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  Verb verb("bench", kBenchUsage, in, out, err);
  auto parsed = verb.parse(args, {"param", "end"}, {"closed", "open"});
  if (!parsed) return verb.exitCode();
  if (parsed->positional.size() != 2 || (parsed->positional[0] != "fit" && parsed->positional[0] != "drag"))
    return verb.fail("expected `bench fit FILE` or `bench drag FILE` (see continuum bench --help)");
  auto text = verb.read(parsed->positional[1]);
  if (!text) return verb.fail(text.error().message);
  auto input = core::parseFitInput(*text);
  if (!input) return verb.fail(input.error().message);
  auto settings = resolveFitSettings(*parsed, *input);
  if (!settings) return verb.fail(settings.error().message);
  const bool drag = parsed->positional[0] == "drag";
  return std::visit(
      [&](const auto& pts) {
        constexpr int D = std::remove_cvref_t<decltype(pts[0])>::length();
        return drag ? benchDrag<D>(pts, *input, *settings, out, err) : benchFit<D>(pts, *input, *settings, out, err);
      },
      input->points);
}

}  // namespace continuum::cli
