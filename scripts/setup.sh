#!/usr/bin/env bash
# Installs every Debian 12 package that Pipette's build, tests and benchmarks need.
# Idempotent: packages already present are left alone. Run as root (or with sudo).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  glslang-dev glslang-tools spirv-tools spirv-headers  # glslang-dev's CMake package imports glslangValidator, which glslang-tools ships
  libglm-dev libgtest-dev libgmock-dev
  libpng-dev libjpeg-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libtinyobjloader-dev
  piglit libegl-dev libgl-dev libgles-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri  # FindOpenGL makes OpenGL::EGL only with libopengl-dev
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
