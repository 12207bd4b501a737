#!/usr/bin/env python3
"""Figures of a set of games from their .rcg logs (v5/v6), for comparing two servers.

    rcg_figures.py DIR_A [DIR_B] [--label-a A] [--label-b B]

Each DIR holds game-NN/*.rcg (bench/old_protocols/uva_games.sh). Per game: goals, successful kicks
(a player's state in a show with the kick bit 0x2 and without kick_fault 0x4), successful catches
(0x10 without catch_fault 0x20), back passes and every play mode entered (playmode lines). Prints, per figure, the mean over the games with its 95 % interval
(Student t) for each set, and whether the two intervals overlap.
"""
import argparse
import glob
import math
import os
import re
import statistics
from collections import Counter

T95 = {1: 12.71, 2: 4.30, 3: 3.18, 4: 2.78, 5: 2.57, 6: 2.45, 7: 2.36, 8: 2.31, 9: 2.26, 10: 2.23,
       11: 2.20, 12: 2.18, 13: 2.16, 14: 2.14, 15: 2.13, 19: 2.09, 29: 2.05}
PLAYER = re.compile(r"\(\((l|r) (\d+)\) (\d+) (0x[0-9a-f]+)")


def game_figures(path):
    f = Counter()
    last_show = 0
    with open(path, errors="replace") as log:
        for line in log:
            if line.startswith("(show "):
                last_show = int(line.split(" ", 2)[1])
                for side, _unum, _type, state in PLAYER.findall(line):
                    s = int(state, 16)
                    if s & 0x2 and not s & 0x4:  # kick, not kick_fault
                        f["kicks"] += 1
                    if s & 0x10 and not s & 0x20:  # catch, not catch_fault
                        f["catches"] += 1
            elif line.startswith("(playmode "):
                mode = line.split()[2].rstrip(")")
                f["mode " + mode] += 1
                if mode.startswith("back_pass"):
                    f["back_passes"] += 1
                if mode.startswith("goal_l") or mode.startswith("goal_r"):
                    f["goals"] += 1
    f["cycles"] = last_show
    return f


def load(directory):
    games = []
    for rcg in sorted(glob.glob(os.path.join(directory, "game-*", "*.rcg"))):
        if os.path.basename(rcg) != "incomplete.rcg":
            games.append(game_figures(rcg))
    return games


def interval(values):
    n = len(values)
    mean = statistics.fmean(values) if values else float("nan")
    if n < 2:
        return mean, float("nan")
    t = T95.get(n - 1, 2.0)
    return mean, t * statistics.stdev(values) / math.sqrt(n)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("a")
    ap.add_argument("b", nargs="?")
    ap.add_argument("--label-a", default="A")
    ap.add_argument("--label-b", default="B")
    args = ap.parse_args()
    sets = [(args.label_a, load(args.a))] + ([(args.label_b, load(args.b))] if args.b else [])
    keys = ["goals", "kicks", "catches", "back_passes", "cycles"]
    modes = sorted({k for _, games in sets for g in games for k in g if k.startswith("mode ")})
    print("figure," + ",".join(f"{label} mean,{label} 95% half-width" for label, _ in sets) +
          (",intervals overlap" if len(sets) == 2 else "") + f"  (games: {', '.join(f'{l} {len(g)}' for l, g in sets)})")
    for key in keys + modes:
        cells, ivs = [], []
        for _, games in sets:
            m, h = interval([g.get(key, 0) for g in games])
            cells.append(f"{m:.2f},{h:.2f}")
            ivs.append((m - h, m + h) if not math.isnan(h) else (m, m))
        overlap = ""
        if len(ivs) == 2:
            overlap = ",yes" if ivs[0][0] <= ivs[1][1] and ivs[1][0] <= ivs[0][1] else ",NO"
        print(f"{key}," + ",".join(cells) + overlap)


if __name__ == "__main__":
    main()
