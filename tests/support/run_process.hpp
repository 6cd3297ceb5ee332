// Runs a program as a subprocess for the CLI tests: arguments passed as they are (no shell, so no quoting
// problems), the given text on its stdin, stdout and stderr captured separately, optionally in another
// working directory. POSIX only (fork / execv with pipes).
#pragma once

#include <string>
#include <vector>

namespace continuum::test {

struct ProcessResult {
  /// The exit status; 128 + N when the program was killed by signal N; -1 when it could not be started
  /// (then `err` says why).
  int exitCode = -1;
  std::string out;  ///< Everything written to stdout.
  std::string err;  ///< Everything written to stderr.
  bool timedOut = false;
};

/// Runs `program` (a path, not looked up in PATH) with `args` (argv[1…]) and `input` on stdin, which is
/// closed after the input is written. `workingDirectory` empty: the caller's. A program still running after
/// `timeoutSeconds` is killed (timedOut = true).
ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const std::string& input = "", const std::string& workingDirectory = "",
                         double timeoutSeconds = 30.0);

}  // namespace continuum::test
