#!/usr/bin/env bash
# Runs libFuzzer targets for a bounded time under ASan + UBSan, from a copy of the seed corpus (the corpus in
# the repository is never written). Usage:
#   tests/fuzz/run.sh TARGET|all SECONDS [libFuzzer options...]
# TARGET is document, spline, fit, options, events or edit; `all` runs each in turn for SECONDS. Builds build-fuzz/ with
# clang-14 first (only core and the fuzz targets). The grown corpus and any crash-* input stay in
# $FUZZ_WORK (default: a new temporary folder, printed). Exits 1 when a target crashed, 2 on usage errors.
set -euo pipefail
script="$(cd "$(dirname "$0")" && pwd)/$(basename "$0")"
cd "$(dirname "$0")/../.."
root=$(pwd)

if [ $# -lt 2 ]; then
  sed -n '2,7p' "$script" | sed 's/^# \{0,1\}//' >&2
  exit 2
fi
target=$1
seconds=$2
shift 2
case "$target" in
  all) targets=(document spline fit options events edit) ;;
  document | spline | fit | options | events | edit) targets=("$target") ;;
  *)
    echo "run.sh: unknown target '$target' (document, spline, fit, options, events, edit or all)" >&2
    exit 2
    ;;
esac

build=${FUZZ_BUILD:-$root/build-fuzz}
if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=${CC:-clang-14} CXX=${CXX:-clang++-14} cmake -S "$root" -B "$build" -DCONTINUUM_FUZZ=ON -DCONTINUUM_BUILD_APP=OFF \
    -DCONTINUUM_BUILD_TESTS=OFF -DCONTINUUM_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build" -j"${CONTINUUM_JOBS:-2}" --target "${targets[@]/#/fuzz_}" >/dev/null

work=${FUZZ_WORK:-$(mktemp -d "${TMPDIR:-/tmp}/continuum-fuzz.XXXXXX")}
mkdir -p "$work"
echo "run.sh: working in $work"

# Inputs longer than this are not tried: readers are linear in their input, and short inputs reach every
# path. fit skips inputs beyond 4096 bytes itself (a fit under the sanitizers is slow per point).
max_len() {
  case "$1" in
    options) echo 1024 ;;
    fit) echo 4096 ;;
    *) echo 8192 ;;
  esac
}

failed=0
for t in "${targets[@]}"; do
  corpus=$work/corpus-$t
  mkdir -p "$corpus"
  cp -n "$root/tests/fuzz/corpus/$t/"* "$corpus/"
  log=$work/$t.log
  status=0
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1} UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1} \
    "$build/fuzz_$t" -max_total_time="$seconds" -max_len="$(max_len "$t")" -timeout=10 -rss_limit_mb=2048 \
    -print_final_stats=1 -artifact_prefix="$work/$t-" "$@" "$corpus" >"$log" 2>&1 || status=$?
  runs=$(grep -oE 'stat::number_of_executed_units: [0-9]+' "$log" | grep -oE '[0-9]+$' | tail -n1 || true)
  if [ "$status" -ne 0 ]; then
    failed=1
    echo "run.sh: fuzz_$t FAILED (exit $status) after ${runs:-?} executions; log $log:" >&2
    grep -E 'fuzz invariant|ERROR|SUMMARY|#[0-9]+ in |Test unit written' "$log" | head -n 40 >&2 || true
  else
    echo "run.sh: fuzz_$t: ${runs:-?} executions in ${seconds} s, no crash (corpus $(ls "$corpus" | wc -l) inputs)"
  fi
done
exit "$failed"
