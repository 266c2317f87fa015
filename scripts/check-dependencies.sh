#!/usr/bin/env bash
# Checks that every file a configured and built tree reads from the system comes from a Debian
# package that scripts/setup.sh installs (or pulls in), or that a bare Debian 12 root already has,
# and that every npm lock file in the tree is installed by setup.sh. Run by the ctest
# `dependencies_installed_by_setup`; tests/scripts/check_dependencies_test.sh tests the check.
#
# The files: the CMake files the configure step loaded, the files the imported targets of those
# packages name (CMake insists they exist), the cache paths the project's own find_* calls found,
# the headers in the compiler's depfiles, the libraries on the link lines, the compiler and the
# tools the build runs, the shared libraries the built programs load, and the programs (and
# absolute paths) on the tests' command lines. Each is mapped to its package with `dpkg -S`.
# Not seen: what a program opens with dlopen (Mesa's EGL and DRI drivers under pipette-bench,
# which setup.sh lists by name) and what a test reads by a path it builds itself.
#
# The bare root is what `mmdebstrap --variant=apt bookworm DIR` makes (scripts/check-fresh-machine.sh):
# the Essential:yes packages plus apt, with their Depends and Pre-Depends. Not Priority:required
# (that is --variant=required): a package only "required" is not on the machine the README names.
set -Eeuo pipefail
trap 'echo "check-dependencies: internal error at line $LINENO: $BASH_COMMAND" >&2' ERR
export LC_ALL=C  # sort, comm and awk agree on one byte order

usage() {
  cat >&2 <<'EOF'
usage: scripts/check-dependencies.sh [--build DIR] [--source DIR] [--without PKG]... [--npm-only] [--list]
                                     [--print-baseline]
  --build DIR       the configured and built tree (default: build)
  --source DIR      the tree whose scripts/setup.sh and package-lock.json files are checked
                    (default: the repository this script is in)
  --without PKG     act as if scripts/setup.sh did not list PKG (the check's own test uses it)
  --npm-only        check only that the npm lock files are installed by setup.sh
  --list            print every system file with its package and why the build reads it
  --print-baseline  print the packages of a bare Debian 12 root (as this machine's dpkg knows them)
EOF
  exit 2
}

here="$(cd "$(dirname "$0")/.." && pwd)"
source_dir="$here"
build_dir="build"
without=()
npm_only=0
list=0
print_baseline=0
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build_dir="${2:?}"; shift ;;
    --source) source_dir="$(cd "${2:?}" && pwd)"; shift ;;
    --without) without+=("${2:?}"); shift ;;
    --npm-only) npm_only=1 ;;
    --list) list=1 ;;
    --print-baseline) print_baseline=1 ;;
    *) usage ;;
  esac
  shift
done

work="$(mktemp -d "${TMPDIR:-/tmp}/check-dependencies.XXXXXX")"
trap 'rm -rf "$work"' EXIT
problems="$work/problems"
: > "$problems"

fail() { echo "check-dependencies: $*" >&2; exit 1; }

# --- the packages that are allowed ---------------------------------------------------------

# One line per installed package: name, essential, priority, provides, pre-depends, depends.
dpkg-query -W -f='${Package}\t${db:Status-Abbrev}\t${Essential}\t${Priority}\t${Provides}\t${Pre-Depends}\t${Depends}\n' |
  awk -F'\t' '$2 ~ /^ii/' > "$work/installed"

