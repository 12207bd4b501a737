#!/usr/bin/env bash
# One evaluation game of a Table 1 run, played exactly as `experiment evaluate` plays game K of
# checkpoint N (same seed, same sides, same team names), for spreading the games over machines.
# Usage: src/experiment/cluster/eval_game.sh RUN N K [more experiment play options, e.g. --server PATH]
#        (RUN: the run folder, e.g. runs/default)
# Environment: SEED (base seed, default 1, as `experiment table1 --seed`), HALF_TIME (seconds, optional),
#              EXPERIMENT (the program, default build/bin/experiment of this checkout).
# Writes RUN/eval/N/cluster/game_K/ (game log, result.csv); does nothing if that game already has a result.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: eval_game.sh RUN N K [experiment play options...]" >&2; exit 2; }
run=$1 n=$2 k=$3
shift 3
root=$(cd "$(dirname "$0")/../../.." && pwd)
experiment=${EXPERIMENT:-$root/build/bin/experiment}
out="$run/eval/$n/cluster/game_$k"
[ -s "$out/result.csv" ] && { echo "game $k of N=$n already played"; exit 0; }
seed=$(( ${SEED:-1} + 100000 + k ))     # evaluationSeed(): base + 100000 + k
if [ $((k % 2)) -eq 1 ]; then me=left them=right; else me=right them=left; fi
args=(--"$me" PGEval --"$them" PGRandom --"$them"-policy random --subject "$me" --game "$k" --seed "$seed")
if [ "$n" -eq 0 ]; then
  args+=(--"$me"-policy random)
else
  # A private copy of the checkpoint, as `experiment evaluate` makes one.
  mkdir -p "$out"
  rm -rf "$out/weights" && cp -r "$run/checkpoints/$n" "$out/weights"
  args+=(--"$me"-policy greedy --"$me"-weights "$out/weights")
fi
[ -n "${HALF_TIME:-}" ] && args+=(--half-time "$HALF_TIME")
rm -f "$out"/*.rcg "$out"/*.rcl
exec "$experiment" play "${args[@]}" --out "$out" "$@"
