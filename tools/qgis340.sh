#!/usr/bin/env bash
# `make test-qgis340`: the whole test suite (`pytest tests`) on QGIS 3.40 LTR, in a Debian 13
# (trixie) root file system that this script builds with debootstrap and keeps between runs.
#
#   root file system  $GCP_QGIS340_ROOTFS (default /var/cache/gcp-detect/trixie-rootfs), rebuilt
#                     when its marker file says the recipe below changed; built beside it as
#                     ".new" and moved in place only when complete, under a lock
#   work tree         bind-mounted at /srv/gcp_detect inside; tests write only into build/qgis340/
#                     (HOME, QGIS profile, runtime dir, hypothesis) and build/pkgroot (the link)
#   venv              /opt/gcp-venv inside the root file system, with the system site packages
#                     (Debian's QGIS, GDAL, rasterio, pyproj, scipy, numpy 2), pip packages from
#                     requirements-qgis340.txt, numpy pinned to the system's
#
# /proc, /sys, /dev, /dev/pts, /dev/shm and the work tree are mounted for the chroot and always
# unmounted on exit (trap), test failures and interrupts included. The exit code is pytest's.
# Arguments are passed to pytest (the Makefile passes $(PYTEST_ARGS)); `--exec CMD ARGS...` runs
# CMD in the chroot instead, in the work tree with the tests' environment (e.g. --exec bash). Needs root.
set -euo pipefail
cd "$(dirname "$0")/.."
REPO=$(pwd -P)

