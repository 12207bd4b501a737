#!/usr/bin/env bash
# A killed experiment, many times: runs `experiment table1` with the quick settings of
# `scripts/run.sh --quick`, a little longer (4 learning games, 3 evaluation games per N in 0,2,4,
# 60 s halves) once without interruption, then again in another folder, killing it with SIGKILL at
# KILLS random moments (seeded) and starting it again each time, until it finishes. Then compares the
# two runs byte for byte: table1.csv, the weights, the checkpoints, the episode logs, the decision
# logs, and the result CSVs without their wall-clock column (rows sorted). Seeded games on our server
# repeat exactly, so any difference is a resume bug. Prints the kill moments, what each restart said,
# and the verdict (exit 0 = same).
#
# Usage: bench/faults/kill_experiment.sh [--build DIR] [--out DIR] [--kills N] [--seed N] [--jobs J]
#                                        [experiment table1 options instead of the quick ones...]
#   --jobs   games at a time in both runs (default: table1's, 2 on two cores: the evaluations run
#            beside the learning games, so kills also land while both series are playing)
#   --out    work folder (default runs/kill-experiment): OUT/uninterrupted, OUT/killed, OUT/kills.csv
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/build
out=$root/runs/kill-experiment
kills=20
seed=1
jobs=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --kills) kills=${2:?}; shift 2 ;;
    --seed) seed=${2:?}; shift 2 ;;
    --jobs) jobs=(--jobs "${2:?}"); shift 2 ;;
    --help) sed -n 2,15p "$0"; exit 0 ;;
    *) break ;;
  esac
done
case "$build" in /*) ;; *) build=$root/$build ;; esac
case "$out" in /*) ;; *) out=$PWD/$out ;; esac
table_args=("$@")
[ ${#table_args[@]} -eq 0 ] && table_args=(--games-learn 4 --games-eval 3 --checkpoints 0,2,4 --half-time 60)
experiment=$build/bin/experiment
[ -x "$experiment" ] || { echo "kill_experiment: $experiment is not built" >&2; exit 1; }

rm -rf "$out"
mkdir -p "$out"
child=
trap '[ -n "$child" ] && kill -KILL "$child" 2>/dev/null; exit 130' INT TERM

run_table() {  # DIR: one attempt in the background; sets $child
  "$experiment" table1 --out "$1" --seed "$seed" "${jobs[@]}" "${table_args[@]}" >> "$1.log" 2>&1 &
  child=$!
}

echo "kill_experiment: uninterrupted run (experiment table1 ${table_args[*]}, seed $seed)"
start=$(date +%s.%N)
run_table "$out/uninterrupted"
wait "$child"
status=$?
child=
full=$(awk -v s="$start" -v e="$(date +%s.%N)" 'BEGIN { printf "%.1f", e - s }')
echo "kill_experiment: uninterrupted run took $full s (exit $status)"
[ "$status" -eq 0 ] || { echo "kill_experiment: the uninterrupted run failed, see $out/uninterrupted.log" >&2; exit 1; }

# Kill moments: uniform in [0.5, 1.5 g] s after each start (seeded), g = the uninterrupted run's time
# per game. A restart plays its cut game again, so an attempt gets on by less than one game on average:
# all KILLS kills land before the run ends, spread over start-up, learning, checkpoints, evaluations
# and the report.
# g is a game's own length (its wall_seconds, the mean over the run), not the run's time per game:
# with two games at a time the run ends a game every g/2 s, but each one still takes g.
games=$(cat "$out/uninterrupted/learn.csv" "$out"/uninterrupted/eval/*/eval.csv | grep -vc '^game,')
per_game=$(cat "$out/uninterrupted/learn.csv" "$out"/uninterrupted/eval/*/eval.csv |
  awk -F, '/^game,/ { for (i = 1; i <= NF; ++i) if ($i == "wall_seconds") col = i; next }
           { sum += $col; n += 1 } END { printf "%.1f", (n > 0 ? sum / n : 1) }')
echo "kill_experiment: $games games, $per_game s per game; kill moments uniform in [0.5, 1.5 x $per_game] s"
echo "attempt,seconds_after_start,outcome" > "$out/kills.csv"
awk_rng() { awk -v seed="$seed" -v n="$kills" -v g="$per_game" 'BEGIN { srand(seed); for (i = 0; i < n; ++i) printf "%.2f\n", 0.5 + rand() * (1.5 * g - 0.5) }'; }
attempt=0
finished=0
for moment in $(awk_rng); do
  attempt=$((attempt + 1))
  run_table "$out/killed"
  sleep "$moment"
  if kill -0 "$child" 2>/dev/null; then
    kill -KILL "$child"
    wait "$child" 2>/dev/null
    outcome=killed
  else
    wait "$child"
    outcome="finished before the kill (exit $?)"
    finished=1
  fi
  child=
  # The players and the server die with experiment (PR_SET_PDEATHSIG); give them a moment.
  sleep 0.5
  echo "$attempt,$moment,$outcome" >> "$out/kills.csv"
  echo "kill_experiment: attempt $attempt: $outcome after $moment s"
  [ "$finished" -eq 1 ] && break
done
if [ "$finished" -eq 0 ]; then
  attempt=$((attempt + 1))
  run_table "$out/killed"
  wait "$child"
  status=$?
  child=
  echo "$attempt,,finished (exit $status)" >> "$out/kills.csv"
  echo "kill_experiment: last attempt finished (exit $status)"
  [ "$status" -eq 0 ] || { echo "kill_experiment: the resumed run failed, see $out/killed.log" >&2; exit 1; }
fi

# Compare. The result CSVs carry the wall time of each game: compared without that column.
same=1
compare() {  # RELATIVE-PATH [csv-without-wall]
  local a=$out/uninterrupted/$1 b=$out/killed/$1
  if [ "${2:-}" = csv ]; then
    local col
    col=$(head -n 1 "$a" | tr ',' '\n' | grep -n '^wall_seconds$' | cut -d: -f1)
    if [ -n "$col" ]; then
      # Sorted: games played two at a time append their rows in the order they end.
      cmp -s <(cut -d, -f"$col" --complement "$a" | sort) <(cut -d, -f"$col" --complement "$b" | sort) && return 0
    else
      cmp -s "$a" "$b" && return 0
    fi
  else
    cmp -s "$a" "$b" && return 0
  fi
  echo "kill_experiment: DIFFERENT: $1"
  same=0
}
compare table1.csv
compare learn.csv csv
(cd "$out/uninterrupted" && find weights checkpoints episodes -type f | sort) > "$out/files-uninterrupted.txt"
(cd "$out/killed" && find weights checkpoints episodes -type f | sort) > "$out/files-killed.txt"
cmp -s "$out/files-uninterrupted.txt" "$out/files-killed.txt" || { echo "kill_experiment: DIFFERENT file lists"; same=0; }
while read -r f; do compare "$f"; done < "$out/files-uninterrupted.txt"
for f in $(cd "$out/uninterrupted" && find eval -name eval.csv | sort); do compare "$f" csv; done
for f in $(cd "$out/uninterrupted" && find games -path '*decisions*' -name '*.csv' | sort); do compare "$f"; done
n=$(wc -l < "$out/files-uninterrupted.txt")
if [ "$same" -eq 1 ]; then
  echo "kill_experiment: SAME: table1.csv, learn.csv and eval.csv (without wall_seconds), $n weights/checkpoint/episode files and the decision logs are byte-identical after $attempt attempts"
  exit 0
fi
echo "kill_experiment: the killed run differs from the uninterrupted one (after $attempt attempts)"
exit 1
