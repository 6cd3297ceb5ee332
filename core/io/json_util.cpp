#include "core/io/json_util.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/excerpt.hpp"
#include "core/tolerances.hpp"

namespace continuum::core::io_detail {

using nlohmann::json;

void fail(std::string message) {
  throw InputError{std::move(message)};
}

namespace {

/// Arrays and objects inside one another, at most: a document needs 5 levels, a spline 4.
constexpr int kMaxJsonDepth = 64;

/// nlohmann's messages begin with "[json.exception.parse_error.101] "; the user needs only the rest.
std::string stripExceptionPrefix(const char* what) {
  std::string s = what;
  if (!s.empty() && s.front() == '[') {
    const auto close = s.find("] ");
    if (close != std::string::npos) s.erase(0, close + 2);
  }
  return s;
}

/// The longest unquoted end of a parser's message kept whole (its own words are far shorter).
constexpr std::size_t kMaxUnquotedTail = 200;

/// nlohmann's messages quote the token where parsing stopped ("last read: '...'"), which may be a whole
/// 200 MB number: every quoted part is cut to a short excerpt, so that the message stays one short line.
/// `token` is that token as the parser reported it: it may itself hold quotes, so it is found whole first.
std::string shortened(std::string message, const std::string& token) {
  if (!token.empty()) {
    if (const auto at = message.find("'" + token + "'"); at != std::string::npos)
      return message.substr(0, at + 1) + core::excerpt(token) + message.substr(at + 1 + token.size());
  }
  std::string out;
  for (std::size_t at = 0;;) {
    const auto open = message.find('\'', at);
    const auto close = open == std::string::npos ? std::string::npos : message.find('\'', open + 1);
    if (close == std::string::npos) {
      // nlohmann's own words after the last quoted part: kept as they are unless something made them long.
      const std::string_view tail = std::string_view(message).substr(at);
      return out + (tail.size() <= kMaxUnquotedTail ? std::string(tail) : core::excerpt(tail, kMaxUnquotedTail));
    }
    out += message.substr(at, open + 1 - at) +
           core::excerpt(std::string_view(message).substr(open + 1, close - open - 1)) + "'";
    at = close + 1;
  }
}

/// Line and column (both from 1) of byte `at` of `text`.
std::string whereIn(std::string_view text, std::size_t at) {
  const auto lineStart = text.rfind('\n', at == 0 ? 0 : at - 1);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + at, '\n'));
  const std::size_t column = lineStart == std::string_view::npos || at == 0 ? at + 1 : at - lineStart;
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

/// Builds the JSON tree as nlohmann's own DOM parser does, and refuses on the way what it would accept
/// silently: nesting deeper than kMaxJsonDepth (the tree's every later recursion, and our own, would go as
/// deep) and an object that names a key twice (nlohmann keeps the last; a user would not know which counts).
class CheckedDomParser {
 public:
  using Dom = nlohmann::detail::json_sax_dom_parser<json>;
  explicit CheckedDomParser(json& root) : dom_(root) {}

  bool null() { return dom_.null(); }
  bool boolean(bool v) { return dom_.boolean(v); }
  bool number_integer(json::number_integer_t v) { return dom_.number_integer(v); }
  bool number_unsigned(json::number_unsigned_t v) { return dom_.number_unsigned(v); }
  bool number_float(json::number_float_t v, const json::string_t& s) { return dom_.number_float(v, s); }
  bool string(json::string_t& v) { return dom_.string(v); }
  bool binary(json::binary_t& v) { return dom_.binary(v); }
  bool start_object(std::size_t n) {
    keys_.emplace_back();
    return deeper() && dom_.start_object(n);
  }
  bool key(json::string_t& k) {
    if (!keys_.back().insert(k).second) {
      error_ = "duplicate key \"" + core::excerpt(k) + "\" in an object (each key may appear once)";
      return false;
    }
    return dom_.key(k);
  }
  bool end_object() {
    keys_.pop_back();
    --depth_;
    return dom_.end_object();
  }
  bool start_array(std::size_t n) { return deeper() && dom_.start_array(n); }
  bool end_array() {
    --depth_;
    return dom_.end_array();
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& e) {
    token_ = token;
    return dom_.parse_error(position, token, e);  // Throws e, as json::parse does.
  }

