// A fast reader for splines in the plain shape that `fit` writes and scripts produce, used before the
// general JSON reader (parseSpline, openInput). Internal to core/io. No JSON library: one pass over the
// text, numbers by std::from_chars, points straight into the segments; a 10^4-segment spline reads ~4x
// faster and without the JSON tree's ~10^5 allocations.
#pragma once

#include <optional>
#include <string_view>

#include "core/io/spline_io.hpp"

namespace continuum::core::io_detail {

/// The spline in `text` when it is one in the plain shape: a JSON object whose keys are only "degree",
/// "control_points" or "segments", "knots" and "closed", each at most once, keys without escapes, numbers
/// as JSON writes them, and every rule of parseSpline met. Anything else (another kind of input, an
/// unknown or repeated key, a string escape, a refused value, a malformed text) gives nullopt: the caller
/// reads the text the general way, which also words the message. On every text it accepts the spline is
/// exactly, bit for bit, the one the general reader gives.
std::optional<AnySpline> readPlainSpline(std::string_view text);

}  // namespace continuum::core::io_detail
