#!/usr/bin/env bash
# piglit suiteA wall time: piglit's own shader_runner on Mesa llvmpipe (one process per file,
# as piglit runs it) against `pipette shader-test`, both at the same parallelism. Prints both
# wall times, their ratio and each side's pass count.
#
#   bench/piglit_bench.sh [--jobs N] [--list FILE] [--piglit-root DIR] [--pipette BIN]
set -euo pipefail

here="$(cd "$(dirname "$0")/.." && pwd)"
jobs=2
list="$here/../shared/conformance/piglit-suiteA.txt"
root=/usr/lib/x86_64-linux-gnu/piglit
pipette="$here/build/pipeline/cli/pipette"
while [ $# -gt 0 ]; do
  case "$1" in
    --jobs) jobs="$2"; shift 2 ;;
    --list) list="$2"; shift 2 ;;
    --piglit-root) root="$2"; shift 2 ;;
    --pipette) pipette="$2"; shift 2 ;;
    *) echo "usage: $0 [--jobs N] [--list FILE] [--piglit-root DIR] [--pipette BIN]" >&2; exit 2 ;;
  esac
done
[ -x "$pipette" ] || { echo "no pipette binary at $pipette (build it, or pass --pipette)" >&2; exit 2; }
[ -x "$root/bin/shader_runner" ] || { echo "no $root/bin/shader_runner (apt-get install piglit)" >&2; exit 2; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
grep -v '^\s*\(#\|$\)' "$list" > "$work/list"
count=$(wc -l < "$work/list")

# One shader_runner process per file, `jobs` at a time; each prints PIGLIT: {"result": "..."}.
run_llvmpipe() {
  cd "$root"
  PIGLIT_PLATFORM=surfaceless_egl LP_NUM_THREADS=0 xargs -P "$jobs" -I{} sh -c \
    'out=$(timeout 60 ./bin/shader_runner "{}" -auto -fbo 2>&1); r=$(printf "%s" "$out" | sed -n "s/.*\"result\": *\"\([a-z]*\)\".*/\1/p" | tail -1); echo "{}	${r:-crash}"' \
    < "$work/list" > "$work/llvmpipe.tsv"
}

start=$(date +%s.%N)
run_llvmpipe
llvmpipe=$(echo "$(date +%s.%N) - $start" | bc)

start=$(date +%s.%N)
"$pipette" shader-test --jobs "$jobs" --list "$work/list" --piglit-root "$root" --results "$work/pipette.tsv" > /dev/null || true
pipette_time=$(echo "$(date +%s.%N) - $start" | bc)

llvm_pass=$(awk -F'\t' '$2=="pass"' "$work/llvmpipe.tsv" | wc -l)
pip_pass=$(awk -F'\t' '$2=="pass"' "$work/pipette.tsv" | wc -l)
printf '%d files, --jobs %d\n' "$count" "$jobs"
printf 'llvmpipe shader_runner: %8.1f s  (%d pass)\n' "$llvmpipe" "$llvm_pass"
printf 'pipette shader-test:    %8.1f s  (%d pass)\n' "$pipette_time" "$pip_pass"
printf 'ratio: pipette takes %.3f of llvmpipe'"'"'s wall time\n' "$(echo "$pipette_time / $llvmpipe" | bc -l)"
