#!/usr/bin/env bash
# Two threads against one for one configuration of pipette-bench: runs of one and of two
# threads taken alternately, and the fastest frame of each kind compared. On a shared virtual
# machine a single pair of runs can land in different speed phases; alternating and taking the
# fastest frames compares like with like. Pipette only (see docs/performance.md, "The machine").
#   bash bench/scaling.sh [SCENE] [TRIANGLES] [RUNS]     e.g. bash bench/scaling.sh phong 2000 4
set -euo pipefail
scene="${1:-gouraud}"; tris="${2:-2000}"; runs="${3:-4}"
bin="${PIPETTE_BENCH:-build/bench/pipette-bench}"
for _ in $(seq "$runs"); do
  for threads in 1 2; do
    "$bin" --scene "$scene" --tris "$tris" --threads "$threads" --frames 9 --no-llvmpipe --json
  done
done | sed -n 's/.*"threads": *\([0-9]*\),.*"pipette_min_ms": *\([0-9.]*\),.*/\1 \2/p' |
  awk -v scene="$scene" -v tris="$tris" '
    { if (!($1 in best) || $2 < best[$1]) best[$1] = $2 }
    END { printf "%s %s triangles: 1 thread %.2f ms, 2 threads %.2f ms, %.2fx\n", scene, tris, best[1], best[2], best[1] / best[2] }'
