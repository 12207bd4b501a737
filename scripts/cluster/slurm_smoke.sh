#!/usr/bin/env bash
# The cluster workflow on a real Slurm: starts the one-node cluster of local_slurm.sh, then
#  1. plays here a small `table1 --seeds 1,2` (2 learning games, 2 evaluation games at N = 0 and N = 2,
#     60 s halves) and a small policy map (`experiment policies`, random and u4, 2 games each, 60 s
#     halves);
#  2. submits the same two with `experiment submit ... --slurm` at once, waits for the jobs, and compares
#     each with its local run (compare_runs.py: rows sorted, wall times aside; the reports and seeds.md /
#     policies.md, the games' logs, decisions, weights and figures);
#  3. submits the seeds table1 once more, cancels one evaluation task of seed 1 (scancel) while it plays:
#     seed 1's report job and the combined seeds job must fail naming that game, and a second submit of
#     the same command must play only it (and the reports) and give the local run again;
#  4. submits a table1 whose learning job fails (player /bin/false): the report job must still run and
#     name every game.
# Stops the cluster at the end if it started it. Prints `identical` or the first difference; exits 0
# only when every comparison was identical.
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
rm -rf "${out:?}"/local "${out:?}"/slurm "${out:?}"/kill "${out:?}"/*.log
table1_options=(--seeds 1,2 --games-learn 2 --games-eval 2 --checkpoints 0,2 --half-time 60)
policies_options=(--policy u4=0,0,0,1,0 --games 2 --half-time 60)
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

# The keys a submission made (the n-th "# submitted" block of jobs.txt), e.g. "seed1-eval-2 array=1;..."
submitted_keys() {  # run n
  awk -v n="$2" '/^# submitted/ {k++} k == n && !/^#/ {print $2, $3}' "$1/slurm/jobs.txt" | paste -sd ';' -
}

failures=0
compare_runs() {  # local cluster label
  local verdict
  verdict=$("$compare" "$1" "$2") || failures=$((failures + 1))
  say "$3: $verdict"
}

# 1. The runs on this machine (the default --jobs: two games at a time on two cores).
t=$(now)
"$experiment" table1 --out "$out/local/table1" "${table1_options[@]}" > "$out/local-table1.log" 2>&1 \
  || { cat "$out/local-table1.log"; exit 1; }
table1_seconds=$(seconds_since "$t")
t=$(now)
"$experiment" policies --out "$out/local/policies" "${policies_options[@]}" > "$out/local-policies.log" 2>&1 \
  || { cat "$out/local-policies.log"; exit 1; }
policies_seconds=$(seconds_since "$t")
say "local: table1 --seeds 1,2 (12 games) $table1_seconds s, policies (4 games) $policies_seconds s"

# 2. The same on the cluster, both submitted at once, then waited for.
t=$(now)
"$experiment" submit table1 --out "$out/slurm/table1" "${table1_options[@]}" --slurm
"$experiment" submit policies --out "$out/slurm/policies" "${policies_options[@]}" --slurm
wait_for_jobs "$out/slurm/table1" "$out/slurm/policies"
say "Slurm: both workflows, first submit to last job: $(seconds_since "$t") s"
compare_runs "$out/local/table1" "$out/slurm/table1" "table1 --seeds 1,2, Slurm against local"
compare_runs "$out/local/policies" "$out/slurm/policies" "policies, Slurm against local"

# 3. A task killed while it plays, then the same submit again.
kill_run=$out/kill/table1
t=$(now)
"$experiment" submit table1 --out "$kill_run" "${table1_options[@]}" --slurm > /dev/null
array=$(awk '$2 == "seed1-eval-2" {print $1}' "$kill_run/slurm/jobs.txt" | tail -1)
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
task_log=$kill_run/slurm/logs/seed1-eval-2-${victim}.out
if grep -qs "^$game," "$kill_run/seed_1/eval/2/eval.csv" "$kill_run/seed_1/eval/2/tasks/game_$game/eval.csv"; then
  say "task $victim finished its game before the cancel reached it; the kill was not tested"
  failures=$((failures + 1))
fi
say "cancelled evaluation task $victim (seed 1, N = 2, game $game) while it ran; its log ends: $(tail -1 "$task_log")"
seed_report=$(ls "$kill_run"/slurm/logs/seed1-report-*.out | tail -1)
seeds_report=$(ls "$kill_run"/slurm/logs/seeds-report-*.out | tail -1)
if grep -q "N = 2: evaluation games $game " "$seed_report" && grep -q "seed 1, N = 2: evaluation games $game " "$seeds_report" \
   && [ ! -e "$kill_run/seed_1/table1.md" ] && [ -e "$kill_run/seed_2/table1.md" ] && [ ! -e "$kill_run/seeds.md" ]; then
  say "seed 1's report job and the seeds job named the missing game: $(grep 'seed 1, N = 2:' "$seeds_report" | sed 's/^ *//')"
else
  say "the report jobs did not name the killed game as they should (logs: $seed_report, $seeds_report)"
  failures=$((failures + 1))
fi
"$experiment" submit table1 --out "$kill_run" "${table1_options[@]}" --slurm > /dev/null
wait_for_jobs "$kill_run"
kill_seconds=$(seconds_since "$t")
say "second submit made: $(submitted_keys "$kill_run" 2)"
compare_runs "$out/local/table1" "$kill_run" "table1 --seeds 1,2 with a killed task, after the second submit, against local"
say "killed-task run, first submit to last job of the second: $kill_seconds s"

# 4. A learning job that fails (a player program that exits at once): the arrays after it are
# cancelled (--kill-on-invalid-dep=yes), and the report job still runs and names every game.
failing_run=$out/kill/failing_learning
"$experiment" submit table1 --out "$failing_run" --player /bin/false --games-learn 2 --games-eval 2 --checkpoints 0,2 \
  --half-time 60 --slurm > /dev/null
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
# A game is its seeded game only while no player misses a synch cycle (on a starved machine the
# server goes on without a late player's command): name the games where that happened.
missed=$(grep -l "missed a cycle" $(find "$out" -name server.log) 2> /dev/null | sed "s|^$out/||; s|/server.log$||" | paste -sd ' ' -)
[ -z "$missed" ] || say "games whose server logged a missed cycle (not repeatable): $missed"
exit 1
