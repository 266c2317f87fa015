#!/usr/bin/env bash
# Set-up, build, and the built-in demo image: the README's first command.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh
./build/pipeline/cli/pipette render -o pipette-demo.png
