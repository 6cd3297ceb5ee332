// `continuum check [FILE|-] [--tol T]` (FORMAT.md): classify every joint of a spline.
#include <iostream>
#include <variant>

#include "app/cli/args.hpp"
#include "app/cli/verbs.hpp"
#include "core/excerpt.hpp"
#include "core/io/spline_io.hpp"

namespace continuum::cli {
namespace {

constexpr const char* kCheckUsage =
    "usage: continuum check [FILE|-] [--tol T]\n"
    "\n"
    "Reads a spline (FILE, or stdin when FILE is '-' or absent) in either form:\n"
    "  {\"degree\": d, \"knots\": [t0..tn], \"control_points\": [[x,y]..], \"closed\": false}  (n*d+1 points)\n"
    "  {\"knots\": [t0..tn], \"segments\": [[b0..bd]..], \"closed\": false}  (pieces may differ in degree)\n"
    "Points are 2D or 3D. Prints {\"tolerance\": T, \"joints\": [{\"index\", \"C\", \"G\", \"position_gap\",\n"
    "\"tangent_angle\", \"speed_ratio\", \"curvature_jump\"}..]}: C and G in {-1, 0, 1, 2} (-1: a gap),\n"
    "joint 0 is the closing joint of a closed spline.\n"
    "  --tol T   relative tolerance of the tests (default 1e-8)\n"
    "Exit codes: 0 success, 2 usage or input error, 1 internal failure.\n";

}  // namespace

int runCheck(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err) {
  Verb verb("check", kCheckUsage, in, out, err);
  auto parsed = verb.parse(args, {"tol"}, {});
  if (!parsed) return verb.exitCode();
  double tolerance = core::kDefaultJointTolerance;
  if (auto tol = parsed->value("tol")) {
    auto v = parseNumber(*tol);
    if (!v || !(*v > 0.0)) return verb.fail("--tol needs a positive finite number, got '" + core::excerpt(*tol) + "'");
    tolerance = *v;
  }
  auto text = verb.readOneInput(*parsed);
  if (!text) return verb.fail(text.error().message);
  auto spline = core::parseSpline(*text);
  if (!spline) return verb.fail(spline.error().message);
  const auto joints = std::visit([&](const auto& s) { return core::classifyJoints(s, tolerance); }, *spline);
  out << core::checkReportJson(tolerance, joints) << "\n";
  return out.good() ? 0 : 1;
}

}  // namespace continuum::cli
