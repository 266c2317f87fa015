#!/usr/bin/env bash
# Installs every Debian 12 package that Pipette's build, tests and benchmarks need.
# Idempotent: packages already present are left alone. Run as root (or with sudo).
set -euo pipefail

packages=(
  build-essential cmake
  glslang-dev glslang-tools spirv-tools spirv-headers  # glslang-dev's CMake package imports glslangValidator, which glslang-tools ships
  libglm-dev libgtest-dev
  libpng-dev libjpeg-dev libtinyobjloader-dev  # pipeline/assets: PNG, JPEG, OBJ
  libtomlplusplus-dev                          # pipeline/scene: scene files
  libcli11-dev nlohmann-json3-dev              # the command lines; pipette-bench's JSON
  piglit                                       # the piglit_suiteA conformance test's files
  # pipette-bench's llvmpipe anchor: EGL and GL headers, Mesa's EGL and llvmpipe; FindOpenGL
  # makes OpenGL::EGL only with libopengl-dev
  libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri
  valgrind  # bench/callgrind_interpreter.sh counts instructions with callgrind
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -q
  $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
