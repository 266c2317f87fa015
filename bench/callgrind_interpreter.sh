#!/usr/bin/env bash
# Instructions per invocation of the interpreter on the Blinn-Phong fragment shader, counted
# by callgrind (repeatable where wall time is not): two runs of different lengths, so that
# start-up (compiling the shader) cancels out of the difference.
set -euo pipefail
bin="${1:-build/bench/pipette-interp-bench}"
count() {
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$bin" --invocations "$1" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
small=$(count 16000)
large=$(count 176000)
echo "instructions per invocation: $(( (large - small) / 160000 ))"
