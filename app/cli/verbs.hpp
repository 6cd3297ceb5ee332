// Internal: the verbs behind cli::runVerb (and `render`, which main() runs), and what they share. Each
// returns the exit code of FORMAT.md: 0 success, 2 usage or input error, 1 environment or internal failure.
#pragma once

#include <iosfwd>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli/args.hpp"
#include "core/io/file.hpp"
#include "core/result.hpp"

namespace continuum::cli {

/// What every verb does first and how it words failures: reads its arguments, answers --help with its
/// usage, reads its one input, and reports "<verb>: <message>" as one line on stderr.
class Verb {
 public:
  Verb(const char* name, const char* usage, std::istream& in, std::ostream& out, std::ostream& err)
      : name_(name), usage_(usage), in_(in), out_(out), err_(err) {}

  /// Reads `args` against the options the verb knows (`valued` take a value, `switches` none), and the one
  /// every verb knows: `--max-input SIZE`, the largest input it reads (core::kDefaultMaxInputBytes unless
  /// given). None when the verb is already done: --help printed the usage on stdout (exitCode() 0), or a usage
  /// error was reported (exitCode() 2).
  std::optional<ParsedArgs> parse(const std::vector<std::string>& args, std::set<std::string> valued,
                                  const std::set<std::string>& switches);
  int exitCode() const { return exitCode_; }

  /// The whole text of the verb's one input: the only positional argument, or stdin when there is none or it
  /// is "-". More than one positional argument is an error.
  core::Result<std::string> readOneInput(const ParsedArgs& args) const;
  /// The whole text of the file at `path`, or of stdin when `path` is "-"; at most the --max-input size.
  core::Result<std::string> read(const std::string& path) const;

  /// Reports "<verb>: <message>" on stderr and returns `code`.
  int fail(std::string_view message, int code = 2) const;

  const char* name() const { return name_; }
  /// Where the verb's results go (stdout).
  std::ostream& out() const { return out_; }

 private:
  const char* name_;
  const char* usage_;
  std::istream& in_;
  std::ostream& out_;
  std::ostream& err_;
  int exitCode_ = 0;
  std::size_t maxInputBytes_ = core::kDefaultMaxInputBytes;
};

/// The whole input: FILE, or stdin when path is "-", of at most `maxBytes` bytes.
core::Result<std::string> readInput(const std::string& path, std::istream& in, std::size_t maxBytes);

int runBench(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

int runFit(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

int runCheck(const std::vector<std::string>& args, std::istream& in, std::ostream& out, std::ostream& err);

}  // namespace continuum::cli
