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
# files from one root to the next). /proc, /sys, /dev, /dev/shm and /tmp are
# mounted. The exit status is COMMAND's.
#
# The mounts and COMMAND live in mount and PID namespaces of their own: the
# mounts never appear on the host, and when the command ends or this script
# is stopped (even killed), every process in there dies and every mount goes
# with it. Then the root is removed.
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
[ -d "$shared" ] || shared=

if ! command -v mmdebstrap >/dev/null 2>&1; then
  echo "ci-fresh-root: installing mmdebstrap" >&2
  apt-get update -qq >/dev/null
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends mmdebstrap >/dev/null
fi

root=$(mktemp -d /var/tmp/reflect-fresh-root.XXXXXX)
child=
# The root is removed only when nothing is mounted inside it: rm would
# otherwise reach into /dev or shared/.
cleanup() {
  status=$?
  set +e
  trap - EXIT INT TERM
  # unshare ignores TERM; killed, it kills its namespace (--kill-child).
  if [ -n "$child" ]; then kill -KILL "$child" 2>/dev/null; wait "$child" 2>/dev/null; fi
  if grep -q " $root/" /proc/mounts; then
    echo "ci-fresh-root: $root still has mounts; left in place" >&2
  else
    rm -rf "$root"
  fi
  exit "$status"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

start=$(date +%s)
mmdebstrap --quiet --variant=apt --include=ca-certificates bookworm "$root" >&2
echo "ci-fresh-root: a fresh Debian 12 root in $(( $(date +%s) - start )) s" >&2
mkdir -p "$root/src/project" "$root/src/shared" "$root/src/artifacts"
git -C "$project" archive --format=tar HEAD | tar -x -C "$root/src/project"
cp /etc/resolv.conf "$root/etc/resolv.conf"

# In the background, so that a signal reaches the traps at once. When
# unshare dies, it kills its namespace's first process, and with it all the
# others.
unshare --mount --propagation private --pid --fork --kill-child /bin/sh -eu -c '
  root=$1 shared=$2 artifacts=$3
  shift 3
  mount -t proc proc "$root/proc"
  # As on any machine: slurmd (tests/farm) reads its cgroup hierarchy.
  mount --rbind /sys "$root/sys"
  mount --bind /dev "$root/dev"
  mount -t tmpfs -o mode=1777 tmpfs "$root/dev/shm"
  mount -t tmpfs -o mode=1777 tmpfs "$root/tmp"
  if [ -n "$shared" ]; then
    mount --bind "$shared" "$root/src/shared"
    mount -o remount,bind,ro "$root/src/shared"
  fi
  [ -z "$artifacts" ] || mount --bind "$artifacts" "$root/src/artifacts"
  env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin HOME=/root CI=true LANG=C.UTF-8 \
    chroot "$root" /bin/sh -c "cd /src/project && exec \"\$@\"" ci-fresh-root "$@"
' ci-fresh-root "$root" "$shared" "$artifacts" "$@" </dev/null &
child=$!
status=0
wait "$child" || status=$?
child=
exit "$status"
