#!/usr/bin/env python3
"""Compares two table1 run folders, e.g. one played by a cluster and the same one played on one machine.

Usage: scripts/cluster/compare_runs.py RUN_A RUN_B
Prints `identical`, or the first difference, and exits 0 only when identical.

Compared: learn.csv and every eval/N/eval.csv (rows sorted, the wall_seconds column left out: parallel
games append in the order they end, and wall time is the one thing a repeat cannot repeat); table1.csv;
table1.md, the settings files and the figures' data (with each run's own folder written as RUN); the
figures; the weights, checkpoints and episode logs; and of every game its decision logs and its game log
(read uncompressed, since gzip stamps the time into its header; less the server's ports, its log
folders and the time in the final result message, which say where and when, not what, was played).
"""
import gzip
import re
import sys
from pathlib import Path

TEXT_WITH_PATHS = {"table1.md", "learn_settings.txt", "eval_settings.txt"}


def rows_without_wall_time(text):
    lines = text.splitlines()
    if not lines:
        return []
    header = lines[0].split(",")
    wall = header.index("wall_seconds") if "wall_seconds" in header else None
    out = []
    for line in lines:
        cells = line.split(",")
        if wall is not None and len(cells) > wall:
            del cells[wall]
        out.append(",".join(cells))
    return [out[0]] + sorted(out[1:])


def game_log_without_setup(data):
    """A game log less what says where and when it was played, not what happened: the server's ports
    (free ones, found per game), its log folders, and the time in the final (result ...) message."""
    data = re.sub(rb"\((port|coach_port|olcoach_port) \d+\)", rb"(\1 _)", data)
    data = re.sub(rb'\((game_log_dir|text_log_dir) "[^"]*"\)', rb"(\1 _)", data)
    return re.sub(rb'"\(result \d+ ', rb'"(result _ ', data)


def compared_files(run):
    """Relative paths of what a run must hold alike, wherever it was played."""
    patterns = ["learn.csv", "table1.csv", "table1.md", "learn_settings.txt", "fig2.png", "fig3.png",
                "learning_behaviour.png", "figures/*", "weights/*", "checkpoints/*/*", "episodes/*",
                "eval/*/eval.csv", "eval/*/eval_settings.txt", "eval/*/weights/*",
                "games/*/*.rcg.gz", "games/*/*.rcg", "games/*/decisions/**/*.csv",
                "eval/*/games/*/*.rcg.gz", "eval/*/games/*/*.rcg", "eval/*/games/*/decisions/**/*.csv"]
    found = {}
    for pattern in patterns:
        for path in run.glob(pattern):
            if path.is_file():
                found[key_of(path.relative_to(run).as_posix())] = path
    return found


def key_of(relative):
    """A game log is named after the time it started: it is compared as its game folder's game log."""
    if relative.endswith(".rcg.gz") or relative.endswith(".rcg"):
        folder, name = relative.rsplit("/", 1)
        return folder + "/<game log>" + (".rcg.gz" if name.endswith(".gz") else ".rcg")
    return relative


def content(run, relative, path):
    if relative.endswith(".rcg.gz") or relative.endswith(".rcg"):
        data = path.read_bytes()
        return game_log_without_setup(gzip.decompress(data) if relative.endswith(".gz") else data)
    data = path.read_bytes()
    name = Path(relative).name
    if name in ("learn.csv", "eval.csv"):
        return "\n".join(rows_without_wall_time(data.decode())).encode()
    if name in TEXT_WITH_PATHS or relative.startswith("figures/"):
        return data.replace(str(run.resolve()).encode(), b"RUN")
    return data


def first_difference(a_bytes, b_bytes):
    a_lines, b_lines = a_bytes.split(b"\n"), b_bytes.split(b"\n")
    for i, (x, y) in enumerate(zip(a_lines, b_lines)):
        if x != y:
            return f"line {i + 1}: {x[:160]!r} against {y[:160]!r}"
    return f"{len(a_lines)} lines against {len(b_lines)}"


def main():
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    a, b = Path(sys.argv[1]).resolve(), Path(sys.argv[2]).resolve()
    for run in (a, b):
        if not (run / "table1.csv").is_file():
            print(f"different: {run} has no table1.csv")
            return 1
    files_a, files_b = compared_files(a), compared_files(b)
    for relative in sorted(set(files_a) ^ set(files_b)):
        where = a if relative in files_a else b
        print(f"different: {relative} is only in {where}")
        return 1
    for relative in sorted(files_a):
        x, y = content(a, relative, files_a[relative]), content(b, relative, files_b[relative])
        if x != y:
            print(f"different: {relative}: {first_difference(x, y)}")
            return 1
    print(f"identical ({len(files_a)} files)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
