#!/usr/bin/env bash
# Installs every Debian 12 package that Pipette's build, tests and benchmarks need, and the npm
# projects pinned by a package-lock.json. Idempotent: what is already present is left alone.
# Run as root (or with sudo). scripts/check-dependencies.sh reads the two lists below through
# --print-packages and --print-npm-projects.
set -euo pipefail

packages=(
  build-essential cmake
  glslang-dev glslang-tools spirv-tools spirv-headers  # glslang-dev's CMake package imports glslangValidator, which glslang-tools ships
  libglm-dev libgtest-dev libgmock-dev  # GTestConfig.cmake loads the GMock targets whenever present
  libpng-dev libjpeg-dev libtinyobjloader-dev  # pipeline/assets: PNG, JPEG, OBJ
  libtomlplusplus-dev                          # pipeline/scene: scene files
  libcli11-dev nlohmann-json3-dev              # the command lines; pipette-bench's JSON
  libedit-dev                                  # pipette debug: line editing and history at the REPL prompt
  piglit                                       # the piglit_suiteA conformance test's files
  # pipette-bench's llvmpipe anchor: EGL and GL headers, Mesa's EGL and llvmpipe; FindOpenGL
  # makes OpenGL::EGL only with libopengl-dev
  libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri
  valgrind  # bench/callgrind_interpreter.sh counts instructions with callgrind
  time  # /usr/bin/time: peak RSS in bench/grade_batch.sh and bench/memory_ceilings.sh
  clang libclang-rt-dev  # build-fuzz: libFuzzer, AddressSanitizer and UBSan (scripts/fuzz.sh, scripts/test-sanitizers.sh)
  nodejs chromium  # tests/browser: the grader's HTML report in headless Chromium; tests/dap: the DAP client
)

# Folders (from the repository root) holding a package-lock.json; `npm ci` installs exactly
# what each lock file pins (npm itself is installed below when missing).
npm_projects=(
  tests/browser  # playwright-core drives Debian's chromium over the grader's HTML report
  tests/dap      # @vscode/debugadapter-testsupport drives `pipette dap` as VS Code would
)

case "${1:-}" in
  --print-packages) printf '%s\n' "${packages[@]}"; exit 0 ;;
  --print-npm-projects) [ ${#npm_projects[@]} -eq 0 ] || printf '%s\n' "${npm_projects[@]}"; exit 0 ;;
  "") ;;
  *) echo "usage: $0 [--print-packages | --print-npm-projects]" >&2; exit 2 ;;
esac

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
# with Debian's npm package, so npm cannot simply be listed in `packages`).
if [ ${#npm_projects[@]} -gt 0 ] && ! command -v npm >/dev/null 2>&1; then
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends npm
fi

# npm ci deletes node_modules and reinstalls it, so it runs only when the lock file changed
# since the last install (its checksum is kept beside the modules).
root="$(cd "$(dirname "$0")/.." && pwd)"
for project in "${npm_projects[@]}"; do
  lock_sum="$(sha256sum "$root/$project/package-lock.json" | cut -d' ' -f1)"
  stamp="$root/$project/node_modules/.installed-lock-sha256"
  if [ "$(cat "$stamp" 2>/dev/null)" != "$lock_sum" ]; then
    (cd "$root/$project" && npm ci --no-audit --no-fund --loglevel=error)
    mkdir -p "$(dirname "$stamp")" && echo "$lock_sum" > "$stamp"
  fi
done
