#!/usr/bin/env bash
# The reference game's runner: plays K full games of one pairing of team start commands, one game at a
# time, on the project's soccer_server (default) or on a real rcssserver (--server PATH), and keeps
# every game's .rcg and .rcl in OUT/game-NN/. When build/bin/reference_stats is built it then writes
# each game's figures (OUT/game-NN.csv) and the pairing's table (OUT/pairing.csv, printed).
#
# Usage: bench/reference/play_games.sh --out DIR --left CMD --right CMD [options] [-- server args...]
#   --out DIR        result folder of this pairing (created; games already in it are kept and the
#                    numbering goes on, so an interrupted series resumes)
#   --games K        number of games (default 10)
#   --left CMD, --right CMD
#                    a team start command template, run by bash -c in its own process group. It must
#                    start the whole team (and its coach, if it has one) and may stay in the foreground.
#                    Placeholders: {host} {port} (players) {coach_port} (online coach) {team} {seed}
#                    {game_dir} {root} (this project). The shorthand "ours [player options...]" stands
#                    for our team: scripts/start_team.sh -h {host} -p {port} -t {team} --seed {seed}
#                    --weights {game_dir}/weights-{team} [player options...] with its player logs in
#                    {game_dir}/logs (PLAYER_BIN, if set, names the player program), e.g.
#                    --left "ours --profile uva2003 --policy random".
#   --left-team NAME, --right-team NAME   team names (default Left, Right; must differ)
#   --server PATH    a real rcssserver. It listens on every interface, so the game then runs inside a
#                    private network namespace: this script re-executes itself under `unshare -n`
#                    (needs the right to, e.g. root) with a fresh RCSS_CONF_DIR. Server args then are
#                    rcssserver's (the synch/auto/no extra time/no penalties/game_over_wait=0 set
#                    below is always passed first; later arguments win).
#   --build DIR      build folder with bin/soccer_server and bin/reference_stats (default build)
#   --seed N         first game's seed (game i uses N+i; our server's --seed, our players' --seed)
#   --team-gap S     seconds between starting the left and the right team (default 4), so that the
#                    left command's players connect first and take the left side
#   --timeout S      a game that has not ended after S seconds is stopped and counted as failed
#                    (default 1800)
#   --no-analyse     do not run reference_stats analyse afterwards (a caller that plays one game at
#                    a time analyses once at the end)
# A game whose server did not end normally, or that left no .rcg, is reported and not analysed.
set -uo pipefail
# All in one function, parsed before it runs: editing this file cannot disturb a series under way.
main() {
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
usage="usage: bench/reference/play_games.sh --out DIR --left CMD --right CMD [--games K] [--server PATH] [-- server args...]"

out= left= right= games=10 server= build=$root/build seed=1 team_gap=4 timeout=1800
left_team=Left right_team=Right analyse=1
orig_args=("$@")
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=${2:?$usage}; shift 2 ;;
    --games) games=${2:?$usage}; shift 2 ;;
    --left) left=${2:?$usage}; shift 2 ;;
    --right) right=${2:?$usage}; shift 2 ;;
    --left-team) left_team=${2:?$usage}; shift 2 ;;
    --right-team) right_team=${2:?$usage}; shift 2 ;;
    --server) server=${2:?$usage}; shift 2 ;;
    --build) build=${2:?$usage}; shift 2 ;;
    --seed) seed=${2:?$usage}; shift 2 ;;
    --team-gap) team_gap=${2:?$usage}; shift 2 ;;
    --timeout) timeout=${2:?$usage}; shift 2 ;;
    --no-analyse) analyse=0; shift ;;
    --help) sed -n 2,34p "$0"; exit 0 ;;
    --) shift; break ;;
    *) echo "play_games: unknown option '$1'" >&2; echo "$usage" >&2; exit 2 ;;
  esac