SUITE=trixie
MIRROR=${GCP_DEBIAN_MIRROR:-http://deb.debian.org/debian}
ROOTFS=${GCP_QGIS340_ROOTFS:-/var/cache/gcp-detect/trixie-rootfs}
INSIDE=/srv/gcp_detect
VENV=/opt/gcp-venv
REQUIREMENTS=requirements-qgis340.txt
# Installed without recommends (smaller, faster); proj-bin is the one recommended package the suite
# relies on: a Debian pyproj inside a venv finds its data folder through the `proj` tool on PATH,
# and without it warns on import (as a normal install with recommends, and Debian 12's, has it).
APT_PACKAGES=(ca-certificates qgis python3-qgis qgis-providers python3-rasterio python3-pyproj python3-gdal
              python3-scipy python3-venv python3-pip proj-bin python3-pil)
# Everything the root file system is made from: a change here rebuilds it.
RECIPE="recipe=1 suite=$SUITE mirror=$MIRROR variant=minbase no-recommends packages=${APT_PACKAGES[*]}"
MARKER=.gcp-detect-rootfs
OUT=$REPO/build/qgis340  # the chroot's HOME, QGIS profile, runtime dir (ignored by git)

log() { echo "test-qgis340: $*"; }
die() { echo "test-qgis340: $*" >&2; exit 2; }

if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || die "needs root (debootstrap, mount, chroot); run as root or install sudo"
  exec sudo -E bash "$REPO/tools/qgis340.sh" "$@"
fi
export DEBIAN_FRONTEND=noninteractive
export PATH="/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin:$PATH"

# --- mounts: every one is recorded and undone on exit, innermost first -------------------------
MOUNTED=()
CHROOT=""    # the root file system in use: processes left in it are stopped on exit
BUILDING=""  # a root file system being built: whatever debootstrap mounted in it is undone on exit
CHILD=""     # the long command running now (see waited)

waited() {  # "$@" in the background and waited for, so that a signal stops the run at once
  "$@" 9>&- &  # fd 9 is the lock: a process this run leaves behind must not hold it
  CHILD=$!
  local rc=0
  wait "$CHILD" || rc=$?
  CHILD=""
  return "$rc"
}

mounts_under() {  # mount points at or below $1, deepest first (from this namespace's mount table)
  awk -v d="$1" '{ gsub(/\\040/, " ", $2); if ($2 == d || index($2, d "/") == 1) print $2 }' /proc/self/mounts |
    sort -r
}

stop_chroot_processes() {  # processes this script started in the chroot and that outlived it
  [ -n "$1" ] || return 0
  local root pids pid sig
  root=$(readlink -f "$1")
  for sig in TERM KILL; do
    pids=()
    for pid in /proc/[0-9]*; do
      [ "$(readlink "$pid/root" 2>/dev/null)" = "$root" ] && pids+=("${pid#/proc/}")
    done
    [ ${#pids[@]} -gt 0 ] || return 0
    log "stopping ${#pids[@]} leftover process(es) in $root (SIG$sig): ${pids[*]}"
    kill -s "$sig" "${pids[@]}" 2>/dev/null || true
    sleep 2
  done
}

unmount_all() {
  local i m
  for ((i = ${#MOUNTED[@]} - 1; i >= 0; i--)); do
    m=${MOUNTED[i]}
    umount "$m" 2>/dev/null || umount -l "$m" || echo "test-qgis340: could not unmount $m" >&2
  done
  MOUNTED=()
}

unmount_stale() {  # mounts left below $1 by an earlier run that was killed (SIGKILL, power loss)
  local m
  while read -r m; do
    [ -n "$m" ] || continue
    log "unmounting stale $m"
    umount "$m" 2>/dev/null || umount -l "$m"
  done < <(mounts_under "$1")
}

remove_tree() {  # rm -rf, but never through a mount point (a bind mount shares the device)
  [ -e "$1" ] || return 0
  unmount_stale "$1"
  [ -z "$(mounts_under "$1")" ] || die "refusing to remove $1: something is still mounted below it"
  rm -rf --one-file-system "$1"
}

# shellcheck disable=SC2317  # run by the EXIT trap
cleanup() {
  local rc=$?
  trap - INT TERM HUP
  if [ -n "$CHILD" ] && kill -0 "$CHILD" 2>/dev/null; then
    kill -TERM "$CHILD" 2>/dev/null || true
  fi
  stop_chroot_processes "$CHROOT"
  [ -z "$BUILDING" ] || stop_chroot_processes "$BUILDING"
  unmount_all
  [ -z "$BUILDING" ] || unmount_stale "$BUILDING" || true
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM HUP

mount_chroot() {  # the kernel file systems a chroot needs, and the work tree at $INSIDE
  local r=$1
  CHROOT=$r
  stop_chroot_processes "$r"  # left by an earlier run that was killed before its clean-up
  unmount_stale "$r"
  mount -t proc proc "$r/proc"
  MOUNTED+=("$r/proc")
  if mount -t sysfs sysfs "$r/sys" 2>/dev/null; then MOUNTED+=("$r/sys"); else log "sysfs not mounted (not needed)"; fi
  mount --bind /dev "$r/dev"
  MOUNTED+=("$r/dev")
  mkdir -p "$r/dev/pts" "$r/dev/shm"
  mount --bind /dev/pts "$r/dev/pts"
  MOUNTED+=("$r/dev/pts")
  mount -t tmpfs -o mode=1777,nosuid,nodev shm "$r/dev/shm"
  MOUNTED+=("$r/dev/shm")
  cp -L /etc/resolv.conf "$r/etc/resolv.conf" 2>/dev/null || true  # this machine's DNS, for apt and pip
  if [ -n "${PIP_CERT:-}" ] && [ -r "$PIP_CERT" ]; then  # the host's CA bundle for pip, when it names one
    cp -L "$PIP_CERT" "$r/etc/ssl/host-pip-ca.crt" 2>/dev/null || true
  fi
}

mount_repo() {
  local r=$1
  mkdir -p "$r$INSIDE"
  mount --bind "$REPO" "$r$INSIDE"
  MOUNTED+=("$r$INSIDE")
}

# Commands inside: a clean environment, never the caller's (no QGIS_*, PYTHONPATH, venv).
in_chroot() {
  local r=$1
  shift
  local pass=()
  local v
  for v in http_proxy https_proxy no_proxy HTTP_PROXY HTTPS_PROXY NO_PROXY PIP_INDEX_URL PIP_EXTRA_INDEX_URL \
           PIP_DEFAULT_TIMEOUT; do
    [ -n "${!v:-}" ] && pass+=("$v=${!v}")
  done
  [ -r "$r/etc/ssl/host-pip-ca.crt" ] && pass+=("PIP_CERT=/etc/ssl/host-pip-ca.crt")
  chroot "$r" /usr/bin/env -i PATH=/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
    HOME=/root DEBIAN_FRONTEND=noninteractive PIP_DISABLE_PIP_VERSION_CHECK=1 "${pass[@]}" "$@" 9>&-
}

# --- the root file system --------------------------------------------------------------------
ensure_debootstrap() {
  dpkg-query -W -f='${Status}' debootstrap 2>/dev/null | grep -q "install ok installed" && return 0
  log "installing debootstrap"
  apt-get update -q
  apt-get install -y -q debootstrap
}

build_rootfs() {
  local new=$ROOTFS.new t0=$SECONDS
  ensure_debootstrap
  remove_tree "$new"
  mkdir -p "$(dirname "$ROOTFS")"
  log "building the Debian $SUITE root file system in $new (debootstrap, $MIRROR)"
  BUILDING=$new
  waited debootstrap --variant=minbase --components=main "$SUITE" "$new" "$MIRROR" > "$new.debootstrap.log" 2>&1 ||
    { tail -n 30 "$new.debootstrap.log" >&2; die "debootstrap failed (log: $new.debootstrap.log)"; }
  rm -f "$new.debootstrap.log"
  log "base system ready after $((SECONDS - t0)) s; installing ${APT_PACKAGES[*]}"
  printf '#!/bin/sh\nexit 101\n' > "$new/usr/sbin/policy-rc.d"  # no service starts in the chroot
  chmod 755 "$new/usr/sbin/policy-rc.d"
  printf 'APT::Install-Recommends "false";\nAPT::Install-Suggests "false";\nAcquire::Retries "3";\n' \
    > "$new/etc/apt/apt.conf.d/90gcp-detect"
  mount_chroot "$new"
  waited in_chroot "$new" apt-get update -q
  waited in_chroot "$new" apt-get install -y -q "${APT_PACKAGES[@]}" > "$new/var/log/gcp-detect-apt.log" 2>&1 ||
    { tail -n 30 "$new/var/log/gcp-detect-apt.log" >&2; die "apt-get install in the chroot failed"; }
  in_chroot "$new" apt-get clean
  unmount_all
  CHROOT=""
  unmount_stale "$new"
  echo "$RECIPE" > "$new/$MARKER"
  remove_tree "$ROOTFS"
  mv "$new" "$ROOTFS"
  BUILDING=""
  log "root file system ready after $((SECONDS - t0)) s"
}

START=$SECONDS
mkdir -p "$(dirname "$ROOTFS")"
exec 9> "$ROOTFS.lock"
flock -w 3600 9 || die "another test-qgis340 holds $ROOTFS.lock"

if [ "$(cat "$ROOTFS/$MARKER" 2>/dev/null)" != "$RECIPE" ]; then
  [ -e "$ROOTFS" ] && log "$ROOTFS is missing or out of date: rebuilding"
  build_rootfs
else
  log "reusing $ROOTFS"
fi

mount_chroot "$ROOTFS"
mount_repo "$ROOTFS"

# --- the venv: rebuilt when requirements-qgis340.txt or the system numpy changes ---------------
NUMPY=$(in_chroot "$ROOTFS" /usr/bin/python3 -c 'import numpy; print(numpy.__version__)')
VENV_STAMP="numpy==$NUMPY $(sha256sum "$REQUIREMENTS" | cut -d' ' -f1)"
if [ "$(cat "$ROOTFS$VENV/.gcp-detect-venv" 2>/dev/null)" != "$VENV_STAMP" ]; then
  log "creating $VENV in the chroot (system site packages, numpy $NUMPY kept)"
  remove_tree "$ROOTFS$VENV"
  in_chroot "$ROOTFS" /usr/bin/python3 -m venv --system-site-packages "$VENV"
  echo "numpy==$NUMPY" > "$ROOTFS$VENV/constraints.txt"
  waited in_chroot "$ROOTFS" "$VENV/bin/python" -m pip install -q -c "$VENV/constraints.txt" -r "$INSIDE/$REQUIREMENTS"
  echo "$VENV_STAMP" > "$ROOTFS$VENV/.gcp-detect-venv"
fi

# --- the suite, with the environment of the host's `make test` (own HOME and QGIS profile) ----
mkdir -p "$OUT/home" "$OUT/runtime" "$OUT/hypothesis"
chmod 700 "$OUT/runtime"
TEST_ENV=(QT_QPA_PLATFORM=offscreen HOME="$INSIDE/build/qgis340/home" XDG_RUNTIME_DIR="$INSIDE/build/qgis340/runtime"
          QGIS_CUSTOM_CONFIG_PATH="$INSIDE/build/qgis340/home/qgis-profile" PYTHONDONTWRITEBYTECODE=1
          HYPOTHESIS_STORAGE_DIRECTORY="$INSIDE/build/qgis340/hypothesis" PATH="$VENV/bin:/usr/sbin:/usr/bin:/sbin:/bin")

VERSIONS=$(in_chroot "$ROOTFS" /usr/bin/env "${TEST_ENV[@]}" "$VENV/bin/python" - <<'PY'
import platform
import cv2, numpy, pyproj, rasterio
from osgeo import gdal
from qgis.core import Qgis
from importlib.metadata import version
print(f"QGIS {Qgis.QGIS_VERSION}, GDAL {gdal.__version__} (rasterio's {rasterio.__gdal_version__}), "
      f"PROJ {pyproj.proj_version_str}, numpy {numpy.__version__}, Python {platform.python_version()}, "
      f"rasterio {rasterio.__version__}, pyproj {pyproj.__version__}, OpenCV {cv2.__version__}, "
      f"pytest {version('pytest')}, pytest-qgis {version('pytest-qgis')}")
PY
)
log "Debian $SUITE: $VERSIONS"
if [ "${1:-}" = "--exec" ]; then
  shift
  [ $# -gt 0 ] || die "--exec needs a command"
  set +e
  in_chroot "$ROOTFS" /usr/bin/env -C "$INSIDE" "${TEST_ENV[@]}" "$@"
  rc=$?
  exit "$rc"
fi
log "running pytest tests $* (set-up took $((SECONDS - START)) s)"

rc=0
waited in_chroot "$ROOTFS" /usr/bin/env -C "$INSIDE" "${TEST_ENV[@]}" "$VENV/bin/pytest" tests -q "$@" || rc=$?
log "pytest exit code $rc on $VERSIONS; $((SECONDS - START)) s in all"
exit "$rc"
