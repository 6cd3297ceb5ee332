// A small command-line reader shared by the verbs: `--opt value` and `--opt=value`, option values that begin
// with '-' (`--view -1.5,-1,1.5,1`), flags without values, positional arguments, `-` for stdin.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/result.hpp"

namespace continuum::cli {

struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  ///< Options that take a value, by name without "--"; the last given.
  std::vector<std::pair<std::string, std::string>> everyValue;  ///< Every valued option in the order given.
  std::set<std::string> flags;                                  ///< Options without a value that were given.
  bool help = false;                                            ///< `--help` or `-h` was given.

  std::optional<std::string> value(const std::string& name) const;
  /// Every value given to the option `name`, in order.
  std::vector<std::string> all(const std::string& name) const;
  bool flag(const std::string& name) const { return flags.count(name) != 0; }
};

/// Reads args against the options a verb knows: `valued` take a value, `switches` take none. An unknown
/// option, a missing value or a value given to a switch is an error naming the option.
core::Result<ParsedArgs> parseArgs(const std::vector<std::string>& args, const std::set<std::string>& valued,
                                   const std::set<std::string>& switches);

/// Parses a finite double written as JSON writes numbers (the whole string: "-1.5", "2e-3", ".5" and "3."
/// too); none for anything else, including spaces, "+1", hexadecimal, "inf", "nan" and underflow to 0 or
/// overflow.
std::optional<double> parseNumber(const std::string& text);

/// Parses a size in bytes: a positive whole number, optionally followed by K, M or G (times 1024, 1024^2,
/// 1024^3), e.g. 500M; none for anything else or beyond 2^62.
std::optional<std::size_t> parseByteCount(const std::string& text);

}  // namespace continuum::cli
