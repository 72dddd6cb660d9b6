#!/usr/bin/env bash
# Proves the set-up on a clean Debian 12 root: makes one with mmdebstrap (minbase: nothing but
# Debian's essential packages and apt, from the Debian registry this machine's apt uses), copies a
# clean clone of the committed project into it, and there runs the README's set-up
# (scripts/setup.sh), configures, builds the main job's programs, runs a short demo
# (`prosodb demo --items 3`), then builds the Debian package, installs it with apt, runs the
# installed program from outside the source and build trees (`--version`, `rig show`, a short
# demo) and removes it. Any package that setup.sh forgets makes a step fail here, however much
# the host has installed by hand. Prints the time of each step and the number of packages.
#
# Usage: scripts/fresh-check.sh [--keep] [--workdir DIR]
#   --keep         keep the root (DIR/root) for a look afterwards; by default it is removed
#   --workdir DIR  where the root and logs go (default: a new folder under /tmp)
# Needs root (chroot, mount) and the network access apt has. Takes about half an hour on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
project=$PWD

keep=0
work=""
while [ $# -gt 0 ]; do
  case "$1" in
    --keep) keep=1 ;;
    --workdir) work=$2; shift ;;
    -h|--help) sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "fresh-check: error: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
if [ "$(id -u)" -ne 0 ]; then
  echo "fresh-check: error: needs root (it runs mmdebstrap, mount and chroot)" >&2
  exit 2
fi
if ! command -v mmdebstrap >/dev/null; then
  echo "fresh-check: installing mmdebstrap on this machine (a tool of the check, not of prosodb)"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends mmdebstrap >/dev/null
fi
sources=/etc/apt/sources.list.d/debian.sources
[ -f "$sources" ] || sources=/etc/apt/sources.list

work=${work:-$(mktemp -d /tmp/prosodb-fresh-check.XXXXXX)}
mkdir -p "$work"
root=$work/root
log=$work/log
mkdir -p "$log"
cleanup() {
  if [ "$keep" -eq 0 ] && [ -d "$root" ]; then rm -rf "$root"; fi
}
trap cleanup EXIT

start=$SECONDS
step() {  # name, command...: runs a step with its output in $log/<name>.log, says how long it took
  local name=$1; shift
  local t0=$SECONDS
  if ! "$@" >"$log/$name.log" 2>&1; then
    echo "fresh-check: step '$name' FAILED after $((SECONDS - t0)) s; its last lines ($log/$name.log):"
    tail -40 "$log/$name.log"
    exit 1
  fi
  echo "fresh-check: $name: $((SECONDS - t0)) s"
}
in_root() {  # command string: run as root inside the clean root, with /dev, /proc and /sys mounted
  unshare --mount --fork -- bash -c '
    set -e
    mount --rbind /dev "$1/dev" && mount --make-rslave "$1/dev"
    mount -t proc proc "$1/proc"
    mount -t sysfs sys "$1/sys"
    exec chroot "$1" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
      DEBIAN_FRONTEND=noninteractive bash -c "$2"' fresh-check "$root" "$1"
}

rm -rf "$root"
step bootstrap mmdebstrap --variant=minbase --mode=root bookworm "$root" "$sources"
base_packages=$(chroot "$root" dpkg-query -W -f='.\n' | wc -l)
cp /etc/resolv.conf "$root/etc/resolv.conf"

# A clean clone of what is committed: nothing untracked or built comes along.
step clone git clone --quiet --no-local "$project" "$root/work/prosodb"
git -C "$root/work/prosodb" log -1 --format='fresh-check: at %h %s'
step setup in_root 'cd /work/prosodb && ./scripts/setup.sh'
packages=$(chroot "$root" dpkg-query -W -f='.\n' | wc -l)
echo "fresh-check: setup.sh took the root from $base_packages to $packages packages"
step configure in_root 'cd /work/prosodb && cmake --preset release'
step build in_root 'cd /work/prosodb && cmake --build --preset release -j "$(nproc)" --target programs'
warnings=$(grep -c 'warning:' "$log/build.log" || true)
echo "fresh-check: the build printed $warnings warnings"
step demo in_root 'cd /work/prosodb && build/release/bin/prosodb demo /tmp/demo --items 3 --no-studio'
tail -6 "$log/demo.log"
step studio in_root 'QT_QPA_PLATFORM=offscreen /work/prosodb/build/release/bin/prosodb-studio /tmp/demo/demo.prosodb \
  --screenshot /tmp/studio.png && test -s /tmp/studio.png'

# The package, installed as a user would install it, and run from elsewhere.
step package in_root 'cd /work/prosodb/build/release && cpack -G DEB && ls prosodb_*_amd64.deb'
step install in_root 'apt-get install -y /work/prosodb/build/release/prosodb_*_amd64.deb'
step installed in_root 'cd /tmp && mv /work/prosodb /work/prosodb.hidden && trap "mv /work/prosodb.hidden /work/prosodb" EXIT &&
  prosodb --version && prosodb-studio --version && prosodb rig show >/dev/null &&
  prosodb demo /tmp/installed-demo --items 3 --no-studio'
step remove in_root 'apt-get remove -y prosodb && ! test -e /usr/bin/prosodb && ! test -e /usr/share/prosodb'

echo "fresh-check: passed in $((SECONDS - start)) s (logs in $log)"