# Closes a set of packages (one per line on stdin; "ESSENTIAL" stands for every Essential:yes
# package) under Depends and Pre-Depends, as apt would install them on a bare root: of
# "a | b" always a, as apt takes it (even when this machine has b instead: a's own dependencies
# are then unknown here and left out, which can only make the check stricter); of several
# installed providers of a virtual package the one of highest priority (mawk for "awk").
dependency_closure() {
  awk -F'\t' '
    function bare(s) { gsub(/\([^)]*\)/, "", s); gsub(/[ \t]/, "", s); sub(/:.*/, "", s); return s }
    function rank(p) { return prio[p] == "required" ? 1 : prio[p] == "important" ? 2 : prio[p] == "standard" ? 3 : 4 }
    function provider(v,   n, i, c, best) {
      n = split(providers[v], c, " "); best = ""
      for (i = 1; i <= n; i++) if (best == "" || rank(c[i]) < rank(best)) best = c[i]
      return best
    }
    function resolve(group,   alt, a) {
      split(group, alt, "|"); a = bare(alt[1])
      return (a in installed) ? a : (a in providers) ? provider(a) : a
    }
    function add(p) { if (p != "" && !(p in chosen)) { chosen[p] = 1; queue[++tail] = p } }
    FNR == NR {
      installed[$1] = 1; prio[$1] = $4
      if ($3 == "yes") essential[$1] = 1
      n = split($5, pv, ",")
      for (i = 1; i <= n; i++) { v = bare(pv[i]); if (v != "") providers[v] = providers[v] " " $1 }
      deps[$1] = deps[$1] "," $6 "," $7
      next
    }
    $1 == "ESSENTIAL" { for (p in essential) add(p); next }
    { add(bare($1)) }
    END {
      for (head = 1; head <= tail; head++) {
        n = split(deps[queue[head]], group, ",")
        for (i = 1; i <= n; i++) if (group[i] ~ /[^ ]/) add(resolve(group[i]))
      }
      for (p in chosen) print p
    }' "$work/installed" - | sort -u
}

setup_script="$source_dir/scripts/setup.sh"
[ -f "$setup_script" ] || fail "no $setup_script"
bash "$setup_script" --print-packages | sed '/^ *$/d' | sort -u > "$work/setup-all"
printf '%s\n' "${without[@]+"${without[@]}"}" | sed '/^$/d' | sort -u > "$work/without"
comm -23 "$work/setup-all" "$work/without" > "$work/setup"

printf 'ESSENTIAL\napt\n' | dependency_closure > "$work/baseline"
if [ "$print_baseline" = 1 ]; then cat "$work/baseline"; exit 0; fi

cut -f1 "$work/installed" | sort -u > "$work/installed-names"
comm -23 "$work/setup" "$work/installed-names" | while read -r p; do
  echo "scripts/setup.sh lists $p, which is not installed here: run bash scripts/setup.sh first" >> "$problems"
done
cat "$work/baseline" "$work/setup" | dependency_closure > "$work/allowed"
# setup.sh installs Debian's npm only when the installed Node.js lacks its own (a NodeSource
# nodejs brings npm and conflicts with Debian's), so the package npm itself counts as set up
# whenever there are npm projects. Only npm: what it depends on (nodejs above all) must be
# listed, so it is added after the closure.
if [ -n "$(bash "$setup_script" --print-npm-projects)" ]; then
  { cat "$work/allowed"; echo npm; } | sort -u > "$work/allowed-npm" && mv "$work/allowed-npm" "$work/allowed"
fi

# --- the npm projects -----------------------------------------------------------------------

# Every package-lock.json in the tree must be in setup.sh's npm_projects (which runs npm ci
# there), every listed project must have one, and npm and node then count as programs to check.
check_npm_projects() {
  (cd "$source_dir" && find . \( -path ./build -o -path './build-*' -o -name node_modules -o -name .git \) -prune \
     -o -name package-lock.json -print) | sed 's|^\./||; s|/\{0,1\}package-lock.json$||; s|^$|.|' | sort -u > "$work/locks"
  bash "$setup_script" --print-npm-projects | sed '/^ *$/d; s|^\./||; s|/$||; s|^$|.|' | sort -u > "$work/npm-projects"
  comm -23 "$work/locks" "$work/npm-projects" | while read -r d; do
    echo "$d/package-lock.json: scripts/setup.sh does not install it (add '$d' to npm_projects there, which runs npm ci)" >> "$problems"
  done
  comm -13 "$work/locks" "$work/npm-projects" | while read -r d; do
    echo "scripts/setup.sh runs npm ci in '$d', which has no package-lock.json" >> "$problems"
  done
  if [ -s "$work/npm-projects" ]; then
    for program in npm node; do
      if path="$(command -v "$program")"; then echo "program setup.sh runs for npm_projects	$path"
      else echo "$program is not installed, and scripts/setup.sh runs npm ci (install Debian's npm there)" >> "$problems"; fi
    done
  fi
}

# --- the files the build reads ---------------------------------------------------------------

cache_value() { sed -n "s|^$1:[A-Z]*=||p" "$build_dir/CMakeCache.txt" | head -n1; }

