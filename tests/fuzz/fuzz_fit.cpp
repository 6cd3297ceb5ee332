// libFuzzer target: the fit input reader (parseFitInput) and the fit of what it accepts (core::fit with
// the file's settings, as `fit` without flags resolves them), then `check`'s reader on the fit's output.
// Inputs beyond kMaxInputBytes are skipped so that one run stays fast (a fit is linear in the points, but
// the sanitizers make each point cost). Invariants: no crash and no exception; refusals are one short
// line; accepted points and knots are finite within 1e15; a fit has one knot per point (one more when
// closed) and 3 control points per segment + 1, all within 1e15, and its JSON reads back with parseSpline.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <variant>

#include "core/io/fit_io.hpp"
#include "core/io/spline_io.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace continuum;

constexpr std::size_t kMaxInputBytes = 4096;

template <int D>
void checkFit(const std::vector<core::Vec<D>>& points, const core::CubicSpline<D>& c) {
  const std::size_t segments = c.closed ? points.size() : points.size() - 1;
  fuzz::require(c.knots.size() == segments + 1, "fit: knot count is not segments + 1");
  fuzz::require(c.points.size() == 3 * segments + 1, "fit: control point count is not 3 * segments + 1");
  for (std::size_t i = 0; i < c.knots.size(); ++i) {
    fuzz::requireNumber(c.knots[i], "fit: knot out of range");
    if (i) fuzz::require(c.knots[i - 1] < c.knots[i], "fit: knots do not increase");
  }
  for (const auto& p : c.points)
    for (int k = 0; k < D; ++k) fuzz::requireNumber(p[k], "fit: control point out of range");
  const std::string json = core::splineJson(c);
  const auto back = core::parseSpline(json);
  fuzz::require(back.ok(), "fit output is refused by check's reader", back.ok() ? json : back.error().message);
  fuzz::require(back->index() == (D == 2 ? 0 : 1), "fit output reads back in another dimension");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > kMaxInputBytes) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  return fuzz::run([&] {
    const auto input = core::parseFitInput(text);
    if (!input.ok()) {
      fuzz::requireMessage(input.error().message);
      return;
    }
    std::visit(
        [](const auto& pts) {
          for (const auto& p : pts)
            for (int k = 0; k < p.length(); ++k) fuzz::requireNumber(p[k], "accepted point out of range");
        },
        input->points);
    if (input->knots)
      for (double t : *input->knots) fuzz::requireNumber(t, "accepted knot out of range");
    for (const auto* tangent : {&input->startTangent, &input->endTangent})
      if (*tangent)
        for (double x : **tangent) fuzz::requireNumber(x, "accepted tangent out of range");

    core::FitSettings settings;  // The file's fields over the defaults, as `fit` without flags.
    if (input->parameterization) settings.parameterization = *input->parameterization;
    for (int e = 0; e < 2; ++e)
      if (input->end[e]) settings.end[e] = *input->end[e];
    if (input->closed) settings.closed = *input->closed;
    settings.knots = input->knots;

    const auto result = core::fit(*input, settings);
    if (!result.ok()) {
      fuzz::requireMessage(result.error().message);
      return;
    }
    fuzz::require(result->index() == input->points.index(), "fit changed the dimension");
    if (result->index() == 0)
      checkFit<2>(std::get<0>(input->points), std::get<0>(*result));
    else
      checkFit<3>(std::get<1>(input->points), std::get<1>(*result));
  });
}
