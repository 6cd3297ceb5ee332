// Internal helpers shared by the JSON readers and writers of core/io/*.cpp: number validation (FORMAT.md
// "Numbers"), shortest round-trip number output, and messages that say where the input is wrong.
// Included only by core/io/*.cpp — never by a public header — so nlohmann-json stays out of the public API;
// only its forward declarations appear here. Must never include GL, GLFW, glad or ImGui headers.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "core/io/fit_io.hpp"
#include "core/io/spline_io.hpp"
#include "core/result.hpp"

namespace continuum::core::io_detail {

/// An input error thrown inside core/io and turned into an Error at the public function that was called;
/// it never leaves core/io.
struct InputError {
  std::string message;
};

[[noreturn]] void fail(std::string message);

/// Parse JSON text. The error says where the text stopped being JSON ("not valid JSON: parse error at line
/// 3, column 7: ..."); a number too large for a double ("1e400") is refused by name.
Result<nlohmann::json> parseJson(std::string_view text);

/// Empties a JSON tree from the leaves up without allocating. nlohmann's destructor moves the children of a
/// tree onto a stack it allocates; out of memory, that allocation throws inside a destructor and ends the
/// process (std::terminate) instead of reporting. Emptied first, a tree leaves it nothing to allocate.
/// Recursive, as deep as the tree (parseJson limits the depth).
void dismantle(nlohmann::json& value) noexcept;

/// Dismantles a tree when it goes out of scope, however it goes (an exception included). Declared after the
/// tree, so that it runs before the tree's destructor.
class DismantleOnExit {
 public:
  explicit DismantleOnExit(nlohmann::json& value) : value_(value) {}
  ~DismantleOnExit() { dismantle(value_); }
  DismantleOnExit(const DismantleOnExit&) = delete;
  DismantleOnExit& operator=(const DismantleOnExit&) = delete;

 private:
  nlohmann::json& value_;
};

/// A fit input from its parsed JSON (parseFitInput without the parsing), for a reader that has parsed the
/// text already.
Result<FitInput> fitInputFromJson(const nlohmann::json& root);

/// The shortest text that reads back as exactly x (std::to_chars), e.g. "0.1", "1e-08", "3". Negative zero
/// is written "-0.0" so that it reads back as a double -0.0. Precondition: x is finite.
std::string formatNumber(double x);

/// `text` as a JSON string literal with quotes and escapes.
std::string quote(std::string_view text);

/// A short rendering of a JSON value for error messages (long values are cut).
std::string describe(const nlohmann::json& value);

/// True when x is finite and |x| <= kMaxInputMagnitude (FORMAT.md "Numbers").
bool isAcceptableNumber(double x);

/// The value if it is a number readNumber accepts, else nothing (and no message is built).
std::optional<double> acceptedNumber(const nlohmann::json& value);

/// A number as FORMAT.md "Numbers" allows it: a JSON number (not null, not a bool, not a string), finite,
/// |x| <= 1e15. `what` names the field for the message, e.g. "curve 4, knot 2: t". Throws InputError.
double readNumber(const nlohmann::json& value, const std::string& what);
/// The same with the name built only for a message: `what()` returns it. For the many numbers of a long
/// array, whose names ("control_points[12345][0]") would otherwise cost a string each.
template <class What>
double readNumberNamed(const nlohmann::json& value, const What& what) {
  if (const std::optional<double> x = acceptedNumber(value)) return *x;
  return readNumber(value, what());  // Refuses it, with the message.
}

/// An integral number in [lo, hi] (3 and 3.0 both count); |lo|, |hi| <= 2^53. Throws InputError.
std::int64_t readInteger(const nlohmann::json& value, const std::string& what, std::int64_t lo, std::int64_t hi);

/// A bool. Throws InputError.
bool readBool(const nlohmann::json& value, const std::string& what);

/// A string. Throws InputError.
std::string readString(const nlohmann::json& value, const std::string& what);

/// The member `key` of `object`, or nullptr when absent. Precondition: object.is_object().
const nlohmann::json* member(const nlohmann::json& object, const char* key);

/// The member `key`, or throws "<where>: missing field <key>".
const nlohmann::json& required(const nlohmann::json& object, const char* key, const std::string& where);

/// Parse a spline in `check` form from an already parsed JSON value (spline_io.cpp).
Result<AnySpline> splineFromJson(const nlohmann::json& root);

}  // namespace continuum::core::io_detail
