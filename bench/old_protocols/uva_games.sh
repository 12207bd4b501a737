#!/usr/bin/env bash
# Plays synch games of the original UvA Trilearn Base 2003 (built outside the repository) against
# itself, with its online coaches, on a server, one game at a time, each in a private network
# namespace (so the default ports are free and nothing listens beyond it).
#
#   uva_games.sh --server PROGRAM --uva DIR --out DIR [--games N] [--half-time S] [-- SERVER_ARGS...]
#
# PROGRAM is build/bin/soccer_server or an rcssserver 19 binary; DIR of --uva holds
# src/trilearn_player, src/trilearn_coach and their confs. Every game writes its .rcg, the server's
# output and a sample of the UvA processes alive every 2 s (alive.txt: "seconds alive_players
# alive_coaches") to OUT/game-NN. Summarise with rcg_figures.py. Needs unshare (root or user namespaces).
set -u
server="" uva="" out="" games=1 half_time=300 extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --server) server=$2; shift 2 ;;
    --uva) uva=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --games) games=$2; shift 2 ;;
    --half-time) half_time=$2; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "uva_games.sh: unknown option $1" >&2; exit 64 ;;
  esac
done
[ -n "$server" ] && [ -n "$uva" ] && [ -n "$out" ] || { sed -n 2,12p "$0"; exit 64; }
server=$(realpath "$server"); uva=$(realpath "$uva"); mkdir -p "$out"; out=$(realpath "$out")

play_one() {  # $1 = game directory (runs inside the namespace)
  local dir=$1 conf
  ip link set lo up
  conf=$(mktemp -d)
  RCSS_CONF_DIR=$conf "$server" server::synch_mode=true server::auto_mode=true server::nr_extra_halfs=0 \
    server::penalty_shoot_outs=false server::game_over_wait=0 server::half_time="$half_time" \
    server::game_logging=true server::game_log_dir="$dir" server::game_log_compression=0 \
    server::text_logging=false "${extra[@]}" > "$dir/server.out" 2> "$dir/server.err" &
  local sp=$! pids=() coaches=()
  sleep 1
  cd "$uva" || exit 1
  for team in UvA_A UvA_B; do
    for i in $(seq 1 11); do
      src/trilearn_player -number "$i" -host 127.0.0.1 -port 6000 -team "$team" -f src/formations.conf \
        -c src/player.conf > "$dir/$team-$i.out" 2>&1 &
      pids+=($!)
      sleep 0.2
    done
  done
  sleep 1
  for team in UvA_A UvA_B; do
    src/trilearn_coach -host 127.0.0.1 -port 6002 -team "$team" -f src/formations.conf > "$dir/$team-coach.out" 2>&1 &
    coaches+=($!)
  done
  local t=0
  while kill -0 "$sp" 2> /dev/null; do
    local p=0 c=0 x
    for x in "${pids[@]}"; do kill -0 "$x" 2> /dev/null && p=$((p + 1)); done
    for x in "${coaches[@]}"; do kill -0 "$x" 2> /dev/null && c=$((c + 1)); done
    echo "$t $p $c" >> "$dir/alive.txt"
    sleep 2; t=$((t + 2))
  done
  wait "$sp"; echo "server exit $?" >> "$dir/server.out"
  for x in "${pids[@]}" "${coaches[@]}"; do kill "$x" 2> /dev/null; done
  wait 2> /dev/null
  rm -rf "$conf"
}
export server uva half_time
for g in $(seq 1 "$games"); do
  dir=$(printf "%s/game-%02d" "$out" "$g"); mkdir -p "$dir"
  start=$(date +%s)
  extra_q=""
  [ ${#extra[@]} -gt 0 ] && extra_q=$(printf "%q " "${extra[@]}")
  unshare -n bash -c "extra=($extra_q); $(declare -f play_one); play_one '$dir'"
  echo "game $g: $(( $(date +%s) - start )) s, $(ls "$dir"/*.rcg 2> /dev/null | head -1)"
done
