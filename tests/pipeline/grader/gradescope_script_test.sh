#!/usr/bin/env bash
# The example's Gradescope run_autograder, run as Gradescope runs it but under a scratch root:
# the assignment in autograder/source, a submission in autograder/submission; the results file
# must appear with the full score for the right submission and a partial one for a wrong one.
# usage: gradescope_script_test.sh PIPETTE SOURCE_DIR
set -euo pipefail
PIPETTE=$1
SOURCE=$2
ROOT=$(mktemp -d)
trap 'rm -rf "$ROOT"' EXIT
A="$SOURCE/shaders/assignments/blinn-phong"
for sample in right:11.0 wrong-half-vector:5.697; do
  name=${sample%%:*} score=${sample##*:}
  rm -rf "$ROOT/autograder"
  mkdir -p "$ROOT/autograder/source"
  cp -r "$A" "$ROOT/autograder/source/"
  cp -r "$A/submissions/$name" "$ROOT/autograder/submission"
  PIPETTE_ROOT=$ROOT PIPETTE=$PIPETTE bash "$A/platforms/gradescope/run_autograder"
  grep -q "^  \"score\": $score," "$ROOT/autograder/results/results.json" || {
    echo "$name: expected score $score in results.json:"; head -3 "$ROOT/autograder/results/results.json"; exit 1; }
  echo "$name: score $score"
done
