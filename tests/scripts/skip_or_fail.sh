#!/usr/bin/env bash
# Usage: skip_or_fail.sh NAME COMMAND [ARGS...]
# "Skip loudly, fail under CI=true" for the test scripts (the C++ tests' tests/support/skip_or_fail.hpp).
# Runs COMMAND, which exits 77 when it cannot run here (a tool, Xvfb, a GL context or scipy is missing) after
# saying why on stderr. That 77 passes through (ctest: skipped) with a SKIPPED line, except under CI=true,
# where it becomes exit 1 with a FAILED line. Every other exit code passes through unchanged.
set -uo pipefail
name=$1
shift
"$@"
code=$?
[ "$code" -eq 77 ] || exit "$code"
if [ "${CI:-}" = "true" ]; then
  echo "FAILED: $name: it cannot run here, see above (CI=true: a test that cannot run fails)" >&2
  exit 1
fi
echo "SKIPPED: $name: it cannot run here, see above (set CI=true to make this a failure)" >&2
exit 77