# CMake files the configure step read, and the files their imported targets name.
cmake_files() {
  local list="$build_dir/CMakeFiles/Makefile.cmake"
  [ -f "$list" ] || fail "$list not found: check-dependencies reads a Makefile build (scripts/build.sh makes one)"
  sed -n '/^set(CMAKE_MAKEFILE_DEPENDS/,/^ *)/s|^ *"\(/[^"]*\)"$|\1|p' "$list" | tee "$work/cmake-files" |
    sed 's|^|CMake file loaded by the configure step\t|'
  # An export file names its files as ${_IMPORT_PREFIX}/...: its folder taken up as many times
  # as the folder's main targets file says ("get_filename_component(_IMPORT_PREFIX ... PATH)").
  tr '\n' '\0' < "$work/cmake-files" | xargs -0 -r awk '
    function folder(p) { sub(/\/[^\/]*$/, "", p); return p }
    /get_filename_component\(_IMPORT_PREFIX "\$\{_IMPORT_PREFIX\}" PATH\)/ {
      if (++ups[FILENAME] > depth[folder(FILENAME)]) depth[folder(FILENAME)] = ups[FILENAME]
    }
    match($0, /(_cmake_import_check_files_for_|_IMPORT_CHECK_FILES_FOR_)[^ ]* "[^"]*"/) {
      entry = substr($0, RSTART, RLENGTH); sub(/^(_cmake_import_check_files_for_|_IMPORT_CHECK_FILES_FOR_)/, "", entry)
      split(entry, part, " "); gsub(/"/, "", part[2])
      target[++n] = part[1]; file[n] = part[2]; from[n] = folder(FILENAME)
    }
    END {
      for (i = 1; i <= n; i++) {
        prefix = from[i]; for (k = 0; k < depth[from[i]]; k++) prefix = folder(prefix)
        sub(/\$\{_IMPORT_PREFIX\}/, prefix, file[i])
        print "file of the imported target " target[i] "\t" file[i]
      }
    }'
}

