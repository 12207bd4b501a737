#!/usr/bin/env bash
# Fault benchmark: full games of the team against itself (both teams learning) through
# bench/faults/udp_chaos, one game per fault setting, on the project's soccer_server. Real-time mode
# (server::synch_mode=false, 100 ms cycles, server::half_time=60: about 2 minutes a game) at 0, 5, 10
# and 20 % loss each way, then 5 % duplicates with 20 ms jitter (and 5 % reordering); synch mode at 0,
# 1 and 5 % loss (each lost (think) or (done) makes the server wait 1250 ms; 20 such cycles in a row end
# the game, as on rcssserver). Prints one line per game and writes OUT/faults.csv (one row per setting) and
# OUT/faults.md (the same as a table), keeping each game's folder in OUT/<setting>/.
#
# Usage: bench/faults/run_faults.sh [--build DIR] [--out DIR] [--half-time SECONDS] [--seed N]
#                                   [--only NAME[,NAME...]]
#   --out        result folder (default runs/faults)
#   --only       play only these settings (names as in the first column, e.g. rt-loss5,sync-loss0)
# Columns: players alive at the end (their counters still moving in the last 50 cycles, of 22), the share of
# player-cycles without a body command, goals, passes tried/completed (bench/team/game_stats), drop
# balls, players that left because the server went quiet, the learners' episodes, episodes with
# L <= 0, decisions counted twice, weights files torn (bench/faults/fault_stats), and the relay's counts.
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/build
out=$root/runs/faults
half_time=60
seed=1
only=
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --half-time) half_time=${2:?}; shift 2 ;;
    --seed) seed=${2:?}; shift 2 ;;
    --only) only=${2:?}; shift 2 ;;
    --help) sed -n 2,17p "$0"; exit 0 ;;
    *) echo "run_faults: unknown option $1" >&2; exit 2 ;;
  esac
