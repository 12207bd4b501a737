#!/usr/bin/env python3
"""Where the wall time of a series game goes: start-up, the cycles, the end, the logs, the runner.

Runs `BUILD/bin/experiment evaluate --weights none --games N` (random against random, the evaluation
games of a table1) for one or more builds, interleaved (A B A B ... for --rounds rounds), and watches
each game from outside, so that any build (the previous main too) is measured the same way. Per game:

  start-up  the game's folder appears (the runner starts the game) -> the 22nd player printed
            "connected as" (server start, the 22 players one after another)
  cycles    -> the server's game log is complete (incomplete.rcg[.gz] renamed): the kick_off_wait
            cycles, the 6000 cycles of the game, the game_over_wait cycles, closing the log
  end       -> a gzip pass starts (FILE.rcg.gz appears beside FILE.rcg), else -> the result row: the
            server's and players' exit, the runner noticing it, reading the score
  gzip      -> FILE.rcg is gone (the runner's gzip pass; 0 when the server wrote the .rcg.gz itself)
  row       -> the game's row is in eval.csv
  between   -> the next game's folder appears (the runner's bookkeeping between games)
  total     from one game's start to the next one's (the last game: to the series' end)

Polls a few paths every --poll seconds (stat calls only), so the figures are that precise.
Prints one line per game and, per build, the median of every column; --csv FILE writes every game.

Usage: bench/experiment/game_overhead.py --build A=/path/to/build --build B=build [--games 5]
                                         [--rounds 2] [--half-time S] [--work DIR] [--keep] [--csv FILE]
                                         [--args LABEL=ARGS]
"""
import argparse
import os
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

PHASES = ["start-up", "cycles", "end", "gzip", "row", "between", "total"]


def count_connected(game_dir):
    n = 0
    for name in ("left_players.log", "right_players.log"):
        try:
            with open(os.path.join(game_dir, name), "rb") as f:
                n += f.read().count(b"player: connected as ")
        except OSError:
            pass
    return n


def final_logs(game_dir):
    """(plain .rcg, .rcg.gz) of the finished game log, or None each."""
    plain = gz = None
    try:
        for name in os.listdir(game_dir):
            if name.startswith("incomplete."):
                continue
            if name.endswith(".rcg"):
                plain = name
            elif name.endswith(".rcg.gz"):
                gz = name
    except OSError:
        pass
    return plain, gz


def csv_rows(path):
    try:
        with open(path) as f:
            return max(0, sum(1 for _ in f) - 1)
    except OSError:
        return 0


class GameWatch:
    def __init__(self, number):
        self.number = number
        self.t = {}  # event name -> time.monotonic()
        self.had_plain = False

    def mark(self, event, now):
        self.t.setdefault(event, now)


def watch_series(cmd, cwd, out_dir, games, poll, log):
    watches = [GameWatch(k) for k in range(1, games + 1)]
    csv = os.path.join(out_dir, "eval.csv")
    proc = subprocess.Popen(cmd, cwd=cwd, stdout=log, stderr=subprocess.STDOUT)
    began = time.monotonic()
    current = 0  # index into watches of the game being watched
    while True:
        now = time.monotonic()
        done = proc.poll() is not None
        for w in watches[current:current + 2]:
            d = os.path.join(out_dir, "games", "eval_%03d" % w.number)
            if "start" not in w.t:
                if os.path.isdir(d):
                    w.mark("start", now)
                else:
                    continue
            if "connected" not in w.t and count_connected(d) >= 22:
                w.mark("connected", now)
            plain, gz = final_logs(d)
            if plain:
                w.had_plain = True
            if "log_done" not in w.t and (plain or gz):
                w.mark("log_done", now)
            if "log_done" in w.t and "gzip_start" not in w.t and gz and w.had_plain:
                w.mark("gzip_start", now)
            if "gzip_start" in w.t and "gzip_end" not in w.t and not plain:
                w.mark("gzip_end", now)
            if "row" not in w.t and csv_rows(csv) >= w.number:
                w.mark("row", now)
        if current < games and "row" in watches[current].t and current + 1 < games and "start" in watches[current + 1].t:
            current += 1
        if done:
            break
        time.sleep(poll)
    ended = time.monotonic()
    if proc.returncode != 0:
        print(f"game_overhead: {' '.join(cmd)} exited with {proc.returncode}", file=sys.stderr)
    return watches, began, ended, proc.returncode


