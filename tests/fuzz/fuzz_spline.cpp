// libFuzzer target: the spline reader of `check` (parseSpline) and the joint classification it feeds
// (classifyJoints, checkReportJson). Invariants: no crash and no exception; refusals are one short line;
// an accepted spline has finite numbers within 1e15, strictly increasing knots and one segment per knot
// interval; every joint is reported once, with C and G in [-1, 2] and finite measures in their ranges.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <string_view>
#include <variant>

#include "core/continuity.hpp"
#include "core/io/spline_io.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace continuum;

template <int D>
void checkSpline(const core::BezierSpline<D>& s) {
  const std::size_t n = s.segments.size();
  fuzz::require(n >= 1, "an accepted spline without segments");
  fuzz::require(s.knots.size() == n + 1, "knot count is not segments + 1");
  for (std::size_t i = 0; i < s.knots.size(); ++i) {
    fuzz::requireNumber(s.knots[i], "accepted knot out of range");
    if (i) fuzz::require(s.knots[i - 1] < s.knots[i], "accepted knots do not increase");
  }
  for (const auto& b : s.segments) {
    fuzz::require(b.p.size() >= 2, "accepted segment with fewer than 2 points");
    for (const auto& p : b.p)
      for (int k = 0; k < D; ++k) fuzz::requireNumber(p[k], "accepted coordinate out of range");
  }
  const auto joints = core::classifyJoints(s);
  fuzz::require(joints.size() == n - 1 + (s.closed ? 1 : 0), "wrong number of joints");
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto& r = joints[j];
    const int expectedIndex = s.closed ? static_cast<int>(j) : static_cast<int>(j) + 1;
    fuzz::require(r.index == expectedIndex, "joints out of order");
    fuzz::require(r.C >= -1 && r.C <= 2 && r.G >= -1 && r.G <= 2, "C or G outside [-1, 2]");
    fuzz::require((r.C == -1) == (r.G == -1), "a gap for one of C and G only");
    fuzz::require(std::isfinite(r.positionGap) && r.positionGap >= 0, "position gap not finite or negative");
    if (r.tangentAngle)
      fuzz::require(*r.tangentAngle >= 0 && *r.tangentAngle <= std::numbers::pi + 1e-12,
                    "tangent angle outside [0, pi]");
    if (r.speedRatio) fuzz::require(!(*r.speedRatio < 0), "negative speed ratio");
    if (r.curvatureJump) fuzz::require(!(*r.curvatureJump < 0), "negative curvature jump");
  }
  const std::string report = core::checkReportJson(core::kDefaultJointTolerance, joints);
  fuzz::require(!report.empty() && report.front() == '{' && report.back() == '}', "check report is not an object");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  return fuzz::run([&] {
    const auto spline = core::parseSpline(text);
    if (!spline.ok()) {
      fuzz::requireMessage(spline.error().message);
      return;
    }
    std::visit([](const auto& s) { checkSpline(s); }, *spline);
  });
}
