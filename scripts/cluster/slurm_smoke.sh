#!/usr/bin/env bash
# The cluster workflow on a real Slurm: starts the one-node cluster of local_slurm.sh, submits a small
# table1 for two seeds (2 learning games, 2 evaluation games at N = 0 and N = 2, 60 s halves), waits
# for the jobs, and compares each seed's run with the same table1 played here by `experiment table1`
# (compare_runs.py: rows sorted, wall times aside; the games' logs, decisions, weights and the report).
# Then once more for seed 1 with one evaluation task killed (scancel) while it plays: the report job
# must fail naming that game, and a second submit of the same command must play only it and give the
# same run again. And a workflow whose learning job fails: the report job must still run and name
# every game. Stops the cluster at the end if it started it. Prints `identical` or the first
# difference; exits 0 only when every comparison was identical.
#
# table1 on this branch takes one seed (--seed), so the seeds are one table1 run each
# (OUT/slurm/seed_S), each its own workflow; `table1 --seeds` (issue 23) will make them one.
#
# Usage: scripts/cluster/slurm_smoke.sh [--out DIR]   (default runs/slurm_smoke, emptied first)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$root/runs/slurm_smoke
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift ;;
    *) echo "usage: scripts/cluster/slurm_smoke.sh [--out DIR]" >&2; exit 2 ;;
  esac
  shift
done
experiment=$root/build/bin/experiment
[ -x "$experiment" ] || { echo "slurm_smoke: build first (scripts/setup.sh)" >&2; exit 1; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
rm -rf "${out:?}"/local "${out:?}"/slurm "${out:?}"/kill
seeds=(1 2)
table1_options=(--games-learn 2 --games-eval 2 --checkpoints 0,2 --half-time 60)
cluster=$root/scripts/cluster/local_slurm.sh
compare=$root/scripts/cluster/compare_runs.py

say() { echo "slurm_smoke: $*"; }
now() { date +%s.%N; }
seconds_since() { awk -v a="$1" -v b="$(now)" 'BEGIN { printf "%.1f", b - a }'; }

# The cluster: ours to stop only if it was not running before.
started_cluster=0
if ! "$cluster" status > /dev/null 2>&1; then
  "$cluster" start
  started_cluster=1
fi
stop_cluster() { [ "$started_cluster" -eq 0 ] || "$cluster" stop; }
trap stop_cluster EXIT
eval "$("$cluster" env)"

job_ids() { grep -v '^#' "$1/slurm/jobs.txt" | awk '{print $1}'; }

# Waits until squeue shows none of the jobs any submit of these runs made.
wait_for_jobs() {
  local ids deadline=$(( $(date +%s) + 1800 ))
  ids=$(for run in "$@"; do job_ids "$run"; done | sort -u)
  while squeue --noheader --format=%F | sort -u | grep -qxF -f <(echo "$ids"); do
    [ "$(date +%s)" -lt "$deadline" ] || { say "jobs still queued after 30 minutes"; squeue; exit 1; }
    sleep 1
  done
}

submit() {  # run seed
  "$experiment" submit table1 --out "$1" --seed "$2" "${table1_options[@]}" --slurm
}

failures=0
compare_runs() {  # local cluster label
  local verdict
  verdict=$("$compare" "$1" "$2") || failures=$((failures + 1))
  say "$3: $verdict"
}

# 1. The runs on this machine (table1's default --jobs: two games at a time on two cores).
t=$(now)
for s in "${seeds[@]}"; do
  "$experiment" table1 --out "$out/local/seed_$s" --seed "$s" "${table1_options[@]}" > "$out/local-seed_$s.log" 2>&1 \
    || { cat "$out/local-seed_$s.log"; exit 1; }
done
local_seconds=$(seconds_since "$t")
say "local table1s (seeds ${seeds[*]}): $local_seconds s"

# 2. The same on the cluster: every seed's workflow submitted at once, then waited for.
t=$(now)
for s in "${seeds[@]}"; do submit "$out/slurm/seed_$s" "$s"; done
wait_for_jobs "${seeds[@]/#/$out/slurm/seed_}"
slurm_seconds=$(seconds_since "$t")
say "Slurm workflows (seeds ${seeds[*]}), submit to last job: $slurm_seconds s"
for s in "${seeds[@]}"; do
  compare_runs "$out/local/seed_$s" "$out/slurm/seed_$s" "seed $s, Slurm against local"
done

# 3. A task killed while it plays, then the same submit again.
kill_run=$out/kill/seed_1
t=$(now)
submit "$kill_run" 1
array=$(awk '$2 == "eval-2" {print $1}' "$kill_run/slurm/jobs.txt" | tail -1)
victim=""
for _ in $(seq 1 3000); do
  victim=$(squeue --noheader --jobs "$array" --states=RUNNING --format=%i 2> /dev/null | head -1 || true)
  [ -n "$victim" ] && break
  squeue --noheader --format=%F | grep -qxF "$array" || break  # the array ended before we saw a task run
  sleep 0.05
done
[ -n "$victim" ] || { say "no task of array $array was seen running; cannot test the kill"; exit 1; }
scancel "$victim"
game=${victim#*_}
wait_for_jobs "$kill_run"
task_log=$kill_run/slurm/logs/eval-2-${victim}.out
if grep -qs "^$game," "$kill_run/eval/2/eval.csv" "$kill_run/eval/2/tasks/game_$game/eval.csv"; then
  say "task $victim finished its game before the cancel reached it; the kill was not tested"
  failures=$((failures + 1))
fi
say "cancelled evaluation task $victim (N = 2, game $game) while it ran; its log ends: $(tail -1 "$task_log")"
report_log=$(ls "$kill_run"/slurm/logs/report-*.out | tail -1)
if grep -q "N = 2: evaluation games $game " "$report_log" && [ ! -e "$kill_run/table1.md" ]; then
  say "the report job named the missing game: $(grep 'N = 2:' "$report_log" | sed 's/^ *//')"
else
  say "the report job did not name the killed game (its log: $report_log)"
  failures=$((failures + 1))
fi
submit "$kill_run" 1
wait_for_jobs "$kill_run"
kill_seconds=$(seconds_since "$t")
resubmitted=$(awk '/^# submitted/ {n++} n == 2 && !/^#/ {print $2, $3}' "$kill_run/slurm/jobs.txt" | paste -sd ';' -)
say "second submit made: $resubmitted"
compare_runs "$out/local/seed_1" "$kill_run" "seed 1 with a killed task, after the second submit, against local"
say "killed-task run, first submit to last job of the second: $kill_seconds s"

# 4. A learning job that fails (a player program that exits at once): the arrays after it are
# cancelled (--kill-on-invalid-dep=yes), and the report job still runs and names every game.
failing_run=$out/kill/failing_learning
"$experiment" submit table1 --out "$failing_run" --player /bin/false "${table1_options[@]}" --slurm > /dev/null
wait_for_jobs "$failing_run"
report_log=$(ls "$failing_run"/slurm/logs/report-*.out | tail -1)
if grep -q "learning games 1-2 " "$report_log" && grep -q "N = 2: evaluation games 1-2 " "$report_log" \
   && ! ls "$failing_run"/slurm/logs/eval-2-* > /dev/null 2>&1; then
  say "a failed learning job: the N = 2 array was cancelled unrun, the report job named every game"
else
  say "a failed learning job was not reported as it should be (its report: $report_log)"
  failures=$((failures + 1))
fi

if [ "$failures" -eq 0 ]; then
  echo "identical"
  exit 0
fi
say "$failures comparison(s) differed"
exit 1