done
server_args=("$@")
[ -n "$out" ] && [ -n "$left" ] && [ -n "$right" ] || { echo "$usage" >&2; exit 2; }
[ "$left_team" != "$right_team" ] || { echo "play_games: the two team names must differ" >&2; exit 2; }
[[ "$games" =~ ^[0-9]+$ ]] || { echo "play_games: --games needs a number" >&2; exit 2; }
case "$build" in /*) ;; *) build=$PWD/$build ;; esac
case "$out" in /*) ;; *) out=$PWD/$out ;; esac

# A real rcssserver plays inside its own network namespace: re-execute this script there.
if [ -n "$server" ] && [ -z "${REFERENCE_NETNS:-}" ]; then
  [ -x "$server" ] || { echo "play_games: no server program at $server" >&2; exit 1; }
  exec env REFERENCE_NETNS=1 unshare -n bash "$0" "${orig_args[@]}"
fi
if [ -n "${REFERENCE_NETNS:-}" ]; then
  ip link set lo up || { echo "play_games: cannot bring up lo in the network namespace" >&2; exit 1; }
fi
if [ -z "$server" ]; then
  [ -x "$build/bin/soccer_server" ] || { echo "play_games: $build/bin/soccer_server is not built" >&2; exit 1; }
fi
mkdir -p "$out" || exit 1

# Expands a team command template.
expand() {
  local cmd=$1 team=$2 game_dir=$3 game_seed=$4
  if [[ "$cmd" == ours || "$cmd" == "ours "* ]]; then
    cmd="LOG_ROOT={game_dir}/logs {root}/scripts/start_team.sh -h {host} -p {port} -t {team} --seed {seed} --weights {game_dir}/weights-{team}${cmd#ours}"
  fi
  cmd=${cmd//\{host\}/127.0.0.1}
  cmd=${cmd//\{port\}/$port}
  cmd=${cmd//\{coach_port\}/$coach_port}
  cmd=${cmd//\{team\}/$team}
  cmd=${cmd//\{seed\}/$game_seed}
  cmd=${cmd//\{game_dir\}/$game_dir}
  cmd=${cmd//\{root\}/$root}
  printf '%s' "$cmd"
}

server_pid= left_pgid= right_pgid=
stop_game() {
  [ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null
  [ -n "$left_pgid" ] && kill -- -"$left_pgid" 2>/dev/null
  [ -n "$right_pgid" ] && kill -- -"$right_pgid" 2>/dev/null
  sleep 0.5
  [ -n "$left_pgid" ] && kill -9 -- -"$left_pgid" 2>/dev/null
  [ -n "$right_pgid" ] && kill -9 -- -"$right_pgid" 2>/dev/null
  wait 2>/dev/null
  server_pid= left_pgid= right_pgid=
}
trap 'stop_game; exit 130' INT TERM

# Plays one game into $1; returns 0 when the server ended normally and left a .rcg.
play_one() {
  local dir=$1 game_seed=$2
  mkdir -p "$dir"
  port= coach_port=
  if [ -n "$server" ]; then
    local conf_dir
    conf_dir=$(mktemp -d "$dir/rcss-conf-XXXXXX")
    (cd "$dir" && RCSS_CONF_DIR=$conf_dir exec "$server" \
      server::synch_mode=true server::auto_mode=true server::nr_extra_halfs=0 \
      server::penalty_shoot_outs=false server::game_over_wait=0 \
      server::game_logging=true server::game_log_dir="$dir" server::game_log_compression=0 \
      server::text_logging=true server::text_log_dir="$dir" server::text_log_compression=0 \
      "${server_args[@]}" > "$dir/server.out" 2> "$dir/server.err") &
    server_pid=$!
    port=6000 coach_port=6002
    local p
    for p in "${server_args[@]}"; do
      case "$p" in server::port=*) port=${p#*=} ;; server::olcoach_port=*) coach_port=${p#*=} ;; esac
    done
    # rcssserver is ready once it listens on the players' port.
    for _ in $(seq 200); do
      ss -uln 2>/dev/null | grep -q ":$port " && break
      kill -0 "$server_pid" 2>/dev/null || break
      sleep 0.05
    done
  else
    "$build/bin/soccer_server" server::port=0 server::coach_port=0 server::olcoach_port=0 \
      server::synch_mode=true server::auto_mode=true server::nr_extra_halfs=0 \
      server::penalty_shoot_outs=false server::game_logging=true server::game_log_dir="$dir" \
      server::game_log_compression=0 server::text_logging=true server::text_log_dir="$dir" \
      server::text_log_compression=0 --seed "$game_seed" "${server_args[@]}" \
      > "$dir/server.out" 2> "$dir/server.err" &
    server_pid=$!
    # Our server picks free ports and names them on its first line.
    for _ in $(seq 200); do
      port=$(sed -n 's/.*players on [^:]*:\([0-9]*\),.*/\1/p' "$dir/server.out" | head -n 1)
      [ -n "$port" ] && break
      kill -0 "$server_pid" 2>/dev/null || break
      sleep 0.05
    done
    # "..., online coaches on PORT (synch mode)"
    coach_port=$(sed -n 's/.*online coach[a-z]* on \([0-9]*\).*/\1/p' "$dir/server.out" | head -n 1)
  fi
  if [ -z "$port" ] || ! kill -0 "$server_pid" 2>/dev/null; then
    echo "play_games: the server did not start:" >&2; cat "$dir/server.err" >&2
    stop_game; return 1
  fi
  if [ -z "$coach_port" ] && [[ "$left$right" == *"{coach_port}"* ]]; then
    echo "play_games: the server named no online coach port for {coach_port}" >&2
    stop_game; return 1
  fi
  local lcmd rcmd
  lcmd=$(expand "$left" "$left_team" "$dir" "$game_seed")
  rcmd=$(expand "$right" "$right_team" "$dir" "$((game_seed + 1000))")
  printf 'left: %s\nright: %s\nserver: %s %s\n' "$lcmd" "$rcmd" "${server:-$build/bin/soccer_server}" \
    "${server_args[*]}" > "$dir/commands.txt"
  setsid bash -c "$lcmd" > "$dir/left.out" 2>&1 &
  left_pgid=$!
  sleep "$team_gap"
  setsid bash -c "$rcmd" > "$dir/right.out" 2>&1 &
  right_pgid=$!
  local waited=0
  while kill -0 "$server_pid" 2>/dev/null; do
    sleep 1
    waited=$((waited + 1))
    if [ "$waited" -ge "$timeout" ]; then
      echo "play_games: $dir did not end within $timeout s" >&2
      stop_game; return 1
    fi
  done
  wait "$server_pid"
  local status=$?
  server_pid=
  stop_game
  ls "$dir"/*.rcg > /dev/null 2>&1 || { echo "play_games: $dir has no .rcg" >&2; return 1; }
  # Our server leaves incomplete.rcg only while it runs; a finished log has a game name.
  [ "$status" -eq 0 ] || echo "play_games: the server of $dir exited with $status" >&2
  [ "$status" -eq 0 ]
}

done_games=$(ls -d "$out"/game-[0-9][0-9] 2>/dev/null | wc -l)
start_index=$((done_games + 1))
for i in $(seq "$start_index" "$((done_games + games))"); do
  dir=$out/$(printf game-%02d "$i")
  t0=$(date +%s)
  if play_one "$dir" "$((seed + i))"; then
    echo "play_games: $(basename "$dir") done in $(( $(date +%s) - t0 )) s"
  else
    mv "$dir" "$dir.failed-$(date +%s)"
    echo "play_games: $(basename "$dir") failed (kept as $dir.failed-*)" >&2
  fi
done
if [ "$analyse" -eq 1 ] && [ -x "$build/bin/reference_stats" ]; then
  "$build/bin/reference_stats" analyse "$out"
fi
}
main "$@"; exit $?
