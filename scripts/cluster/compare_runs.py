#!/usr/bin/env python3
"""Compares two run folders, e.g. one played by a cluster and the same one played on one machine: two
table1 runs, two `table1 --seeds` folders (every seed_S as a table1 run, and seeds.md, seeds.csv,
fig3_seeds.png with their data) or two `experiment policies` maps.

Usage: scripts/cluster/compare_runs.py RUN_A RUN_B
Prints `identical`, or the first difference, and exits 0 only when identical.

Compared of a table1 run: learn.csv and every eval/N/eval.csv (rows sorted, the wall_seconds column left out: parallel
games append in the order they end, and wall time is the one thing a repeat cannot repeat); table1.csv;
table1.md, the settings files and the figures' data (with each run's own folder written as RUN); the
figures; the weights, checkpoints and episode logs; and of every game its decision logs and its game log
(read uncompressed, since gzip stamps the time into its header; less the server's ports, its log
folders and the time in the final result message, which say where and when, not what, was played).
Of a policy map: policies.md, policies.csv, and of every policy its eval.csv, settings, weights and
games as above.
"""
import gzip
import re
import sys
from pathlib import Path

TEXT_WITH_PATHS = {"table1.md", "learn_settings.txt", "eval_settings.txt", "policies.md", "policy.txt"}
GAMES = ["games/*/*.rcg.gz", "games/*/*.rcg", "games/*/decisions/**/*.csv"]
TABLE1 = ["learn.csv", "table1.csv", "table1.md", "learn_settings.txt", "fig2.png", "fig3.png",
          "learning_behaviour.png", "figures/*", "weights/*", "checkpoints/*/*", "episodes/*",
          "eval/*/eval.csv", "eval/*/eval_settings.txt", "eval/*/weights/*"] + GAMES + ["eval/*/" + g for g in GAMES]
SEEDS = ["seeds.md", "seeds.csv", "fig3_seeds.png", "figures_seeds/*"] + ["seed_*/" + p for p in TABLE1]
POLICIES = ["policies.md", "policies.csv"] + ["policies/*/" + p for p in
                                              ["eval.csv", "eval_settings.txt", "policy.txt", "weights/*",
                                               "source_weights/*"] + GAMES]
KINDS = [("table1.csv", TABLE1), ("seeds.csv", SEEDS), ("policies.csv", POLICIES)]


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


def kind_of(run):
    """The patterns of what a run folder must hold alike, by the report it has; None without one."""
    for report, patterns in KINDS:
        if (run / report).is_file():
            return report, patterns
    return None


def compared_files(run, patterns):
    """Relative paths of what a run must hold alike, wherever it was played."""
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
    if name in TEXT_WITH_PATHS or {"figures", "figures_seeds"} & set(Path(relative).parts[:-1]):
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
    kinds = [kind_of(run) for run in (a, b)]
    for run, kind in zip((a, b), kinds):
        if kind is None:
            print(f"different: {run} has none of " + ", ".join(report for report, _ in KINDS))
            return 1
    if kinds[0][0] != kinds[1][0]:
        print(f"different: {a} has {kinds[0][0]}, {b} has {kinds[1][0]}")
        return 1
    files_a, files_b = compared_files(a, kinds[0][1]), compared_files(b, kinds[1][1])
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
