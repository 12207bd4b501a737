#!/usr/bin/env bash
# Server fidelity with any pairing of teams (issue 26): plays K games of one pairing on our
# soccer_server and K on a real rcssserver, side by side in one sitting (the servers alternate game
# by game, so that a change of the machine's load touches both alike), then compares the two series
# figure by figure with bench/reference's tools: mean over games, 95 % Student t interval, Welch's
# test of the difference, and a mark on every figure that differs at the 1 % level.
#
# Usage: bench/fidelity/peer_games.sh --out DIR --server PATH --left CMD --right CMD [options]
#                                     [-- server args for both servers...]
#   --out DIR        result folder: DIR/ours and DIR/rcssserver, one game-NN/ per game (see
#                    bench/reference/play_games.sh). Games already there are kept: the sitting goes
#                    on until each server has K games, the one with fewer games playing next.
#   --server PATH    the real rcssserver (run inside `unshare -n`, as play_games.sh does)
#   --left CMD, --right CMD   team start commands, with play_games.sh's placeholders ({host} {port}
#                    {coach_port} {team} {seed} {game_dir} {root}; "ours [options]" is our team)
#   --games K        games per server (default 30)
#   --left-team NAME, --right-team NAME, --seed N, --team-gap S, --timeout S, --build DIR
#                    passed to play_games.sh (the seed of game i on both servers is N + i)
#   --compare-only   play nothing: analyse both folders and print the comparison
# Both servers get play_games.sh's synch mode, auto mode, no extra time and no penalties, then the
# server args given after `--`. The comparison (A = rcssserver, B = ours) is printed and written to
# DIR/compare.txt.
set -uo pipefail
main() {
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
usage="usage: bench/fidelity/peer_games.sh --out DIR --server PATH --left CMD --right CMD [--games K] [-- server args...]"
out= server= left= right= games=30 build=$root/build compare_only=0
pass=()
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=${2:?$usage}; shift 2 ;;
    --server) server=${2:?$usage}; shift 2 ;;
    --left) left=${2:?$usage}; shift 2 ;;
    --right) right=${2:?$usage}; shift 2 ;;
    --games) games=${2:?$usage}; shift 2 ;;
    --build) build=${2:?$usage}; pass+=(--build "$2"); shift 2 ;;
    --left-team|--right-team|--seed|--team-gap|--timeout) pass+=("$1" "${2:?$usage}"); shift 2 ;;
    --compare-only) compare_only=1; shift ;;
    --help) sed -n 2,22p "$0"; exit 0 ;;
    --) shift; break ;;
    *) echo "peer_games: unknown option '$1'" >&2; echo "$usage" >&2; exit 2 ;;
  esac
done
server_args=("$@")
[ -n "$out" ] || { echo "$usage" >&2; exit 2; }
[[ "$games" =~ ^[0-9]+$ ]] || { echo "peer_games: --games needs a number" >&2; exit 2; }
case "$out" in /*) ;; *) out=$PWD/$out ;; esac
case "$build" in /*) ;; *) build=$PWD/$build ;; esac
stats=$build/bin/reference_stats
[ -x "$stats" ] || { echo "peer_games: $stats is not built" >&2; exit 1; }
play=$root/bench/reference/play_games.sh
mkdir -p "$out/ours" "$out/rcssserver" || exit 1

count() { ls -d "$1"/game-[0-9][0-9] 2>/dev/null | wc -l; }
if [ "$compare_only" -eq 0 ]; then
  [ -n "$server" ] && [ -n "$left" ] && [ -n "$right" ] || { echo "$usage" >&2; exit 2; }
  [ -x "$server" ] || { echo "peer_games: no server program at $server" >&2; exit 1; }
  failures=0
  while :; do
    n_ours=$(count "$out/ours") n_real=$(count "$out/rcssserver")
    [ "$n_ours" -ge "$games" ] && [ "$n_real" -ge "$games" ] && break
    # A server whose games keep failing would hold the sitting forever.
    [ "$failures" -ge 5 ] && { echo "peer_games: 5 games failed in a row; stopping" >&2; break; }
    if [ "$n_ours" -le "$n_real" ]; then
      which=ours had=$n_ours server_opt=()
    else
      which=rcssserver had=$n_real server_opt=(--server "$server")
    fi
    echo "peer_games: $(date -u +%H:%M:%S) game $((had + 1)) of $games on $which"
    if "$play" --out "$out/$which" --games 1 --left "$left" --right "$right" --no-analyse \
         "${server_opt[@]}" "${pass[@]}" -- "${server_args[@]}" && [ "$(count "$out/$which")" -gt "$had" ]; then
      failures=0
    else
      failures=$((failures + 1))
    fi
  done
fi
"$stats" analyse "$out/ours" > "$out/ours/table.txt" || exit 1
"$stats" analyse "$out/rcssserver" > "$out/rcssserver/table.txt" || exit 1
echo "A = rcssserver, B = ours"
"$stats" compare "$out/rcssserver" "$out/ours" | tee "$out/compare.txt"
}
main "$@"; exit $?
