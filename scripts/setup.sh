#!/usr/bin/env bash
# Installs what the project needs (Debian packages, and the viewer tests' node packages from
# package-lock.json; only what is missing), then configures and builds into build/. Safe to run
# again: nothing is installed twice and the build is incremental.
# Usage: scripts/setup.sh [--no-build] [--build-dir DIR] [extra cmake -D options...]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build_dir="$root/build"
do_build=1
cmake_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --no-build) do_build=0 ;;
    --build-dir) build_dir=$2; shift ;;
    -D*) cmake_args+=("$1") ;;
    *) echo "setup.sh: unknown option '$1'" >&2; echo "usage: scripts/setup.sh [--no-build] [--build-dir DIR] [-DVAR=VALUE...]" >&2; exit 2 ;;
  esac
  shift
done

# zlib and ISA-L (igzip, the fast level 1): the server writes gzipped game logs; chromium and a
# font: the replay viewer's tests in a real browser (src/viewer)
packages=(g++ cmake make libeigen3-dev libboost-dev libboost-program-options-dev libgtest-dev gnuplot-nox
          zlib1g-dev libisal-dev chromium fonts-dejavu-core)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# node 18 or later and npm (view.sh and the viewer tests); Debian's, unless a node is there already
command -v node > /dev/null && command -v npm > /dev/null || missing+=(nodejs npm)
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup: these Debian packages are missing and installing them needs root: ${missing[*]}" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# puppeteer-core (pinned in package-lock.json) drives Debian's chromium; it downloads no browser.
if [ ! -f "$root/node_modules/.package-lock.json" ] || [ "$root/package-lock.json" -nt "$root/node_modules/.package-lock.json" ]; then
  echo "setup: installing the node packages of package-lock.json"
  (cd "$root" && npm ci --no-audit --no-fund --loglevel=error)
fi

[ "$do_build" -eq 1 ] || exit 0
jobs=$(nproc 2>/dev/null || echo 2)
mkdir -p "$build_dir"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release "${cmake_args[@]}" > "$build_dir/configure.log" 2>&1 \
  || { cat "$build_dir/configure.log" >&2; exit 1; }
cmake --build "$build_dir" -j "$jobs"
