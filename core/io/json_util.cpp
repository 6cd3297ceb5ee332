#include "core/io/json_util.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/tolerances.hpp"

namespace continuum::core::io_detail {

using nlohmann::json;

void fail(std::string message) {
  throw InputError{std::move(message)};
}

namespace {

/// nlohmann's messages begin with "[json.exception.parse_error.101] "; the user needs only the rest.
std::string stripExceptionPrefix(const char* what) {
  std::string s = what;
  if (!s.empty() && s.front() == '[') {
    const auto close = s.find("] ");
    if (close != std::string::npos) s.erase(0, close + 2);
  }
  return s;
}

}  // namespace

Result<json> parseJson(std::string_view text) {
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // The message already names line and column ("parse error at line 3, column 7: ...").
    return Error{"not valid JSON: " + stripExceptionPrefix(e.what())};
  } catch (const json::out_of_range& e) {
    // id 406: a number literal beyond the range of a double, e.g. 1e400 ("number overflow parsing '1e400'").
    // The exception carries no position, so find the literal in the text.
    std::string message = stripExceptionPrefix(e.what());
    const auto open = message.find('\'');
    const auto close = message.rfind('\'');
    if (open != std::string::npos && close > open + 1) {
      const auto at = text.find(std::string_view(message).substr(open + 1, close - open - 1));
      if (at != std::string_view::npos) {
        const auto lineStart = text.rfind('\n', at);
        const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + at, '\n'));
        const std::size_t column = lineStart == std::string_view::npos ? at + 1 : at - lineStart;
        message += " at line " + std::to_string(line) + ", column " + std::to_string(column);
      }
    }
    return Error{"not valid input: " + message + " (numbers must be finite and at most 1e15 in magnitude)"};
  } catch (const json::exception& e) {
    return Error{"not valid JSON: " + stripExceptionPrefix(e.what())};
  }
}

std::string formatNumber(double x) {
  if (x == 0.0) return std::signbit(x) ? "-0.0" : "0";
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
  // 64 bytes hold any double's shortest form (at most 24 characters), so to_chars cannot fail here.
  if (ec != std::errc{}) return "null";
  return std::string(buffer, end);
}

std::string quote(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

std::string describe(const json& value) {
  std::string s = value.dump(-1, ' ', false, json::error_handler_t::replace);
  constexpr std::size_t kMaxLength = 40;
  if (s.size() > kMaxLength) s = s.substr(0, kMaxLength - 3) + "...";
  return s;
}

bool isAcceptableNumber(double x) {
  return std::isfinite(x) && std::fabs(x) <= kMaxInputMagnitude;
}

std::optional<double> acceptedNumber(const json& value) {
  if (!value.is_number()) return std::nullopt;
  const double x = value.get<double>();
  if (!isAcceptableNumber(x)) return std::nullopt;
  return x;
}

double readNumber(const json& value, const std::string& what) {
  if (!value.is_number()) fail(what + " must be a number (got " + describe(value) + ")");
  const double x = value.get<double>();
  if (!isAcceptableNumber(x)) {
    fail(what + " must be finite and at most 1e15 in magnitude (got " + describe(value) + ")");
  }
  return x;
}

std::int64_t readInteger(const json& value, const std::string& what, std::int64_t lo, std::int64_t hi) {
  if (!value.is_number()) fail(what + " must be an integer (got " + describe(value) + ")");
  const double x = value.get<double>();
  // Compare as doubles first: a uint64 beyond int64 or 1e300 must not be converted to int64.
  if (!std::isfinite(x) || x != std::floor(x)) fail(what + " must be an integer (got " + describe(value) + ")");
  if (x < static_cast<double>(lo) || x > static_cast<double>(hi)) {
    fail(what + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) + " (got " + describe(value) +
         ")");
  }
  if (value.is_number_unsigned()) return static_cast<std::int64_t>(value.get<std::uint64_t>());
  if (value.is_number_integer()) return value.get<std::int64_t>();
  return static_cast<std::int64_t>(x);
}

bool readBool(const json& value, const std::string& what) {
  if (!value.is_boolean()) fail(what + " must be true or false (got " + describe(value) + ")");
  return value.get<bool>();
}

std::string readString(const json& value, const std::string& what) {
  if (!value.is_string()) fail(what + " must be a string (got " + describe(value) + ")");
  return value.get<std::string>();
}

const json* member(const json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const json& required(const json& object, const char* key, const std::string& where) {
  const json* m = member(object, key);
  if (m == nullptr) fail(where + ": missing field " + key);
  return *m;
}

}  // namespace continuum::core::io_detail
