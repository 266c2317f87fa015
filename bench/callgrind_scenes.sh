#!/usr/bin/env bash
# Instructions per fragment of the shader scenes (shaders/bench/, issue #13), counted by
# callgrind inside Renderer::draw only (compiling and decoding the shaders are left out):
# `pipette render` of each full-screen shader at 200x150 on one thread, divided by the 30,000
# pixels, for the unoptimized module (what debug, shader-test and the grader run) and the
# optimized one. Repeatable where wall time is not; pipette-bench gives the times.
#   bash bench/callgrind_scenes.sh [PIPETTE] [SCENE...]   e.g. bash bench/callgrind_scenes.sh build/pipeline/cli/pipette lights
set -euo pipefail
bin="${1:-build/pipeline/cli/pipette}"
shift || true
scenes=("${@:-raymarch fbm lights}")
dir="${PIPETTE_SHADERS:-$(cd "$(dirname "$0")/.." && pwd)/shaders}/bench"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
count() {  # scene, extra options...
  local scene="$1"; shift
  valgrind --tool=callgrind --callgrind-out-file=/dev/null --toggle-collect='pipette::pipeline::Renderer::draw*' \
    "$bin" render "$dir/$scene.frag" --size 200x150 --threads 1 --time 1 -o "$out/$scene.png" "$@" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
for scene in ${scenes[*]}; do
  unoptimized=$(count "$scene")
  optimized=$(count "$scene" --optimize)
  echo "$scene: $(( unoptimized / 30000 )) instructions per fragment unoptimized, $(( optimized / 30000 )) optimized"
done
