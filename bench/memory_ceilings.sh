#!/usr/bin/env bash
# Peak resident memory (RSS, /usr/bin/time's maximum) of Pipette under load, against the
# ceilings written in docs/performance.md ("Memory ceilings"); exits 1 when one is exceeded.
#   1. `pipette render` of a scene of 100 objects, each a 500k-triangle sphere (100 draws);
#   2. `pipette grade` of a batch of 200 submissions, --jobs equal to the cores
#      (bench/grade_batch.sh; its figure is the largest single process);
#   3. `pipette shader-test` over the piglit list, --jobs equal to the cores.
# usage: bench/memory_ceilings.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${1:-build}
PIPETTE="$BUILD/pipeline/cli/pipette"
JOBS=$(nproc)
[ -x "$PIPETTE" ] || { echo "no pipette binary at $PIPETTE (build it first)" >&2; exit 2; }

# The ceilings, in MB (docs/performance.md says how they were set).
CEILING_DRAWS=2048
CEILING_GRADE=256
CEILING_PIGLIT=256

WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
exceeded=0

# report NAME CEILING_MB RSS_KB: one line, and a mark when over.
report() {
  local mb=$(($3 / 1024))
  local verdict="under"
  if ((mb > $2)); then verdict="OVER"; exceeded=1; fi
  printf '%-44s peak RSS %5d MB   ceiling %5d MB   %s\n' "$1" "$mb" "$2" "$verdict"
}

# 1. 100 draws of 500k triangles: a sphere of detail 354 has 4 * 354 * 353 = 499,848.
{
  printf '[output]\nsize = [1024, 1024]\n\n[camera]\nposition = [0, 0, 12]\n'
  for ((i = 0; i < 100; i++)); do
    printf '\n[[objects]]\nmesh = "sphere"\ndetail = 354\nvertex = "%s"\nfragment = "%s"\n' \
      "$PWD/shaders/examples/phong.vert" "$PWD/shaders/examples/phong.frag"
    printf 'translate = [%d.5, %d.5, 0]\nscale = 0.5\n' $((i % 10 - 5)) $((i / 10 - 5))  # -4.5 .. 4.5
  done
} > "$WORK/hundred.toml"
/usr/bin/time -f '%M %e' -o "$WORK/draws" "$PIPETTE" render "$WORK/hundred.toml" -o "$WORK/hundred.png" > /dev/null
read -r rss seconds < <(tail -n 1 "$WORK/draws")
report "render: 100 draws x 500k triangles (${seconds} s)" "$CEILING_DRAWS" "$rss"

# 2. A grading batch of 200 submissions.
bash bench/grade_batch.sh "$BUILD" 200 "$JOBS" | tee "$WORK/grade"
rss=$(sed -n 's/.*peak RSS \([0-9]*\) MB.*/\1/p' "$WORK/grade")
report "grade: 200 submissions, --jobs $JOBS" "$CEILING_GRADE" $((rss * 1024))

# 3. The piglit list.
root=/usr/lib/x86_64-linux-gnu/piglit
list=../shared/conformance/piglit-suiteA.txt
if [ -d "$root/tests" ] && [ -f "$list" ]; then
  status=0  # 1 is the known failures of the expectations list; more is a crash or a bad run
  /usr/bin/time -f '%M %e' -o "$WORK/piglit" "$PIPETTE" shader-test --jobs "$JOBS" --list "$list" \
    --piglit-root "$root" --results "$WORK/piglit.tsv" > /dev/null || status=$?
  ((status <= 1)) || { echo "shader-test ended with status $status" >&2; exit 1; }
  read -r rss seconds < <(tail -n 1 "$WORK/piglit")  # after "Command exited with non-zero status 1"
  report "shader-test: $(wc -l < "$WORK/piglit.tsv") piglit files, --jobs $JOBS (${seconds} s)" "$CEILING_PIGLIT" "$rss"
else
  echo "shader-test: no piglit files ($root/tests, $list): not measured" >&2
  exceeded=1
fi
exit "$exceeded"
