#!/usr/bin/env bash
# The hostile corpus (tests/inputs/hostile/, docs/errors.md) through every command of the real
# `pipette` tool. Each run must exit non-zero without a signal within the time limit, name the
# input file in what it prints, print no internal error, and leave no file behind; no input is
# changed. The valid inputs in the corpus must work. Known gaps are in known_failures.txt (the
# list only shrinks: a gap that is fixed fails this test until its line is taken out).
# Usage: hostile_corpus_test.sh PIPETTE SOURCE_DIR
set -u
pipette=$(realpath "$1")
source_dir=$(cd "$2" && pwd)
corpus=$source_dir/tests/inputs/hostile
examples=$source_dir/shaders/examples
limit_seconds=${PIPETTE_HOSTILE_LIMIT:-20}
known=$corpus/known_failures.txt
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/run" "$work/submission"

failures=0 runs=0 known_seen=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# "command file" pairs that are known not to fail yet, each with its reason after a '#'.
is_known() {
  sed 's/ *#.*//' "$known" | grep -qxF "$1 $2"
}

checksum_corpus() { (cd "$corpus" && find . -type f -print0 | sort -z | xargs -0 sha256sum); }

# run_pipette NAME_TO_FIND ARGS...: runs in an empty folder; sets rc, out, seconds.
run_pipette() {
  local started ended
  rm -rf "$work/run" && mkdir "$work/run"
  started=$(date +%s%N)
  (cd "$work/run" && timeout -s KILL "$limit_seconds" "$pipette" "$@" >"$work/stdout" 2>"$work/stderr")
  rc=$?
  ended=$(date +%s%N)
  seconds=$(((ended - started) / 1000000000))
  out=$(cat "$work/stdout" "$work/stderr")
  runs=$((runs + 1))
}

# expect_error LABEL FILE ARGS...: pipette ARGS must refuse FILE cleanly.
expect_error() {
  local label=$1 file=$2
  shift 2
  run_pipette "$@"
  local name
  name=$(basename "$file")
  local problems=()
  [ "$rc" -eq 0 ] && problems+=("exit status 0")
  [ "$rc" -ge 124 ] && problems+=("exit status $rc (a signal or the ${limit_seconds} s limit)")
  [[ "$out" == *"$name"* ]] || problems+=("the message does not name $name")
  [[ "$out" =~ internal\ error|terminate\ called|Aborted|Sanitizer|bad_alloc ]] && problems+=("an internal error")
  [ -n "$(ls -A "$work/run")" ] && problems+=("left files behind: $(ls -A "$work/run" | tr '\n' ' ')")
  if is_known "$label" "$name"; then
    known_seen=$((known_seen + 1))
    [ ${#problems[@]} -eq 0 ] && fail "$label $name: now refused cleanly; take its line out of known_failures.txt"
    return
  fi
  if [ ${#problems[@]} -gt 0 ]; then
    fail "pipette $* -> ${problems[*]}"
    echo "$out" | head -5 | sed 's/^/    /'
  fi
}

# expect_ok ARGS...: a valid input works.
expect_ok() {
  run_pipette "$@"
  [ "$rc" -eq 0 ] || { fail "pipette $* -> exit $rc on a valid input"; echo "$out" | head -5 | sed 's/^/    /'; }
}

before=$(checksum_corpus)

# 1. Every command over every input of the top folder: each must be refused.
for f in "$corpus"/*.*; do
  case $f in *.txt | *.md) continue ;; esac
  expect_error compile "$f" compile "$f"
  expect_error compile-spirv "$f" compile --spirv "$f"
  expect_error render "$f" render "$f"
  expect_error shader-test "$f" shader-test "$f"
  expect_error grade "$f" grade "$f" "$work/submission"
  # The place each kind of file is meant for.
  case $f in
    *.vert) expect_error render-pair "$f" render "$f" "$examples/lambert.frag" ;;
    *.frag) expect_error render-pair "$f" render "$examples/lambert.vert" "$f" ;;
    *.png | *.jpg) expect_error render-texture "$f" render "$examples/textured.vert" "$examples/textured.frag" --texture "uDiffuseMap=$f" ;;
    *.obj) expect_error render-mesh "$f" render "$examples/lambert.vert" "$examples/lambert.frag" --mesh "$f" ;;
  esac
done

# 2. Shaders that compile but cannot run to the end: compile says ok, render refuses.
for f in "$corpus"/at_run_time/*; do
  expect_ok compile "$f"
  case $f in
    *.vert) expect_error render-pair "$f" render "$f" "$corpus/valid/white.frag" --size 64x48 ;;
    *.frag) expect_error render "$f" render "$f" --size 64x48 ;;
  esac
done

# 3. A pair that compiles stage by stage and does not link.
pair=$corpus/link_mismatch
expect_error compile-pair "$pair/shader.frag" compile "$pair/shader.vert" "$pair/shader.frag"
expect_error render-pair "$pair/shader.frag" render "$pair/shader.vert" "$pair/shader.frag"

# 4. Directories and missing paths given as files.
for command in "compile" "compile --spirv" "render" "shader-test"; do
  # shellcheck disable=SC2086
  expect_error "$command" "hostile" $command "$corpus"
  # shellcheck disable=SC2086
  expect_error "$command" "no_such_file.frag" $command "$work/no_such_file.frag"
done

# 5. Output paths: an input, or a file of another kind, is not replaced.
cp "$examples/lambert.frag" "$work/phong.frag"
expect_error render-output "phong.frag" render "$examples/lambert.vert" "$examples/lambert.frag" --size 32x32 -o "$work/phong.frag"
cmp -s "$examples/lambert.frag" "$work/phong.frag" || fail "render -o phong.frag changed the file"
expect_error render-output "lambert.frag" render "$examples/lambert.vert" "$examples/lambert.frag" --size 32x32 -o "$examples/lambert.frag"
expect_error render-output "red_4x4.png" render "$examples/textured.vert" "$examples/textured.frag" --texture "uDiffuseMap=$corpus/valid/red_4x4.png" --size 32x32 -o "$corpus/valid/red_4x4.png"
expect_error render-output "hostile" render "$examples/lambert.vert" "$examples/lambert.frag" --size 32x32 -o "$corpus"
expect_ok render "$examples/lambert.vert" "$examples/lambert.frag" --size 32x32 -o "$work/phong.frag" --force

# 6. The valid inputs of the corpus work.
cp "$corpus/valid/red_4x4.png" "$work/old.png"
expect_ok render "$examples/textured.vert" "$examples/textured.frag" --texture "uDiffuseMap=$corpus/valid/red_4x4.png" --size 32x32 -o "$work/old.png"
cmp -s "$corpus/valid/red_4x4.png" "$work/old.png" && fail "render -o old.png did not replace the old PNG"
expect_ok shader-test "$corpus/valid/green.shader_test"
expect_ok compile --spirv "$corpus/valid/white.spv"
expect_ok render "$corpus/valid/small_sphere.toml" -o "$work/sphere.png"

[ "$(checksum_corpus)" = "$before" ] || fail "a file of the corpus was changed"
listed=$(grep -cv '^\s*\(#\|$\)' "$known")
[ "$known_seen" -eq "$listed" ] || fail "known_failures.txt lists $listed runs, $known_seen were run: a stale line?"
echo "$runs runs, $failures failures, $known_seen known gaps (known_failures.txt)"
[ "$failures" -eq 0 ]
