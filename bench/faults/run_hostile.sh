#!/usr/bin/env bash
# Hostile clients against our soccer_server (bench/faults/hostile_clients.py), full size, on loopback:
# 1. real time (100 ms cycles), SECONDS long: 10,000 random datagrams, 1,000 bogus (init ...), 1,000
#    datagrams of 8 KiB and 1,000 of 0 bytes, 20 bursts of 1,000 unconnected commands, a connected
#    player flooding 1,000 commands per cycle, one that connects and never sends, and an observing
#    player that times its sense_bodies. Prints the observer's median and worst gap (the server's cycle
#    as a client sees it), the server's peak RSS and CPU time, and the server's replies by kind.
# 2. synch mode with a seed: a full game of the team against itself, without and then with the same
#    datagram attack; the two .rcg's show records must be identical.
#
# Usage: bench/faults/run_hostile.sh [--build DIR] [--out DIR] [--seconds S] [--half-time S]
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/build
out=$root/runs/hostile
seconds=60
half_time=300
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=${2:?}; shift 2 ;;
    --out) out=${2:?}; shift 2 ;;
    --seconds) seconds=${2:?}; shift 2 ;;
    --half-time) half_time=${2:?}; shift 2 ;;
    --help) sed -n 2,11p "$0"; exit 0 ;;
    *) echo "run_hostile: unknown option $1" >&2; exit 2 ;;
  esac
done
case "$build" in /*) ;; *) build=$root/$build ;; esac
case "$out" in /*) ;; *) out=$PWD/$out ;; esac
rm -rf "$out"
mkdir -p "$out"
hostile=$root/bench/faults/hostile_clients.py
attack=(--random 10000 --bogus-inits 1000 --big 1000 --empty 1000 --unconnected-flood 1000 --bursts 20)
pids=()
trap 'for p in "${pids[@]}"; do kill "$p" 2>/dev/null; done; wait 2>/dev/null' EXIT

server_port() {  # FILE
  for _ in $(seq 1 100); do
    p=$(sed -n 's/.*players on [^:]*:\([0-9]*\),.*/\1/p' "$1" 2>/dev/null | head -n 1)
    [ -n "$p" ] && { echo "$p"; return; }
    sleep 0.05
  done
}

echo "run_hostile: 1. real time, $seconds s ($(date -u +%F))"
"$build/bin/soccer_server" server::port=0 server::coach_port=0 server::olcoach_port=0 server::synch_mode=false \
  server::game_logging=false server::text_logging=false > "$out/realtime-server.out" 2>&1 &
server=$!
pids=("$server")
port=$(server_port "$out/realtime-server.out")
python3 "$hostile" --port "$port" --seed 1 "${attack[@]}" --observer Watch --flood-player Flood \
  --flood-per-cycle 1000 --silent-player Flood --seconds "$seconds" --out "$out/realtime.txt" > /dev/null
rss=$(awk '/^VmHWM:/ { print $2 }' "/proc/$server/status")
cpu=$(awk '{ printf "%.1f", ($14 + $15) / 100 }' "/proc/$server/stat")
kill "$server"; wait "$server" 2>/dev/null
pids=()
grep -E '^(sent_|observer_)' "$out/realtime.txt"
echo "server_peak_rss_kb $rss"
echo "server_cpu_seconds $cpu (of $seconds s)"
grep '^reply' "$out/realtime.txt" | sort -k2 -n -r | head -n 12

echo "run_hostile: 2. synch mode, two seeded games (half_time $half_time), the second one attacked"
play() {  # DIR ATTACK(0/1)
  local dir=$1
  mkdir -p "$dir"
  "$build/bin/soccer_server" server::port=0 server::coach_port=0 server::olcoach_port=0 server::synch_mode=true \
    server::auto_mode=true server::nr_extra_halfs=0 server::penalty_shoot_outs=false server::half_time="$half_time" \
    server::game_logging=true server::game_log_dir="$dir" server::text_logging=false --seed 7 > "$dir/server.out" 2>&1 &
  local s=$!
  pids=("$s")
  local p
  p=$(server_port "$dir/server.out")
  LOG_ROOT=$dir "$root/scripts/start_team.sh" -h 127.0.0.1 -p "$p" -t Left --seed 7 --policy random > "$dir/left.out" 2>&1 &
  pids+=($!)
  for _ in $(seq 1 1500); do grep -qs "connected as" "$dir"/team-Left-*/player-11.log && break; sleep 0.02; done
  LOG_ROOT=$dir "$root/scripts/start_team.sh" -h 127.0.0.1 -p "$p" -t Right --seed 8 --policy random > "$dir/right.out" 2>&1 &
  pids+=($!)
  for _ in $(seq 1 1500); do grep -qs "connected as" "$dir"/team-Right-*/player-11.log && break; sleep 0.02; done
  if [ "$2" -eq 1 ]; then
    python3 "$hostile" --port "$p" --seed 2 "${attack[@]}" --seconds 20 --out "$dir/hostile.txt" > /dev/null &
    pids+=($!)
  fi
  wait "$s"
  for q in "${pids[@]:1}"; do wait "$q" 2>/dev/null; done
  pids=()
  grep '^(show ' "$(ls "$dir"/*.rcg | grep -v incomplete | head -n 1)" > "$dir/shows.txt"
}
play "$out/quiet" 0
play "$out/attacked" 1
grep -E '^sent_' "$out/attacked/hostile.txt" | tr '\n' ' '; echo
shows=$(wc -l < "$out/quiet/shows.txt")
if cmp -s "$out/quiet/shows.txt" "$out/attacked/shows.txt"; then
  echo "run_hostile: SAME: the attacked game's $shows show records equal the quiet game's"
else
  echo "run_hostile: DIFFERENT: the attack changed the game (see $out/quiet and $out/attacked)"
  exit 1
fi
