#!/usr/bin/env bash
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (run by scripts/test.sh
# after the normal build's tests). It builds into build-fuzz, the one sanitized tree, which is
# clang with -DPIPETTE_FUZZ=ON: the same objects serve the fuzz targets (scripts/fuzz.sh), so
# the sanitized code is built once, not twice. -fno-sanitize-recover: the first report fails its
# test. Tests labelled `asan_excluded` are left out; each such label says why where it is set,
# and the normal run has them all.
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-fuzz
jobs="${JOBS:-$(nproc)}"
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DPIPETTE_FUZZ=ON > /dev/null
cmake --build "$build" -j"$jobs"
# abort_on_error: a report ends the process with a signal that ctest shows; the symbolizer is
# llvm-symbolizer from clang's own package.
export ASAN_OPTIONS="abort_on_error=1:detect_stack_use_after_return=1:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
cd "$build"
ctest --output-on-failure -j"$jobs" -LE asan_excluded