  /// Why parsing stopped early; empty when it did not.
  const std::string& error() const { return error_; }
  /// The token where a parse error was reported (what nlohmann's message quotes after "last read:").
  const std::string& token() const { return token_; }

 private:
  bool deeper() {
    if (++depth_ <= kMaxJsonDepth) return true;
    error_ = "too deeply nested (more than " + std::to_string(kMaxJsonDepth) + " levels of arrays and objects)";
    return false;
  }

  Dom dom_;
  std::vector<std::set<std::string>> keys_;  // The keys seen so far in each object being read.
  int depth_ = 0;
  std::string token_;
  std::string error_;
};

}  // namespace

Result<json> parseJson(std::string_view text) {
  // nlohmann would read a NUL byte as the end of the text and ignore what follows.
  if (const auto nul = text.find('\0'); nul != std::string_view::npos)
    return Error{"not valid JSON: a NUL byte at " + whereIn(text, nul)};
  json root;
  const DismantleOnExit guard(root);  // Out of memory half way, the partial tree goes without allocating.
  CheckedDomParser parser(root);
  try {
    if (!json::sax_parse(text.begin(), text.end(), &parser)) return Error{"not valid JSON: " + parser.error()};
    return root;
  } catch (const json::parse_error& e) {
    // The message already names line and column ("parse error at line 3, column 7: ...").
    return Error{"not valid JSON: " + shortened(stripExceptionPrefix(e.what()), parser.token())};
  } catch (const json::out_of_range& e) {
    // id 406: a number literal beyond the range of a double, e.g. 1e400 ("number overflow parsing '1e400'").
    // The exception carries no position, so find the literal in the text.
    const std::string message = stripExceptionPrefix(e.what());
    const auto open = message.find('\'');
    const auto close = message.rfind('\'');
    std::string where;
    if (open != std::string::npos && close > open + 1) {
      // The first occurrence that stands as a number token (not inside a string or a longer literal).
      const std::string_view literal = std::string_view(message).substr(open + 1, close - open - 1);
      auto separates = [](char c) {
        return c == '[' || c == ']' || c == '{' || c == '}' || c == ',' || c == ':' || c == ' ' || c == '\t' ||
               c == '\n' || c == '\r';
      };
      for (auto at = text.find(literal); at != std::string_view::npos; at = text.find(literal, at + 1)) {
        const auto end = at + literal.size();
        if ((at == 0 || separates(text[at - 1])) && (end == text.size() || separates(text[end]))) {
          where = " at " + whereIn(text, at);
          break;
        }
      }
    }
    return Error{"not valid input: " + shortened(message, parser.token()) + where +
                 " (numbers must be finite and at most 1e15 in magnitude)"};
  } catch (const json::exception& e) {
    return Error{"not valid JSON: " + shortened(stripExceptionPrefix(e.what()), parser.token())};
  }
}

void dismantle(json& value) noexcept {
  if (value.is_array()) {
    json::array_t& items = value.get_ref<json::array_t&>();
    for (json& item : items) dismantle(item);
    items.clear();
  } else if (value.is_object()) {
    json::object_t& members = value.get_ref<json::object_t&>();
    for (auto& member : members) dismantle(member.second);
    members.clear();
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
  // Never the whole value: it may be nested 10^5 levels deep or hold 10^6 numbers.
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return value.get<bool>() ? "true" : "false";
    case json::value_t::string: {
      std::string shown = "\"";
      shown += core::excerpt(value.get_ref<const std::string&>());
      shown += '"';
      return shown;
    }
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return core::excerpt(value.dump());
    case json::value_t::number_float: {
      const double x = value.get<double>();
      return std::isfinite(x) ? formatNumber(x) : (std::isnan(x) ? "NaN" : (x > 0 ? "Infinity" : "-Infinity"));
    }
    case json::value_t::array:
      return value.empty() ? "[]"
                           : "an array of " + std::to_string(value.size()) + (value.size() == 1 ? " item" : " items");
    case json::value_t::object:
      return value.empty() ? "{}" : "an object";
    default:
      return "a value of another kind";
  }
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