# Paths the project's own find_file/find_path/find_library/find_program calls found.
project_find_results() {
  local src
  src="$(cache_value CMAKE_HOME_DIRECTORY)"
  find "$src" \( -path "$src/build*" -o -name .git \) -prune -o \( -name CMakeLists.txt -o -name '*.cmake' \) -print |
    { xargs -r grep -ho 'find_\(file\|path\|library\|program\)( *[A-Za-z0-9_]*' || true; } | sed 's|.*( *||' | sort -u |
    while read -r var; do
      local value
      value="$(cache_value "$var")"
      case "$value" in /*) echo "found by the project's find_* ($var)	$value" ;; esac
    done
}

# Headers from the compiler's depfiles (target: dep dep \ ...).
headers() {
  find "$build_dir" -name '*.o.d' -print0 | xargs -0 -r awk '
    { for (i = 1; i <= NF; i++) if ($i ~ /^\// && $i !~ /:$/ && !seen[$i]++) print "header the compiler included\t" $i }'
}

# Libraries on the link lines (-lNAME resolved the way the compiler driver finds it), the ones
# the driver adds itself, and the programs it and the build run.
link_inputs_and_tools() {
  local cxx lib
  cxx="$(cache_value CMAKE_CXX_COMPILER)"
  find "$build_dir" -name link.txt -path '*/CMakeFiles/*' -print0 | xargs -0 -r cat | tr ' ' '\n' | tr -d '"' |
    { grep -E '^(/.*\.(a|so)(\.[0-9a-z.]+)?|-l[^ ]+)$' || true; } | sort -u > "$work/link-words"
  sed -n 's|^-l||p' "$work/link-words" | { cat; printf '%s\n' stdc++ m gcc_s gcc c; } | sort -u |
    while read -r lib; do
      local found
      found="$("$cxx" -print-file-name="lib$lib.so")"
      [ "${found#/}" != "$found" ] || found="$("$cxx" -print-file-name="lib$lib.a")"
      [ "${found#/}" != "$found" ] && echo "library linked (-l$lib)	$found" || echo "library -l$lib, which the compiler cannot find" >> "$problems"
    done
  sed -n 's|^/|library linked\t/|p' "$work/link-words"
  for object in Scrt1.o crti.o crtbeginS.o crtendS.o crtn.o; do
    echo "start file the compiler links	$("$cxx" -print-file-name="$object")"
  done
  for tool in cc1plus collect2 as ld; do
    local prog
    prog="$("$cxx" -print-prog-name="$tool")"
    [ "${prog#/}" != "$prog" ] || prog="$(command -v "$prog" || echo "$prog")"
    echo "program the compiler runs	$prog"
  done
  for var in CMAKE_CXX_COMPILER CMAKE_AR CMAKE_RANLIB CMAKE_MAKE_PROGRAM CMAKE_COMMAND CMAKE_CTEST_COMMAND; do
    echo "program the build runs ($var)	$(cache_value "$var")"
  done
}

# Shared libraries the built programs load (ldd: what the dynamic loader would map).
runtime_libraries() {
  find "$build_dir" -type f -perm -u+x -not -path '*/CMakeFiles/*' -print0 | xargs -0 -r ldd 2>/dev/null |
    awk -v build="$build_dir/" -v problems="$problems" '
      /^[^\t].*:$/ { exe = substr($0, 1, length($0) - 1); if (index(exe, build) == 1) exe = substr(exe, length(build) + 1); next }
      /=> not found/ { print "build/" exe " needs " $1 ", which is not installed" >> problems; next }
      /=> \// { path = $3 } $1 ~ /^\// { path = $1 }
      path != "" && !seen[path]++ { print "shared library " exe " loads\t" path }
      { path = "" }'
}

# Programs and absolute paths on the tests' command lines (ctest's JSON, one string a line).
test_commands() {
  "$(cache_value CMAKE_CTEST_COMMAND)" --test-dir "$build_dir" --show-only=json-v1 2>/dev/null | awk '
    /"command" :/ { in_command = 1; first = 1; next }
    in_command && /^ *\]/ { in_command = 0; next }
    in_command && /"/ {
      s = $0; sub(/^ *"/, "", s); sub(/",? *$/, "", s); gsub(/\\\//, "/", s); gsub(/\\\\/, "\\", s)
      if (first) print "program a test runs\t" s
      else if (s ~ /^\//) print "path on a test command line\t" s
      first = 0
    }' | sort -u | while IFS=$'\t' read -r why path; do
      case "$path" in
        /*) printf '%s\t%s\n' "$why" "$path" ;;
        *) printf '%s\t%s\n' "$why" "$(command -v "$path" || echo "$path")" ;;
      esac
    done
}

collect_build_files() {
  [ -f "$build_dir/CMakeCache.txt" ] || fail "$build_dir/CMakeCache.txt not found: configure and build first (bash scripts/build.sh)"
  find "$build_dir" -name '*.o.d' -print -quit | grep -q . || fail "no depfiles in $build_dir: build it first (bash scripts/build.sh)"
  cmake_files
  project_find_results
  headers
  link_inputs_and_tools
  runtime_libraries
  test_commands
}

# --- mapping files to packages -----------------------------------------------------------------

# Paths of the project itself (the source, the build, the ../shared folder beside the source)
# are not the system's; the rest are normalised (.. removed), and a symlink adds its target.
system_paths() {
  local roots=("$source_dir" "$source_dir/../shared")
  if [ -f "$build_dir/CMakeCache.txt" ]; then
    roots+=("$build_dir" "$(cache_value CMAKE_HOME_DIRECTORY)" "$(cache_value CMAKE_HOME_DIRECTORY)/../shared")
  fi
  realpath -m "${roots[@]}" > "$work/project-roots"
  : > "$work/links"
  awk -F'\t' '$2 != "" && !seen[$2]++' > "$work/candidates-unique"
  # realpath prints one line per argument, in order: -s only removes "..", without -s it
  # also resolves symlinks.
  cut -f2 "$work/candidates-unique" | tr '\n' '\0' | xargs -0 -r realpath -m -s > "$work/normal"
  cut -f2 "$work/candidates-unique" | tr '\n' '\0' | xargs -0 -r realpath -m > "$work/resolved"
  paste "$work/candidates-unique" "$work/normal" "$work/resolved" | awk -F'\t' -v OFS='\t' '
    FNR == NR { root[++roots] = $0; next }
    function ours(p,   i) { for (i = 1; i <= roots; i++) if (p == root[i] || index(p, root[i] "/") == 1) return 1; return 0 }
    ours($3) { next }
    { print $1, $3; if ($4 != $3) { print $1 " (the file the link points to)", $4; print $3, $4 > links } }' \
    links="$work/links" "$work/project-roots" - | sort -t$'\t' -k2,2 -u
}

# dpkg -S for each path on stdin; a path dpkg does not know is tried under its merged-/usr twin
# (/lib <-> /usr/lib), since a package records the one it shipped.
# Prints "path<TAB>owner1, owner2", or "path<TAB>" when no package has it.
owners_of() {
  local paths="$work/lookup-paths" found="$work/lookup-found"
  cat > "$paths"
  dpkg_owners < "$paths" > "$found"
  cut -f1 "$found" | sort -u > "$work/lookup-known"
  sort -u "$paths" | comm -23 - "$work/lookup-known" | awk "$usr_twin" | dpkg_owners |
    awk -F'\t' -v OFS='\t' "$usr_twin_field" >> "$found"
  awk -F'\t' 'FNR == NR { owner[$1] = $2; next } { print $0 "\t" owner[$0] }' "$found" "$paths"
}
# The merged-/usr twin of a path: /usr/lib/x <-> /lib/x (also bin, sbin, lib64...).
twin_function='function twin(p) { if (p ~ /^\/usr\/(bin|sbin|lib[^\/]*)\//) return substr(p, 5); if (p ~ /^\/(bin|sbin|lib[^\/]*)\//) return "/usr" p; return "" }'
usr_twin="$twin_function"' { t = twin($0); if (t != "") print t }'
usr_twin_field="$twin_function"' { $1 = twin($1); print }'
dpkg_owners() {  # "owners: path" -> "path<TAB>owners"; diversion notes and unknown paths dropped
  tr '\n' '\0' | { xargs -0 -r dpkg-query -S 2>/dev/null || true; } |
    sed -n '/^diversion by/d; s|^\(.*\): \(/.*\)$|\2\t\1|p'
}

# Judges each file (why<TAB>path on stdin) by its owners; writes the problems and, with --list,
# every file with its package.
judge_files() {
  system_paths > "$work/files"
  cut -f2 "$work/files" | owners_of > "$work/owners"
  awk -F'\t' -v list="$list" -v problems="$problems" -v summary="$work/summary" '
    FILENAME == ARGV[1] { allowed[$1] = 1; next }
    FILENAME == ARGV[2] { owners[$1] = $2; next }
    FILENAME == ARGV[3] { link_target[$1] = $2; next }
    {
      why = $1; path = $2; n = split(owners[path], o, ", *"); ok = 0; names = ""
      for (i = 1; i <= n; i++) { sub(/:.*/, "", o[i]); names = names (i > 1 ? ", " : "") o[i]; if (o[i] in allowed) ok = 1 }
      if (list) printf "%-28s %s (%s)\n", (n ? names : (path in link_target ? "(unpackaged link)" : "(no package)")), path, why
      # A link no package ships (update-alternatives made /usr/bin/c++) is judged by its target.
      if (n == 0) { if (!(path in link_target)) printf "%s (%s) is not from any Debian package\n", path, why >> problems }
      else if (!ok) { count[names]++; if (count[names] <= 3) example[names] = example[names] "\n    " path " (" why ")" }
      if (n) packages[names] = 1
      files++
    }
    END {
      for (p in count) printf "%s, which scripts/setup.sh neither installs nor pulls in, has %d file%s the build, the tests or setup.sh use:%s%s\n",
        p, count[p], (count[p] > 1 ? "s" : ""), example[p], (count[p] > 3 ? "\n    ..." : "") >> problems
      np = 0; for (p in packages) np++
      printf "%d system files from %d packages", files, np > summary
    }' "$work/allowed" "$work/owners" "$work/links" "$work/files"
}

# --- the verdict ------------------------------------------------------------------------------

check_npm_projects > "$work/candidates"
[ "$npm_only" = 1 ] || collect_build_files >> "$work/candidates"
judge_files < "$work/candidates"

if [ -s "$problems" ]; then
  echo "check-dependencies: FAILED: a fresh Debian 12 machine would lack these after scripts/setup.sh:" >&2
  sed 's|^|  |' "$problems" >&2
  echo "Fix scripts/setup.sh: add each package to its packages (what a listed package Depends on counts, its Recommends do not) and each npm folder to its npm_projects." >&2
  exit 1
fi
echo "check-dependencies: $(cat "$work/summary")$([ "$npm_only" = 1 ] && echo " (npm only)"), $(wc -l < "$work/locks") npm lock files;" \
     "all installed by scripts/setup.sh ($(wc -l < "$work/setup") packages, $(wc -l < "$work/allowed") with what they pull in)" \
     "or in a bare Debian 12 root ($(wc -l < "$work/baseline") packages)"
