#!/usr/bin/env bash
# The whole test suite, as the README's second command and CI run it: installs what is missing, checks
# formatting and layering, builds and runs every test (GL tests included), then builds and runs the core
# tests again under AddressSanitizer + UBSan, and the fuzz targets briefly (clang's libFuzzer, ASan + UBSan).
# Exits non-zero on the first failure.
# Under CI=true a missing GL context, Xvfb or scipy fails the tests that need them instead of skipping.
set -euo pipefail
cd "$(dirname "$0")/../.."
root=$(pwd)
jobs=${CONTINUUM_JOBS:-2}
start=$(date +%s)
step() { printf '\n== %s (%ds)\n' "$1" $(($(date +%s) - start)); }

step "install dependencies"
bash tests/scripts/install_deps.sh

step "format check (clang-format $(clang-format --version | grep -oE '[0-9]+\.[0-9]+\.[0-9]+' | head -n1))"
mapfile -t sources < <(git ls-files -co --exclude-standard -- 'app/*.[ch]pp' 'core/*.[ch]pp' 'render/*.[ch]pp' 'tests/*.[ch]pp')
clang-format --dry-run --Werror "${sources[@]}"
echo "${#sources[@]} files formatted"

step "layering: core/ includes no graphics headers"
bash tests/scripts/check_core_includes.sh core

step "release build"
# Benchmarks are built on demand (cmake --build build --target core_bench render_bench), not by the suite.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCONTINUUM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build -j"$jobs"

step "tests"
(cd build && ctest -j"$jobs" --output-on-failure --timeout 300)

step "sanitizer build of the core tests (-fsanitize=address,undefined -fno-sanitize-recover=all)"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DCONTINUUM_SANITIZE=ON -DCONTINUUM_BUILD_APP=OFF \
  -DCONTINUUM_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j"$jobs" --target core_tests

step "core tests under sanitizers"
(cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest -j"$jobs" --output-on-failure -L core --timeout 300)

step "fuzzing (libFuzzer, ASan + UBSan): each target 7 s from a copy of tests/fuzz/corpus"
# The grown corpus is thrown away; after a crash the folder with the crashing input is kept and named.
fuzz_work=$(mktemp -d "${TMPDIR:-/tmp}/continuum-fuzz.XXXXXX")
if ! FUZZ_WORK=$fuzz_work CONTINUUM_JOBS=$jobs bash tests/fuzz/run.sh all 7; then
  echo "fuzzing found a crash; the inputs are in $fuzz_work" >&2
  exit 1
fi
rm -rf "$fuzz_work"

step "all tests passed"
