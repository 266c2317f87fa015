#!/usr/bin/env bash
# Runs the README's two commands on a fresh Debian 12 machine: builds a bare root with mmdebstrap
# (Essential packages, apt, git, ca-certificates), clones one commit into it, and runs
# `bash scripts/demo.sh` then `bash scripts/test.sh` there as root, reporting each with its time.
#
# Run as root on a Debian 12 host with network access to deb.debian.org. Needs mmdebstrap, a
# host tool only this script uses (it installs it with apt-get when missing; Pipette itself never
# needs it). The suiteA ctest reads ../shared/conformance beside the source, so that folder is
# copied beside the clone. Takes 10 to 40 minutes on 2 cores, most of it the build (40 on a
# machine shared with other builds).
set -euo pipefail

usage() {
  cat >&2 <<'EOF'
usage: sudo bash scripts/check-fresh-machine.sh [--keep] [--dir DIR] [--shared DIR] [--logs DIR] [COMMIT]
  COMMIT        what to clone (default: HEAD of the repository this script is in; uncommitted
                changes are not part of it)
  --keep        keep the root afterwards (unmounted), to look inside with `chroot DIR`
  --dir DIR     where to build the root (must not exist yet; default: a new folder in /var/tmp)
  --shared DIR  the folder holding conformance/ (default: ../shared beside the repository)
  --logs DIR    where the logs and the demo image go (default: build/fresh-machine)
EOF
  exit 2
}

repo="$(cd "$(dirname "$0")/.." && pwd)"
keep=0
root=""
shared="$repo/../shared"
logs="$repo/build/fresh-machine"
rev="HEAD"
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) keep=1 ;;
    --dir) root="${2:?}"; shift ;;
    --shared) shared="${2:?}"; shift ;;
    --logs) logs="${2:?}"; shift ;;
    -*) usage ;;
    *) rev="$1" ;;
  esac
  shift
done

say() { echo "check-fresh-machine: $*"; }
die() { echo "check-fresh-machine: $*" >&2; exit 1; }
minutes() { printf '%d min %02d s' $(($1 / 60)) $(($1 % 60)); }

[ "$(id -u)" -eq 0 ] || die "must run as root (mmdebstrap, mount and chroot need it): sudo bash $0"
commit="$(git -C "$repo" rev-parse --verify --quiet "$rev^{commit}")" || die "no commit '$rev' in $repo"
[ -z "$(git -C "$repo" status --porcelain --untracked-files=no)" ] ||
  say "note: $repo has uncommitted changes; they are not tested (only commit ${commit:0:10} is)"
[ -d "$shared/conformance" ] || die "$shared/conformance not found (the suiteA ctest reads it): give --shared DIR"
shared="$(cd "$shared" && pwd)"

if ! command -v mmdebstrap > /dev/null; then
  say "installing mmdebstrap (a host tool for this check only)"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends mmdebstrap > /dev/null ||
    { apt-get update -q > /dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends mmdebstrap > /dev/null; } ||
    die "could not install mmdebstrap with apt-get (no network, or not Debian?)"
fi

if [ -n "$root" ]; then
  [ ! -e "$root" ] || die "--dir $root already exists: give a path that does not (this script deletes the root afterwards)"
  mkdir -p "$root"
else
  root="$(mktemp -d /var/tmp/pipette-fresh.XXXXXX)"
