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
  nodejs chromium  # tests/browser: the grader's HTML report loaded in headless Chromium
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

# npm, unless the installed Node.js brings its own (a NodeSource nodejs does, and conflicts
# with Debian's npm package).
if ! command -v npm >/dev/null 2>&1; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends npm
fi

# The npm packages the tests drive Chromium with, exactly as pinned by the lock file.
browser_dir="$(dirname "$0")/../tests/browser"
if [ ! -f "$browser_dir/node_modules/.package-lock.json" ] || ! cmp -s "$browser_dir/package-lock.json" "$browser_dir/node_modules/.package-lock.json.installed"; then
  (cd "$browser_dir" && npm ci --no-audit --no-fund --loglevel=error && cp package-lock.json node_modules/.package-lock.json.installed)
fi
