#!/usr/bin/env bash
# Tests scripts/check-dependencies.sh itself: with a package taken off setup.sh's list it must
# fail and name the package and a file of it (the two packages the README's commands once
# lacked on a bare Debian 12 root among them), and its npm part must catch a lock file setup.sh
# does not install and a listed folder without one. Usage: check_dependencies_test.sh BUILD_DIR
set -euo pipefail

check="$(cd "$(dirname "$0")/../.." && pwd)/scripts/check-dependencies.sh"
build="${1:?usage: $0 BUILD_DIR}"
failures=0

# expect STATUS NEEDLE... -- ARGS...: runs the check with ARGS; its exit status must be STATUS
# and its output must contain every NEEDLE.
expect() {
  local status="$1" needles=() out got
  shift
  while [ "$1" != "--" ]; do needles+=("$1"); shift; done
  shift
  got=0
  out="$(bash "$check" "$@" 2>&1)" || got=$?
  local ok=1
  [ "$got" = "$status" ] || ok=0
  for needle in "${needles[@]}"; do [[ "$out" == *"$needle"* ]] || ok=0; done
  if [ "$ok" = 1 ]; then
    echo "ok: check-dependencies $* -> $got"
  else
    echo "FAILED: check-dependencies $* exited $got (expected $status) with output:"
    echo "$out" | sed 's/^/    /'
    echo "  expected it to contain: ${needles[*]}"
    failures=$((failures + 1))
  fi
}

# Packages taken off the list (in one run, to keep it light): the check names each with one of
# its files. glslang-tools is what glslang-dev's CMake package needs (glslangValidator);
# libopengl-dev what FindOpenGL needs for OpenGL::EGL; libpng-dev is headers and a link library.
expect 1 "glslang-tools, which scripts/setup.sh neither installs" /usr/bin/glslangValidator \
  "libopengl-dev, which scripts/setup.sh neither installs" /usr/lib/x86_64-linux-gnu/libOpenGL.so \
  "libpng-dev, which scripts/setup.sh neither installs" /usr/include/libpng16/png.h -- \
  --build "$build" --without glslang-tools --without libopengl-dev --without libpng-dev

# The npm part, on a made-up tree whose setup.sh prints the lists given in PACKAGES and NPM.
tree="$(mktemp -d "${TMPDIR:-/tmp}/check-dependencies-test.XXXXXX")"
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree/scripts" "$tree/editors/vscode" "$tree/node_modules/left-alone"
echo '{}' > "$tree/editors/vscode/package-lock.json"
echo '{}' > "$tree/node_modules/left-alone/package-lock.json"  # installed modules are not projects
cat > "$tree/scripts/setup.sh" <<'EOF'
case "$1" in
  --print-packages) for p in $PACKAGES; do echo "$p"; done ;;
  --print-npm-projects) for d in $NPM; do echo "$d"; done ;;
esac
EOF
PACKAGES="" NPM="" expect 1 "editors/vscode/package-lock.json: scripts/setup.sh does not install it" -- \
  --source "$tree" --npm-only
PACKAGES="" NPM="editors/vscode tests/dap" expect 1 "runs npm ci in 'tests/dap', which has no package-lock.json" -- \
  --source "$tree" --npm-only
# Listed, and Node.js's package on the list: passes where npm is installed; where it is not,
# the check must say so. (npm itself is either part of that package, as a NodeSource nodejs
# has it, or Debian's npm, which setup.sh installs when Node.js lacks it: either way only the
# package of node must be listed.)
if npm="$(command -v npm)" && node="$(command -v node)"; then
  node_package="$(dpkg-query -S "$(realpath "$node")" | sed 's/:.*//')"
  PACKAGES="" NPM="editors/vscode" expect 1 "$node_package, which scripts/setup.sh neither installs" -- \
    --source "$tree" --npm-only
  PACKAGES="$node_package" NPM="editors/vscode" expect 0 "1 npm lock files" -- --source "$tree" --npm-only
else
  PACKAGES="" NPM="editors/vscode" expect 1 "npm is not installed" -- --source "$tree" --npm-only
fi

# And the real tree as it is passes (the ctest dependencies_installed_by_setup runs the full check).
expect 0 "npm lock files" -- --npm-only

[ "$failures" = 0 ] || { echo "$failures case(s) failed"; exit 1; }
echo "all cases passed"
