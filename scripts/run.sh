#!/usr/bin/env bash
# The main job: set-up and build (scripts/setup.sh), then the paper's experiments with the defaults:
# base team uva2003 (conf/profiles/), 50 learning games, 30 evaluation games for each N in 0, 5, 10,
# 30, 50, then Table 1, Fig. 2, Fig. 3. `--profile passgrad` plays them with our first base team.
# It can be stopped (Ctrl-C) and started again: it continues after the last finished game.
# Usage: scripts/run.sh [--quick] [--jobs J] [--out DIR] [more `experiment table1` options...]
#   --quick   a few-minute demo: 3 learning games, 2 evaluation games per N in 0,1,3, 60 s halves
#   --jobs J  games played at the same time (default 2 on two or more cores: the evaluations run
#             beside the learning games, which are always one after another; same results)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
quick=0
jobs=
out=""
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --jobs) [ $# -ge 2 ] || { echo "run.sh: --jobs needs a number" >&2; exit 2; }; jobs=$2; shift ;;
    --out) [ $# -ge 2 ] || { echo "run.sh: --out needs a folder" >&2; exit 2; }; out=$2; shift ;;
    -h|--help) sed -n '2,9p' "$0"; exit 0 ;;
    *) extra+=("$1") ;;
  esac
  shift
done

"$root/scripts/setup.sh"

if [ "$quick" -eq 1 ]; then
  out=${out:-runs/quick}
  args=(--games-learn 3 --games-eval 2 --checkpoints 0,1,3 --half-time 60)
else
  out=${out:-runs/default}
  args=()
fi
case "$out" in /*) ;; *) out="$root/$out" ;; esac

[ -n "$jobs" ] && args+=(--jobs "$jobs")
echo "run: experiment table1 --out $out ${args[*]} ${extra[*]}"
"$root/build/bin/experiment" table1 --out "$out" "${args[@]}" "${extra[@]}"

echo
echo "Outputs in $out:"
for f in table1.md table1.csv fig2.png fig3.png learning_behaviour.png learn.csv; do
  [ -e "$out/$f" ] && echo "  $out/$f"
done
echo "  $out/eval/<N>/eval.csv (one row per evaluation game), $out/checkpoints/<N>/ (weights after N games)"
echo "  $out/episodes/mf_<unum>.csv (episode logs), $out/games/ (game logs .rcg, decisions/ per game)"
[ -e "$out/table1.md" ] && { echo; cat "$out/table1.md"; }
exit 0