fi
root="$(cd "$root" && pwd)"
mkdir -p "$logs"
logs="$(cd "$logs" && pwd)"
rm -f "$logs"/{mmdebstrap,demo,test}.log "$logs"/*-packages.txt "$logs"/baseline-not-in-root.txt "$logs/pipette-demo.png"

# --- cleaning up, whatever happens ----------------------------------------------------------

# Everything mounted at or below the root, deepest first (mountinfo's 5th field).
mounts_below_root() {
  awk -v root="$root" '$5 == root || index($5, root "/") == 1 { print $5 }' /proc/self/mountinfo | sort -r
}
cleanup() {
  local status=$?
  set +e
  # Processes still running inside the root (ours: nothing else enters it) would keep it busy.
  for proc in /proc/[0-9]*; do
    [ "$(readlink "$proc/root" 2>/dev/null)" = "$root" ] && kill -9 "${proc#/proc/}" 2>/dev/null
  done
  mounts_below_root | while read -r m; do umount "$m" 2>/dev/null || umount -l "$m"; done
  if [ -n "$(mounts_below_root)" ]; then
    echo "check-fresh-machine: could not unmount everything below $root; left it in place:" >&2
    mounts_below_root >&2
  elif [ "$keep" = 1 ]; then
    say "kept the root: $root (chroot $root bash; delete it with rm -rf --one-file-system $root)"
  else
    say "removing the root $root"
    rm -rf --one-file-system "$root"
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'echo "check-fresh-machine: interrupted" >&2; exit 130' INT TERM HUP

# --- the bare root ----------------------------------------------------------------------------

say "building a bare Debian 12 root in $root (mmdebstrap --variant=apt --include=git,ca-certificates bookworm)"
start=$SECONDS
if ! mmdebstrap --variant=apt --include=git,ca-certificates bookworm "$root" > "$logs/mmdebstrap.log" 2>&1; then
  tail -n 20 "$logs/mmdebstrap.log" >&2
  die "mmdebstrap failed (no network to deb.debian.org? a proxy to set?): $logs/mmdebstrap.log"
fi
say "root ready in $(minutes $((SECONDS - start)))"
chroot "$root" dpkg-query -W -f='${Package}\n' | sort > "$logs/bare-root-packages.txt"

# check-dependencies.sh counts a bare root as the Essential packages plus apt, worked out from
# this host's dpkg database; every package it counts must really be in the root.
bash "$repo/scripts/check-dependencies.sh" --print-baseline > "$logs/baseline-packages.txt"
if comm -23 "$logs/baseline-packages.txt" "$logs/bare-root-packages.txt" | grep . > "$logs/baseline-not-in-root.txt"; then
  die "check-dependencies.sh counts packages a bare root lacks: $(tr '\n' ' ' < "$logs/baseline-not-in-root.txt")"
fi

# --- the clone, the shared folder, the mounts -------------------------------------------------

clone="$root/work/pipette"
mkdir -p "$clone"
git -C "$clone" init --quiet
git -C "$repo" push --quiet "$clone" "$commit:refs/heads/fresh-machine-check"
git -C "$clone" checkout --quiet fresh-machine-check
mkdir -p "$root/work/shared"
cp -a "$shared/conformance" "$root/work/shared/"
say "cloned ${commit:0:10} to /work/pipette in the root, with /work/shared/conformance beside it"

cp -L /etc/resolv.conf "$root/etc/resolv.conf"  # apt inside the root needs the host's DNS
# A network that inspects TLS signs with its own certificate authority, which the host trusts
# through a bundle named by NODE_EXTRA_CA_CERTS or SSL_CERT_FILE and a bare root does not; the
# root gets that bundle (a fresh machine on the same network would be given it too), and npm
# inside it is pointed at it. Without such a variable nothing changes.
host_ca="${NODE_EXTRA_CA_CERTS:-${SSL_CERT_FILE:-}}"
root_ca_env=()
if [ -n "$host_ca" ] && [ -f "$host_ca" ]; then
  cp -L "$host_ca" "$root/etc/ssl/host-network-ca.crt"
  root_ca_env=(NODE_EXTRA_CA_CERTS=/etc/ssl/host-network-ca.crt)
  say "the host's certificate bundle ($host_ca) is given to the root for npm"
fi
mount -t proc proc "$root/proc"
for fs in sys dev; do
  mount --rbind "/$fs" "$root/$fs"
  mount --make-rslave "$root/$fs"  # unmounting it later must not reach the host's /dev
done

in_root() {
  chroot "$root" /usr/bin/env -i HOME=/root USER=root LOGNAME=root TERM=dumb LANG=C.UTF-8 "${root_ca_env[@]}" \
    PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin "$@"
}
in_root getent hosts deb.debian.org > /dev/null ||
  die "no DNS inside the root (its /etc/resolv.conf: $(grep -m1 nameserver "$root/etc/resolv.conf" || echo empty))"

# --- the README's commands --------------------------------------------------------------------

# run_step NAME: runs `bash scripts/NAME.sh` in the clone; sets step_status and step_seconds.
run_step() {
  local start=$SECONDS
  say "running bash scripts/$1.sh in the root (log: $logs/$1.log)"
  step_status=0
  in_root bash -c "cd /work/pipette && bash scripts/$1.sh" > "$logs/$1.log" 2>&1 || step_status=$?
  step_seconds=$((SECONDS - start))
  if [ "$step_status" != 0 ]; then
    echo "--- the last lines of $logs/$1.log:" >&2
    tail -n 40 "$logs/$1.log" >&2
  fi
}

run_step demo
demo_status=$step_status demo_seconds=$step_seconds
demo_note=""
if [ "$demo_status" = 0 ]; then
  if [ "$(head -c 8 "$clone/pipette-demo.png" 2>/dev/null | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; then
    cp "$clone/pipette-demo.png" "$logs/"
    demo_note=", wrote pipette-demo.png ($(stat -c %s "$logs/pipette-demo.png") bytes, copied to $logs)"
  else
    demo_status=1 demo_note=", but pipette-demo.png is missing or not a PNG"
  fi
fi

run_step test
test_status=$step_status test_seconds=$step_seconds
test_note="$(grep -E '^[0-9]+% tests passed' "$logs/test.log" | tail -n1 || true)"

verdict() { [ "$1" = 0 ] && echo pass || echo "FAIL (exit $1)"; }
echo
say "commit ${commit:0:10} on a bare Debian 12 root:"
say "  bash scripts/demo.sh: $(verdict "$demo_status") in $(minutes "$demo_seconds")$demo_note"
say "  bash scripts/test.sh: $(verdict "$test_status") in $(minutes "$test_seconds")${test_note:+ ($test_note)}"
say "  logs: $logs"
[ "$demo_status" = 0 ] && [ "$test_status" = 0 ]
