#!/usr/bin/env bash
# What the debugger's capture check costs a render that asks for no capture: the same render
# (the built-in demo, one thread) by two pipette binaries, BEFORE (main) and AFTER (this
# branch), as callgrind instruction counts (repeatable) and as interleaved wall-clock medians.
# Usage: bench/capture_overhead.sh BEFORE_PIPETTE AFTER_PIPETTE [RUNS]
set -euo pipefail
before="$1"; after="$2"; runs="${3:-5}"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$1" render --threads 1 -o "$out/x.png" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
seconds() {
  local start end
  start=$(date +%s.%N); "$1" render --threads 1 -o "$out/x.png" >/dev/null; end=$(date +%s.%N)
  echo "$end - $start" | bc
}
b=$(count "$before"); a=$(count "$after")
echo "callgrind instructions: before $b, after $a ($(echo "scale=3; 100 * ($a - $b) / $b" | bc)%)"
tb=(); ta=()
for _ in $(seq "$runs"); do tb+=("$(seconds "$before")"); ta+=("$(seconds "$after")"); done
median() { printf '%s\n' "$@" | sort -n | sed -n "$(( ($# + 1) / 2 ))p"; }
echo "wall-clock median of $runs: before $(median "${tb[@]}") s, after $(median "${ta[@]}") s"
