#!/bin/sh
# Runs a command on the committed project inside a brand-new Debian 12 root,
# the way a newcomer's machine sees it: nothing installed but apt.
#
#   scripts/ci-fresh-root.sh [--artifacts DIR] COMMAND [ARGS...]     (as root)
#
# The root is made by mmdebstrap (variant apt). `git archive HEAD` of this
# checkout (committed files only, as on a clone) goes to /src/project, and
# COMMAND runs there as root, with CI=true and no stdin. ../shared, when it is
# beside the project, is mounted read-only at /src/shared (where the tests
# look for its assets); DIR, when given, read-write at /src/artifacts (to hand
# files from one root to the next). /proc, /dev, /dev/shm and /tmp are
# mounted. Whatever happens, the mounts are undone and the root removed.
# The exit status is COMMAND's.
set -eu
artifacts=
if [ "${1:-}" = "--artifacts" ]; then
  [ $# -ge 2 ] && [ -d "$2" ] || { echo "ci-fresh-root: --artifacts needs an existing folder" >&2; exit 2; }
  artifacts=$(cd "$2" && pwd)
  shift 2
fi
[ $# -ge 1 ] || { echo "usage: ci-fresh-root.sh [--artifacts DIR] COMMAND [ARGS...]" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "ci-fresh-root: must run as root (it makes a chroot)" >&2; exit 2; }
project=$(cd "$(dirname "$0")/.." && pwd)
shared="$project/../shared"

if ! command -v mmdebstrap >/dev/null 2>&1; then
  echo "ci-fresh-root: installing mmdebstrap" >&2
  apt-get update -qq >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends mmdebstrap >/dev/null
fi

root=$(mktemp -d /var/tmp/reflect-fresh-root.XXXXXX)
# Undone innermost first. The root is removed only when nothing is mounted
# inside it any more (rm would otherwise reach into /dev or shared/), and
# never across a file-system boundary.
cleanup() {
  status=$?
  trap - EXIT INT TERM
  for m in /src/artifacts /src/shared /tmp /dev/shm /dev /proc; do
    if mountpoint -q "$root$m" 2>/dev/null; then umount "$root$m" 2>/dev/null || umount -l "$root$m"; fi
  done
  if grep -q " $root/" /proc/mounts; then
    echo "ci-fresh-root: $root still has mounts; left in place" >&2
  else
    rm -rf --one-file-system "$root"
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

start=$(date +%s)
mmdebstrap --quiet --variant=apt --include=ca-certificates bookworm "$root" >&2
echo "ci-fresh-root: a fresh Debian 12 root in $(( $(date +%s) - start )) s" >&2

mkdir -p "$root/src/project"
git -C "$project" archive --format=tar HEAD | tar -x -C "$root/src/project"
cp /etc/resolv.conf "$root/etc/resolv.conf"
mount -t proc proc "$root/proc"
mount --bind /dev "$root/dev"
mount -t tmpfs -o mode=1777 tmpfs "$root/dev/shm"
mount -t tmpfs -o mode=1777 tmpfs "$root/tmp"
if [ -d "$shared" ]; then
  mkdir -p "$root/src/shared"
  mount --bind "$shared" "$root/src/shared"
  mount -o remount,bind,ro "$root/src/shared"
fi
if [ -n "$artifacts" ]; then
  mkdir -p "$root/src/artifacts"
  mount --bind "$artifacts" "$root/src/artifacts"
fi

set +e
env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME=/root CI=true LANG=C.UTF-8 \
  chroot "$root" /bin/sh -c 'cd /src/project && exec "$@"' ci-fresh-root "$@" </dev/null
status=$?
set -e
exit "$status"
