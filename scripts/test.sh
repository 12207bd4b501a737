#!/usr/bin/env bash
# The test command: set-up (packages, build), then the whole default suite with ctest.
# Usage: scripts/test.sh [ctest options...]   e.g. scripts/test.sh -R Sexp
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/setup.sh"
cd "$root/build"
ctest --output-on-failure -j "$(nproc 2>/dev/null || echo 2)" --timeout 300 "$@"
