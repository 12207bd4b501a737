#!/usr/bin/env bash
# Team benchmark: one full game of the team against itself on the project's soccer_server in synch
# mode (auto_mode, no extra time, no penalties), 2 x scripts/start_team.sh = 22 build/bin/player.
# Prints the wall time (all of it, and from the kick-off on), the cycles per second of the game part,
# the cycles missed by slow players and the score.
#
# Usage: bench/team/run_team_game.sh [--build DIR] [--half-time SECONDS] [--seed N] [--keep]
#                                    [--record-player N FILE] [player options...]
#                                    (player options e.g. --policy random; default: learn)
#   --build      build folder holding bin/soccer_server and bin/player (default: build)
#   --half-time  server::half_time in seconds (default 300 = 3000 cycles, a full 6000-cycle game)
#   --keep       keep the temporary folder (server output, .rcg, player logs, weights)
#   --record-player N FILE  relay left player N through bench/team/player_replay.py record, which
#                writes what the server sent it (and what it sent) to FILE, for player_replay.py replay
# The midfielders' weights go into the temporary folder, never into the project's weights/.
# Then the figures of bench/team/game_stats (score, passes, shots, set plays, player errors) when
# $build/bin/game_stats is built; STATS_TSV=FILE also appends them as one tab-separated line.
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/build
half_time=300
seed=1
keep=0
record_unum=
record_file=
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=${2:?--build needs a folder}; shift 2 ;;
    --half-time) half_time=${2:?--half-time needs seconds}; shift 2 ;;
    --seed) seed=${2:?--seed needs a number}; shift 2 ;;
    --keep) keep=1; shift ;;
    --record-player) record_unum=${2:?--record-player needs N FILE}; record_file=${3:?--record-player needs N FILE}; shift 3 ;;
    --help) sed -n 2,15p "$0"; exit 0 ;;
    *) break ;;
  esac
done
case "$build" in /*) ;; *) build=$root/$build ;; esac
for b in soccer_server player; do
  [ -x "$build/bin/$b" ] || { echo "run_team_game: $build/bin/$b is not built" >&2; exit 1; }
done

work=$(mktemp -d /tmp/passgrad-team-bench-XXXXXX)
server_pid=
cleanup() {
  [ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null
  [ -n "${left_pid:-}" ] && kill "$left_pid" 2>/dev/null
  [ -n "${right_pid:-}" ] && kill "$right_pid" 2>/dev/null
  wait 2>/dev/null
  if [ "$keep" -eq 1 ]; then echo "run_team_game: kept $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
trap 'exit 130' INT TERM

start=$(date +%s.%N)
"$build/bin/soccer_server" server::port=0 server::coach_port=0 server::olcoach_port=0 \
  server::synch_mode=true server::auto_mode=true server::nr_extra_halfs=0 server::penalty_shoot_outs=false \
  server::half_time="$half_time" server::game_logging=true server::game_log_dir="$work" \
  server::text_logging=false --seed "$seed" > "$work/server.out" 2> "$work/server.err" &
server_pid=$!

# The server picks free ports and names them: "soccer_server: players on 127.0.0.1:PORT, ...".
port=
for _ in $(seq 1 100); do
  port=$(sed -n 's/.*players on [^:]*:\([0-9]*\),.*/\1/p' "$work/server.out" | head -n 1)
  [ -n "$port" ] && break
  sleep 0.05
done
[ -n "$port" ] || { echo "run_team_game: the server did not start:" >&2; cat "$work/server.err" >&2; exit 1; }

