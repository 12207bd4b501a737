#!/usr/bin/env bash
# Starts one team: the goalkeeper first, then the ten field players, each one as soon as the previous
# has been given its uniform number (the server numbers players in connection order, so the numbers
# follow the start order; polled every 10 ms). Waits for all players; Ctrl-C (or TERM) stops them all.
# Each player writes its output to player-NN.log in a log folder whose name is printed at the start,
# and its exit code to player-NN.exit when it ends.
#
# Usage: scripts/start_team.sh -h HOST -p PORT -t TEAM [player options...]
#   player options are passed to every build/bin/player unchanged (e.g. --policy greedy --seed 5).
# Environment: PLAYER_BIN (default build/bin/player), LOG_ROOT (default runs/team-logs/,
# beside the experiments' runs/ folders, which git ignores), START_GAP (extra pause
# between players, default 0 s).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
usage="usage: scripts/start_team.sh -h HOST -p PORT -t TEAM [player options...]"

host=127.0.0.1
port=6000
team=PassGrad
while [ $# -gt 0 ]; do
  case "$1" in
    -h) host=${2:?$usage}; shift 2 ;;
    -p) port=${2:?$usage}; shift 2 ;;
    -t) team=${2:?$usage}; shift 2 ;;
    --help) echo "$usage"; exit 0 ;;
    *) break ;;
  esac
done

player_bin=${PLAYER_BIN:-$root/build/bin/player}
if [ ! -x "$player_bin" ]; then
  echo "start_team: no player program at $player_bin (build it first)" >&2
  exit 1
fi
gap=${START_GAP:-0}
log_dir=${LOG_ROOT:-$root/runs/team-logs}/team-$team-$(date +%Y%m%d-%H%M%S)-$$
mkdir -p "$log_dir" || { echo "start_team: cannot create $log_dir" >&2; exit 1; }
echo "start_team: team $team on $host:$port, player logs in $log_dir"

cd "$root"  # the players' conf paths are relative to the project root
pids=()
stop_all() {
  trap - INT TERM
  echo "start_team: stopping team $team" >&2
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null; done
  wait
  exit 130
}
trap stop_all INT TERM

# One player in the background; its exit code goes next to its log.
start_player() {
  local log=$1
  shift
  (
    "$player_bin" "$@" > "$log" 2>&1 &
    child=$!
    trap 'kill "$child" 2>/dev/null' INT TERM  # stop_all's signal goes on to the player
    wait "$child"
    code=$?
    while kill -0 "$child" 2>/dev/null; do wait "$child"; code=$?; done
    echo "$code" > "${log%.log}.exit"
    exit "$code"
  ) &
  pids+=($!)
}

for unum in $(seq 1 11); do
  goalie=()
  [ "$unum" -eq 1 ] && goalie=(--goalie)
  log="$log_dir/player-$(printf %02d "$unum").log"
  start_player "$log" --host "$host" --port "$port" --team "$team" "${goalie[@]}" "$@"
  # The next player starts once this one has its number (it prints "connected as"), or after 3 s;
  # checked every 10 ms (a player connects within a few tens of milliseconds).
  for _ in $(seq 300); do
    grep -q "connected as" "$log" 2>/dev/null && break
    kill -0 "${pids[-1]}" 2>/dev/null || break
    sleep 0.01
  done
  [ "$gap" != 0 ] && sleep "$gap"
done

# Players end by themselves at time_over or when the server has been silent for a few seconds.
status=0
for pid in "${pids[@]}"; do
  wait "$pid" || status=1
done
echo "start_team: team $team finished (logs in $log_dir)"
exit $status