def breakdown(watches, ended):
    rows = []
    for i, w in enumerate(watches):
        t = w.t
        if not all(k in t for k in ("start", "connected", "log_done", "row")):
            continue
        end_of_end = t.get("gzip_start", t["row"])
        gzip_end = t.get("gzip_end", end_of_end)
        nxt = watches[i + 1].t.get("start") if i + 1 < len(watches) else None
        stop = nxt if nxt is not None else ended
        rows.append({
            "game": w.number,
            "start-up": t["connected"] - t["start"],
            "cycles": t["log_done"] - t["connected"],
            "end": end_of_end - t["log_done"],
            "gzip": gzip_end - end_of_end,
            "row": t["row"] - gzip_end,
            "between": stop - t["row"],
            "total": stop - t["start"],
        })
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", action="append", required=True, help="LABEL=DIR: a build folder with bin/experiment")
    ap.add_argument("--games", type=int, default=5, help="evaluation games per series (default 5)")
    ap.add_argument("--rounds", type=int, default=2, help="series per build, interleaved (default 2)")
    ap.add_argument("--half-time", type=float, help="server::half_time in seconds (default: the server's, 300)")
    ap.add_argument("--poll", type=float, default=0.005, help="seconds between two looks (default 0.005)")
    ap.add_argument("--work", help="folder for the series (default: a temporary one)")
    ap.add_argument("--keep", action="store_true", help="keep the series folders")
    ap.add_argument("--csv", help="write every game's breakdown to this CSV file")
    ap.add_argument("--args", action="append", default=[],
                    help="LABEL=ARGS: more `experiment evaluate` arguments for that build only, e.g. "
                         "new='--profile passgrad' to play the same team as a build from before the profiles")
    args = ap.parse_args()
    if args.games < 1 or args.rounds < 1:
        ap.error("--games and --rounds must be at least 1")

    builds = []
    for b in args.build:
        label, sep, path = b.partition("=")
        if not sep or not label or not path:
            ap.error(f"--build needs LABEL=DIR, not '{b}'")
        path = os.path.abspath(path)
        exe = os.path.join(path, "bin", "experiment")
        if not os.access(exe, os.X_OK):
            ap.error(f"{exe} is not built")
        builds.append((label, exe))
    extra = {}
    for a in args.args:
        label, sep, more = a.partition("=")
        if not sep or label not in [b[0] for b in builds]:
            ap.error(f"--args needs LABEL=ARGS with the label of a --build, not '{a}'")
        extra[label] = shlex.split(more)

    work = os.path.abspath(args.work) if args.work else tempfile.mkdtemp(prefix="passgrad-overhead-")
    os.makedirs(work, exist_ok=True)
    csv_out = open(args.csv, "w") if args.csv else None
    if csv_out:
        csv_out.write("build,round,game," + ",".join(PHASES) + "\n")
    results = {label: [] for label, _ in builds}
    series_seconds = {label: [] for label, _ in builds}
    print(f"game_overhead: {time.strftime('%Y-%m-%d %H:%M:%S UTC', time.gmtime())}, {os.cpu_count()} cores, "
          f"load {os.getloadavg()[0]:.1f}; {args.games} games x {args.rounds} rounds per build; folder {work}")
    print("build round game " + " ".join(f"{p:>8}" for p in PHASES))
    try:
        for r in range(1, args.rounds + 1):
            for label, exe in builds:
                out = os.path.join(work, f"{label}_r{r}")
                shutil.rmtree(out, ignore_errors=True)
                cmd = [exe, "evaluate", "--weights", "none", "--games", str(args.games), "--out", out]
                if args.half_time:
                    cmd += ["--half-time", str(args.half_time)]
                cmd += extra.get(label, [])
                with open(os.path.join(work, f"{label}_r{r}.log"), "w") as log:
                    watches, began, ended, _ = watch_series(cmd, os.path.dirname(os.path.dirname(exe)), out,
                                                            args.games, args.poll, log)
                series_seconds[label].append((ended - began) / args.games)
                for row in breakdown(watches, ended):
                    results[label].append(row)
                    print(f"{label:>5} {r:>5} {row['game']:>4} " + " ".join(f"{row[p]:8.2f}" for p in PHASES),
                          flush=True)
                    if csv_out:
                        csv_out.write(f"{label},{r},{row['game']}," + ",".join(f"{row[p]:.3f}" for p in PHASES) + "\n")
                if not args.keep:
                    shutil.rmtree(out, ignore_errors=True)
    finally:
        if csv_out:
            csv_out.close()
        if not args.keep and not args.work:
            shutil.rmtree(work, ignore_errors=True)
    print(f"medians ({time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load {os.getloadavg()[0]:.1f}):")
    print("build games " + " ".join(f"{p:>8}" for p in PHASES) + "  series s/game")
    for label, _ in builds:
        rows = results[label]
        if not rows:
            print(f"{label:>5} no complete game")
            continue
        med = {p: statistics.median(x[p] for x in rows) for p in PHASES}
        print(f"{label:>5} {len(rows):>5} " + " ".join(f"{med[p]:8.2f}" for p in PHASES) +
              f"  {statistics.median(series_seconds[label]):8.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
