#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time: `scripts/fuzz.sh TARGET SECONDS`.
# Builds build-fuzz (clang, -DPIPETTE_FUZZ=ON: AddressSanitizer + UBSan + coverage) when needed,
# seeds the target's corpus once from the repository (tests/fuzz/README.md says from what),
# and fuzzes one process, so it shares the machine. A crash leaves its input in
# build-fuzz/fuzz-artifacts/TARGET/ and exits non-zero; the input then belongs in
# tests/fuzz/regressions/TARGET/, where the normal ctest replays it (fuzz_regression_test).
set -euo pipefail
cd "$(dirname "$0")/.."

targets="glsl_frontend spirv_interpreter obj_reader png_reader jpeg_reader scene_parser shader_test_parser"
usage() {
  echo "usage: scripts/fuzz.sh TARGET SECONDS   (TARGET: ${targets// /, })" >&2
  exit 2
}
[ $# -eq 2 ] || usage
target="$1" seconds="$2"
[[ " $targets " == *" $target "* ]] || usage
[[ "$seconds" =~ ^[0-9]+$ ]] || usage

bash scripts/setup.sh  # clang and libclang-rt-dev are on its list
build=build-fuzz
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DPIPETTE_FUZZ=ON > /dev/null
fi
cmake --build "$build" -j1 --target "pipette_fuzz_$target"

corpus="$build/fuzz-corpus/$target"
artifacts="$build/fuzz-artifacts/$target"
mkdir -p "$corpus" "$artifacts"
if [ -z "$(ls -A "$corpus")" ]; then
  bash scripts/fuzz-seeds.sh "$target" "$corpus" "$build"
fi

# Leak checking stays on; -rss_limit_mb and -malloc_limit_mb make an allocation sized by the
# input (a huge image, an absurd SIZE) a finding, as the limits in docs/errors.md demand.
# New inputs go to the first folder; the kept ones are read from the others.
inputs=("$corpus")
for kept in tests/fuzz/seeds/"$target" tests/fuzz/regressions/"$target"; do
  [ -d "$kept" ] && inputs+=("$kept")
done
exec "$build/tests/fuzz/pipette_fuzz_$target" -max_total_time="$seconds" -timeout=20 \
  -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1 -artifact_prefix="$artifacts/" \
  "${inputs[@]}"
