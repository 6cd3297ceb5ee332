// `continuum fit [FILE|-] [--param P] [--end E | --end E0,E1] [--closed | --open]` (FORMAT.md): the C² cubic
// spline through the given points, written in `check`'s input format.
#include <iostream>
#include <variant>

#include "app/cli/args.hpp"
#include "app/cli/verbs.hpp"
#include "core/excerpt.hpp"
#include "core/io/fit_io.hpp"

namespace continuum::cli {
namespace {

constexpr const char* kFitUsage =
    "usage: continuum fit [FILE|-] [--param P] [--end E | --end E0,E1] [--closed | --open]\n"
    "\n"
    "Reads {\"points\": [[x,y]..], \"parameterization\": P, \"end\": E or [E0, E1], \"closed\": false,\n"
    "\"knots\": [..], \"start_tangent\": [x,y], \"end_tangent\": [x,y]} (only points is required; 2D or 3D)\n"
    "from FILE or stdin and prints the C2 cubic interpolating spline as\n"
    "{\"degree\": 3, \"knots\": [..], \"control_points\": [..], \"closed\": ..}, the input of `check`.\n"
    "  --param P    uniform, chordal (default), centripetal, foley, affine (alias nielson); discards the\n"
    "               file's knots\n"
    "  --end E      natural (default), bessel, clamped, not-a-knot (alias not_a_knot), quadratic; one name\n"
    "               for both ends or E0,E1. Clamped ends need start_tangent / end_tangent (dx/dt)\n"
    "  --closed     periodic C2 curve through each point once (ignores end conditions)\n"
    "  --open       an open curve even if the file says closed (--closed and --open together are an error)\n"
    "Flags override file fields, which override the defaults.\n"
    "Exit codes: 0 success, 2 usage or input error, 1 internal failure.\n";

}  // namespace

/// Applies the precedence flag > file field > default of FORMAT.md; errors name the bad flag value.
core::Result<core::FitSettings> resolveFitSettings(const ParsedArgs& args, const core::FitInput& input) {
  core::FitSettings s;
  if (input.parameterization) s.parameterization = *input.parameterization;
  for (int e = 0; e < 2; ++e)
    if (input.end[e]) s.end[e] = *input.end[e];
  if (input.closed) s.closed = *input.closed;
  s.knots = input.knots;
  if (auto p = args.value("param")) {
    auto parsed = core::parseParameterization(*p);
    if (!parsed)
      return core::Error{"unknown parameterization '" + core::excerpt(*p) +
                         "' (known: uniform, chordal, centripetal, foley, affine, nielson)"};
    s.parameterization = *parsed;
    s.knots.reset();  // --param on the command line discards the file's knots.
  }
  if (auto e = args.value("end")) {
    const auto comma = e->find(',');
    const std::string names[2] = {e->substr(0, comma), comma == std::string::npos ? *e : e->substr(comma + 1)};
    for (int i = 0; i < 2; ++i) {
      auto parsed = core::parseEndCondition(names[i]);
      if (!parsed)
        return core::Error{"unknown end condition '" + core::excerpt(names[i]) +
                           "' (known: natural, bessel, clamped, not-a-knot, quadratic)"};
      s.end[i] = *parsed;
    }
  }
  if (args.flag("closed") && args.flag("open")) return core::Error{"--closed and --open contradict each other"};
  if (args.flag("closed")) s.closed = true;
  if (args.flag("open")) s.closed = false;
  return s;
}

int runFit(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  Verb verb("fit", kFitUsage, in, out, err);
  auto parsed = verb.parse(args, {"param", "end"}, {"closed", "open"});
  if (!parsed) return verb.exitCode();
  auto text = verb.readOneInput(*parsed);
  if (!text) return verb.fail(text.error().message);
  auto input = core::parseFitInput(*text);
  if (!input) return verb.fail(input.error().message);
  auto settings = resolveFitSettings(*parsed, *input);
  if (!settings) return verb.fail(settings.error().message);
  auto spline = core::fit(*input, *settings);
  if (!spline) return verb.fail(spline.error().message);
  std::visit([&](const auto& c) { out << core::splineJson(c) << "\n"; }, *spline);
  return out.good() ? 0 : 1;
}

}  // namespace continuum::cli