done
case "$build" in /*) ;; *) build=$root/$build ;; esac
case "$out" in /*) ;; *) out=$PWD/$out ;; esac
for b in soccer_server player udp_chaos fault_stats game_stats; do
  [ -x "$build/bin/$b" ] || { echo "run_faults: $build/bin/$b is not built" >&2; exit 1; }
done
mkdir -p "$out"

# name  synch  relay options
settings=(
  "rt-loss0|false|--drop 0"
  "rt-loss5|false|--drop 0.05"
  "rt-loss10|false|--drop 0.10"
  "rt-loss20|false|--drop 0.20"
  "rt-dup5-jitter20|false|--duplicate 0.05 --jitter-ms 20 --reorder 0.05"
  "sync-loss0|true|--drop 0"
  "sync-loss1|true|--drop 0.01"
  "sync-loss5|true|--drop 0.05"
)

pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done
  wait 2>/dev/null
}
trap cleanup EXIT
trap 'exit 130' INT TERM

wait_for_line() {  # FILE SED-EXPRESSION -> prints the first match, waits up to 5 s
  local value=
  for _ in $(seq 1 100); do
    value=$(sed -n "$2" "$1" 2>/dev/null | head -n 1)
    [ -n "$value" ] && break
    sleep 0.05
  done
  echo "$value"
}

play_one() {  # NAME SYNCH RELAY-OPTIONS...
  local name=$1 synch=$2
  shift 2
  local dir=$out/$name started
  started=$(date +%s)
  rm -rf "$dir"
  mkdir -p "$dir"/{left,right}/{episodes,decisions,weights}
  "$build/bin/soccer_server" server::port=0 server::coach_port=0 server::olcoach_port=0 \
    server::synch_mode="$synch" server::auto_mode=true server::nr_extra_halfs=0 server::penalty_shoot_outs=false \
    server::half_time="$half_time" server::game_logging=true server::game_log_dir="$dir" \
    server::text_logging=false --seed "$seed" > "$dir/server.out" 2> "$dir/server.err" &
  local server_pid=$!
  pids=("$server_pid")
  local port
  port=$(wait_for_line "$dir/server.out" 's/.*players on [^:]*:\([0-9]*\),.*/\1/p')
  [ -n "$port" ] || { echo "run_faults: $name: the server did not start" >&2; return 1; }
  "$build/bin/udp_chaos" --server-port "$port" --seed "$seed" "$@" --stats "$dir/relay.tsv" > "$dir/relay.out" 2>&1 &
  local relay_pid=$!
  pids+=("$relay_pid")
  local relay_port
  relay_port=$(wait_for_line "$dir/relay.out" 's/.*listening on [^:]*:\([0-9]*\),.*/\1/p')
  [ -n "$relay_port" ] || { echo "run_faults: $name: the relay did not start" >&2; return 1; }
  local side team_seed=$seed
  for side in left right; do
    local team=Left
    [ "$side" = right ] && team=Right
    LOG_ROOT=$dir/$side PLAYER_BIN=$build/bin/player "$root/scripts/start_team.sh" -h 127.0.0.1 -p "$relay_port" \
      -t "$team" --seed "$team_seed" --weights "$dir/$side/weights" \
      --episode-log "$dir/$side/episodes/mf_{unum}.csv" --decision-log "$dir/$side/decisions/mf_{unum}.csv" \
      > "$dir/$side.out" 2>&1 &
    pids+=($!)
    team_seed=$((seed + 1))
    # The left team connects completely first, so that it takes the left side.
    for _ in $(seq 1 1500); do
      grep -qs "connected as" "$dir/$side"/team-*/player-11.log && break
      ls "$dir/$side"/team-*/player-11.exit > /dev/null 2>&1 && break
      sleep 0.02
    done
  done
  wait "$server_pid"
  local server_exit=$?
  # The players end at time_over, or 5 s after the server went quiet (a lost time_over).
  for p in "${pids[@]:2}"; do wait "$p" 2>/dev/null; done
  kill "$relay_pid" 2>/dev/null
  wait "$relay_pid" 2>/dev/null
  pids=()

  local rcg
  rcg=$(ls "$dir"/*.rcg 2>/dev/null | grep -v incomplete | head -n 1)
  [ -n "$rcg" ] || { echo "run_faults: $name: no game log (server exit $server_exit)" >&2; return 1; }
  local stats faults quiet crashed
  stats=$("$build/bin/game_stats" "$rcg" --players "$(ls -d "$dir"/left/team-*)" --players "$(ls -d "$dir"/right/team-*)" --tsv)
  faults=$(
    for side in left right; do
      "$build/bin/fault_stats" "$rcg" --weights "$dir/$side/weights" --episodes "$dir/$side/episodes" \
        --decisions "$dir/$side/decisions"
    done | awk -F'\t' '{ for (i = 1; i <= NF; ++i) s[i] += $i } END { for (i = 1; i <= 11; ++i) printf "%s%d", (i > 1 ? "\t" : ""), s[i] }'
  )
  quiet=$(cat "$dir"/{left,right}/team-*/player-*.log | grep -c "no message from the server")
  crashed=$(cat "$dir"/{left,right}/team-*/player-*.exit 2>/dev/null | grep -vc '^0$')
  # players_alive comes from the show records (both sides at once): from one call, not the sum.
  local alive nobody cycles drops episodes bad_l overlap twice w_ok w_torn
  IFS=$'\t' read -r _ _ nobody cycles drops episodes bad_l overlap twice w_ok w_torn <<< "$faults"
  IFS=$'\t' read -r alive _ <<< "$("$build/bin/fault_stats" "$rcg")"
  nobody=$((nobody / 2)) cycles=$((cycles / 2)) drops=$((drops / 2))
  local score_l score_r pass_l compl_l pass_r compl_r
  IFS=$'\t' read -r score_l score_r pass_l compl_l pass_r compl_r _ <<< "$stats"
  local relay
  relay=$(awk -F'\t' '$1 == "to_server" { ts = $3 "/" $4 "/" $8 } $1 == "to_client" { tc = $3 "/" $4 "/" $8 }
                      END { print ts "\t" tc }' "$dir/relay.tsv")
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%.1f\t%s-%s\t%s/%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' \
    "$name" "$(date -u +%F)" "$server_exit" "$alive" "$(awk -v a="$started" -v b="$(date +%s)" 'BEGIN { printf "%.1f", (b - a) / 60 }')" "$quiet/$crashed" \
    "$(awk -v n="$nobody" -v c="$cycles" 'BEGIN { print (c > 0 ? 100 * n / c : 0) }')" \
    "$score_l" "$score_r" "$((pass_l + pass_r))" "$((compl_l + compl_r))" "$drops" "$episodes" "$bad_l" "$overlap" \
    "$twice" "$w_ok" "$w_torn" "$relay" >> "$out/faults.csv"
  tail -n 1 "$out/faults.csv"
}

header="setting\tdate\tserver_exit\tplayers_alive\tminutes\tleft_quiet/exit_nonzero\tno_body_pct\tgoals\tpasses/completed\tdrop_balls\tepisodes\tbad_L\toverlapping\ttwice_counted\tweights_ok\tweights_torn\trelay_to_server_drop/dup/ooo\trelay_to_client_drop/dup/ooo"
printf "$header\n" > "$out/faults.csv"
echo "run_faults: results in $out/faults.csv"
n=0
for s in "${settings[@]}"; do
  IFS='|' read -r name synch relay <<< "$s"
  if [ -n "$only" ] && [[ ",$only," != *",$name,"* ]]; then continue; fi
  n=$((n + 1))
  echo "run_faults: game $n: $name (synch $synch, relay $relay), started $(date -u +%T)"
  # shellcheck disable=SC2086  # the relay options are words
  play_one "$name" "$synch" $relay || echo "run_faults: $name failed"
done
# The same rows as a markdown table.
awk -F'\t' 'NR == 1 { h = "|"; s = "|"; for (i = 1; i <= NF; ++i) { h = h " " $i " |"; s = s "---|" } print h; print s; next }
            { r = "|"; for (i = 1; i <= NF; ++i) r = r " " $i " |"; print r }' "$out/faults.csv" > "$out/faults.md"
cat "$out/faults.md"
