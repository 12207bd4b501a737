#!/usr/bin/env bash
# Writes one self-contained HTML replay of a game log (page, script and the gzipped log inside; it
# opens from file:// with no server and no network) and prints its path.
# Usage: scripts/view.sh GAME.rcg[.gz] [--decisions DIR] [--out FILE.html] [--side UNUM=l|r]
#   --decisions DIR  a game's decisions/ folder (mf_<unum>.csv, options/, episodes/): the learners'
#                    pass decisions drawn on the field; the side each midfielder played is found from
#                    the game, --side 7=r says it when it cannot be
#   --out FILE       where to write (default: beside the log, GAME.html)
# Exit status 2 for bad input: a file that is no text .rcg v4-v6 (no page), or a damaged or cut log
# (the page is written with what could be read, and says where reading stopped).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
command -v node > /dev/null || { echo "view.sh: node is not installed (scripts/setup.sh installs it)" >&2; exit 1; }
exec node "$root/src/viewer/build_page.mjs" "$@"
