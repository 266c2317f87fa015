#!/usr/bin/env bash
# Fills a fuzz target's corpus folder with the repository's own inputs of its kind (called by
# scripts/fuzz.sh): `scripts/fuzz-seeds.sh TARGET CORPUS_DIR BUILD_DIR`. The SPIR-V seeds are
# the frontend's output for shaders/ and for a sample of the piglit list (every 100th file, so
# that seeding takes a minute, not an hour, under the sanitizers).
set -euo pipefail
cd "$(dirname "$0")/.."
target="$1" corpus="$2" build="$3"

piglit_root=""
for dir in /usr/lib/x86_64-linux-gnu/piglit /usr/lib/piglit; do
  [ -d "$dir/tests" ] && piglit_root="$dir" && break
done
piglit_sample() {
  [ -n "$piglit_root" ] && [ -f ../shared/conformance/piglit-suiteA.txt ] || return 0
  awk -v root="$piglit_root" 'NR % 100 == 1 { print root "/" $0 }' ../shared/conformance/piglit-suiteA.txt
}
repo_files() { git ls-files -- "$@"; }

n=0
case "$target" in
  glsl_frontend)  # byte 0 picks the stage (even: vertex, odd: fragment), as the entry reads it
    while read -r f; do
      case "$f" in *.vert) stage='\x00' ;; *.frag) stage='\x01' ;; *) continue ;; esac
      { printf "$stage"; cat "$f"; } > "$corpus/$n.glsl"; n=$((n + 1))
    done < <(repo_files '*.vert' '*.frag') ;;
  spirv_interpreter)
    cmake --build "$build" -j1 --target pipette_spirv_seeds
    mapfile -t files < <(repo_files '*.vert' '*.frag' '*.shader_test'; piglit_sample)
    "$build/tests/fuzz/pipette_spirv_seeds" "$corpus" "${files[@]}" ;;
  obj_reader) repo_files '*.obj' | xargs -r cp -t "$corpus" ;;
  png_reader) repo_files '*.png' | xargs -r cp -t "$corpus" ;;
  jpeg_reader) repo_files '*.jpg' '*.jpeg' | xargs -r cp -t "$corpus" ;;
  scene_parser) repo_files 'shaders/*.toml' | xargs -r cp --backup=numbered -t "$corpus" ;;
  shader_test_parser)
    while read -r f; do cp "$f" "$corpus/$n.shader_test"; n=$((n + 1)); done < <(repo_files '*.shader_test'; piglit_sample) ;;
  *) echo "fuzz-seeds: unknown target '$target'" >&2; exit 2 ;;
esac
echo "seeded $(ls "$corpus" | wc -l) inputs into $corpus"
