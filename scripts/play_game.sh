#!/usr/bin/env bash
# One game, two teams: a thin wrapper around `experiment play`; every option passes through.
# Usage: scripts/play_game.sh [experiment play options...]
#   scripts/play_game.sh --half-time 60 --out runs/demo          random-pass team against itself
#   scripts/play_game.sh --left-policy greedy --left-weights runs/default/checkpoints/50 --out runs/g50
#   scripts/play_game.sh --server /usr/local/bin/rcssserver ...  the same game on a real rcssserver
# It prints "LEFT a - b RIGHT" and keeps the game log (.rcg) in the --out folder (default runs/play).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bin="$root/build/bin/experiment"
if [ ! -x "$bin" ]; then
  echo "play_game.sh: $bin is not built yet; run scripts/setup.sh first" >&2
  exit 1
fi
exec "$bin" play "$@"
