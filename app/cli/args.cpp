#include "app/cli/args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "core/excerpt.hpp"

namespace continuum::cli {

std::optional<std::string> ParsedArgs::value(const std::string& name) const {
  auto it = values.find(name);
  if (it == values.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> ParsedArgs::all(const std::string& name) const {
  std::vector<std::string> found;
  for (const auto& [option, v] : everyValue)
    if (option == name) found.push_back(v);
  return found;
}

core::Result<ParsedArgs> parseArgs(const std::vector<std::string>& args, const std::set<std::string>& valued,
                                   const std::set<std::string>& switches) {
  ParsedArgs parsed;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      parsed.help = true;
      continue;
    }
    if (a.size() < 2 || a[0] != '-' || a == "-") {
      parsed.positional.push_back(a);
      continue;
    }
    // A one-letter option `-x` is accepted when the verb knows `x` (e.g. render's `-o OUT.png`).
    const bool shortForm = a.rfind("--", 0) != 0;
    if (shortForm && (a.size() != 2 || (!valued.count(a.substr(1)) && !switches.count(a.substr(1)))))
      return core::Error{"unknown option " + core::excerpt(a)};
    std::string name = a.substr(shortForm ? 1 : 2);
    std::optional<std::string> inlineValue;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (valued.count(name)) {
      if (!inlineValue && i + 1 == args.size()) return core::Error{"option " + core::excerpt(a) + " needs a value"};
      const std::string& v = inlineValue ? *inlineValue : args[++i];  // The value may begin with '-'.
      parsed.values[name] = v;
      parsed.everyValue.emplace_back(name, v);
    } else if (switches.count(name)) {
      if (inlineValue) return core::Error{"option --" + core::excerpt(name) + " takes no value"};
      parsed.flags.insert(name);
    } else {
      return core::Error{"unknown option --" + core::excerpt(name)};
    }
  }
  return parsed;
}

std::optional<double> parseNumber(const std::string& text) {
  // One grammar for every numeric option, JSON's: -?(digits[.digits]|.digits)([eE][+-]?digits)? — no
  // spaces, no '+', no hexadecimal, no inf or nan (strtod alone takes all of those).
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t from = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i > from;
  };
  if (i < text.size() && text[i] == '-') ++i;
  const bool whole = digits();
  bool fraction = false;
  if (i < text.size() && text[i] == '.') {
    ++i;
    fraction = digits();
  }
  if (!whole && !fraction) return std::nullopt;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (!digits()) return std::nullopt;
  }
  if (i != text.size()) return std::nullopt;
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  // Overflow is refused; underflow (1e-310: a subnormal or zero result) is a finite number and kept.
  if (!std::isfinite(v) || (errno == ERANGE && std::fabs(v) >= 1.0)) return std::nullopt;
  return v;
}

std::optional<std::size_t> parseByteCount(const std::string& text) {
  std::size_t digits = 0;
  while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
  if (digits == 0 || digits > 18 || text.size() > digits + 1) return std::nullopt;
  std::size_t value = std::stoull(text.substr(0, digits));
  int shift = 0;
  if (digits < text.size()) {
    switch (text[digits]) {
      case 'K':
        shift = 10;
        break;
      case 'M':
        shift = 20;
        break;
      case 'G':
        shift = 30;
        break;
      default:
        return std::nullopt;
    }
  }
  constexpr std::size_t kLargest = std::size_t{1} << 62;
  if (value == 0 || value > (kLargest >> shift)) return std::nullopt;
  return value << shift;
}

}  // namespace continuum::cli
