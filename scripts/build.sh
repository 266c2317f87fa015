#!/usr/bin/env bash
# Configures and builds Pipette into ./build (after scripts/setup.sh has installed the packages).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-RelWithDebInfo}" > /dev/null
cmake --build build -j"$(nproc)"
