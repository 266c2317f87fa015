#!/usr/bin/env bash
# Gradescope runs this once when it builds the autograder image (Ubuntu): it installs the
# packages Pipette builds with and builds the `pipette` tool. PIPETTE_GIT is your course's
# copy of the Pipette repository.
set -euo pipefail
PIPETTE_GIT=${PIPETTE_GIT:-https://example.edu/course/pipette.git}
apt-get update
DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends git ca-certificates cmake g++ make \
  glslang-dev glslang-tools spirv-tools spirv-headers libglm-dev libpng-dev libjpeg-dev libtomlplusplus-dev \
  nlohmann-json3-dev libcli11-dev libtinyobjloader-dev libgtest-dev libgmock-dev
git clone --depth 1 "$PIPETTE_GIT" /opt/pipette
# Portable code: the grading machines need not have the build machine's vector units.
cmake -S /opt/pipette -B /opt/pipette/build -DCMAKE_BUILD_TYPE=Release -DPIPETTE_AVX2=OFF
cmake --build /opt/pipette/build --target pipette -j"$(nproc)"
