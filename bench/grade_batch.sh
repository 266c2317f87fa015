#!/usr/bin/env bash
# The grader's batch figure: N generated submissions of shaders/assignments/blinn-phong
# (default 300: the six sample kinds, each made unique and some with a perturbed constant, so
# scores spread over partial credit), graded with `pipette grade --submissions --jobs J`
# (default 2), reference renders included. Prints the wall time, submissions per second and
# the peak resident memory of any one grading process, and the CPU time of all of them (on a
# machine shared with other work the wall time stretches; CPU time / JOBS is the wall time an
# otherwise idle machine would take).
# usage: bench/grade_batch.sh [BUILD_DIR] [N] [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
N=${2:-300}
JOBS=${3:-2}
PIPETTE="$BUILD/pipeline/cli/pipette"
ASSIGNMENT=shaders/assignments/blinn-phong
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT

kinds=(right unnormalized-normal wrong-half-vector does-not-compile loops-forever writes-nan)
for ((i = 0; i < N; i++)); do
  kind=${kinds[$((i % ${#kinds[@]}))]}
  dir="$WORK/submissions/$(printf 'student-%04d' "$i")"
  mkdir -p "$dir"
  cp "$ASSIGNMENT/submissions/$kind/phong.vert" "$dir/"
  {
    echo "// generated submission $i ($kind)"
    if ((i % 5 == 1)) && [ "$kind" = right ]; then
      # a slightly different ambient term: partial credit in some tests
      sed "s/uAmbient + /uAmbient * $(awk "BEGIN { print 1 + ($i % 7) * 0.05 }") + /" "$ASSIGNMENT/submissions/$kind/phong.frag"
    else
      cat "$ASSIGNMENT/submissions/$kind/phong.frag"
    fi
  } > "$dir/phong.frag"
done

start=$(date +%s.%N)
/usr/bin/time -f '%M %U %S' -o "$WORK/rss" "$PIPETTE" grade "$ASSIGNMENT" --submissions "$WORK/submissions" \
  --out "$WORK/results" --jobs "$JOBS" 2> "$WORK/stderr" || { cat "$WORK/stderr"; exit 1; }
end=$(date +%s.%N)
graded=$(($(wc -l < "$WORK/results/scores.csv") - 1))
read -r rss user sys < "$WORK/rss"
awk -v s="$start" -v e="$end" -v n="$graded" -v j="$JOBS" -v rss="$rss" -v cpu="$(awk -v u="$user" -v y="$sys" 'BEGIN { print u + y }')" \
    -v load="$(cut -d' ' -f1 /proc/loadavg)" 'BEGIN {
  t = e - s
  printf "grade_batch: %d submissions, --jobs %d: %.1f s wall (reference renders included), %.2f submissions/s, peak RSS %.0f MB\n", n, j, t, n / t, rss / 1024
  printf "  CPU time %.1f s (user + system, every process), %.1f ms a submission; load average %s\n", cpu, 1000 * cpu / n, load
}'
awk -F, 'NR > 1 { s[$2]++ } END { for (k in s) printf "  score %s: %d submissions\n", k, s[k] }' "$WORK/results/scores.csv" | sort -t: -k1,1 -V