export PLAYER_BIN=$build/bin/player LOG_ROOT=$work/logs
if [ -n "$record_unum" ]; then
  # The left team's players start in number order; the wrapper counts them and relays number N.
  case "$record_file" in /*) ;; *) record_file=$PWD/$record_file ;; esac
  cat > "$work/record_player.sh" <<EOF
#!/usr/bin/env bash
args=("\$@")
if [[ " \$* " == *" --team Left "* ]]; then
  n=\$(( \$(ls "$work/left-starts" 2>/dev/null | wc -l) + 1 ))
  mkdir -p "$work/left-starts" && touch "$work/left-starts/\$n"
  if [ "\$n" -eq "$record_unum" ]; then
    python3 "$root/bench/team/player_replay.py" record --server-port "$port" --port-file "$work/relay.port" \\
      --out "$record_file" &
    for _ in \$(seq 200); do [ -s "$work/relay.port" ] && break; sleep 0.01; done
    for i in "\${!args[@]}"; do [ "\${args[\$i]}" = "--port" ] && args[\$((i + 1))]=\$(cat "$work/relay.port"); done
  fi
fi
exec "$build/bin/player" "\${args[@]}"
EOF
  chmod +x "$work/record_player.sh"
  PLAYER_BIN=$work/record_player.sh
fi
"$root/scripts/start_team.sh" -h 127.0.0.1 -p "$port" -t Left --seed "$seed" --weights "$work/weights-left" "$@" \
  > "$work/left.out" 2>&1 &
left_pid=$!
# The left team takes the left side: it connects completely first (its 11th player has a number).
left_logs=
for _ in $(seq 600); do
  left_logs=$(sed -n 's/.*player logs in //p' "$work/left.out" | head -n 1)
  [ -n "$left_logs" ] && grep -q "connected as" "$left_logs/player-11.log" 2>/dev/null && break
  kill -0 "$left_pid" 2>/dev/null || break
  sleep 0.01
done
"$root/scripts/start_team.sh" -h 127.0.0.1 -p "$port" -t Right --seed "$((seed + 1))" --weights "$work/weights-right" "$@" \
  > "$work/right.out" 2>&1 &
right_pid=$!

# The game starts with the first show record in the running game log (written as it goes).
kick_off=
while kill -0 "$server_pid" 2>/dev/null; do
  if grep -q -m 1 '^(show ' "$work/incomplete.rcg" 2>/dev/null; then kick_off=$(date +%s.%N); break; fi
  sleep 0.05
done
wait "$server_pid"
status=$?
server_pid=
end=$(date +%s.%N)
wait "$left_pid" "$right_pid" 2>/dev/null
left_pid= right_pid=

result=$(grep '^RESULT ' "$work/server.out" | tail -n 1)
rcg=$(ls "$work"/*.rcg 2>/dev/null | grep -v incomplete | head -n 1)
cycles=0
[ -n "$rcg" ] && cycles=$(grep -o '^(show [0-9]*' "$rcg" | tail -n 1 | cut -d' ' -f2)
missed=$(grep -c 'missed a cycle' "$work/server.err")
awk -v s="$start" -v k="${kick_off:-$start}" -v e="$end" -v c="$cycles" -v r="$result" -v m="$missed" \
    -v st="$status" 'BEGIN {
  w = e - s; g = e - k
  printf "wall_seconds %.1f\ngame_seconds %.1f\ncycles %d\ncycles_per_second %.1f\nmissed_cycles %d\nserver_exit %d\n",
         w, g, c, (g > 0 ? c / g : 0), m, st
  n = split(r, f, " ")
  if (n == 5) printf "score %s %s - %s %s\n", f[2], f[3], f[4], f[5]; else print "score unknown (no RESULT line)"
}'
# Per-game figures (bench/team/game_stats) when the tool is built.
stats=$build/bin/game_stats
if [ -x "$stats" ] && [ -n "$rcg" ]; then
  right_logs=$(sed -n 's/.*player logs in //p' "$work/right.out" | head -n 1)
  "$stats" "$rcg" --players "$left_logs" --players "$right_logs"
  [ -n "${STATS_TSV:-}" ] && "$stats" "$rcg" --players "$left_logs" --players "$right_logs" --tsv >> "$STATS_TSV"
fi
[ "$status" -eq 0 ] && [ -n "$result" ]
