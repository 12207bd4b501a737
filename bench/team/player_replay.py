#!/usr/bin/env python3
"""Records what the server sends one player in a game, and replays it to a player program alone.

A replay feeds a player the very same datagrams, cycle by cycle in synch-mode lockstep (a cycle's
datagrams up to its (think), then wait for the player's "(done)"), so that:
  * the player's own CPU time per cycle is measured without the 22 other processes around it, and
  * two builds can be compared for identical behaviour: same input, so the same commands (digest).

  record: a UDP relay between one player and the server (the player is started with --port LISTEN):
      player_replay.py record --server-port P [--listen-port L] [--port-file F] --out FILE
  replay: starts the player on a private port and plays FILE to it:
      player_replay.py replay --recording FILE --player build/bin/player [--commands OUT] -- [player options]
  (without a --weights player option the player gets a fresh weights folder, so a replay repeats)

The recording is a text file, one datagram per line ("S " + server text, or "P " + player text,
NUL terminators removed, newlines escaped as \\n).
bench/team/run_team_game.sh --record-player N FILE records player N of the left team.
"""
import argparse
import hashlib
import os
import resource
import select
import socket
import subprocess
import sys
import tempfile
import time


def encode(data: bytes) -> str:
    return data.rstrip(b"\0").decode("latin-1").replace("\\", "\\\\").replace("\n", "\\n")


def decode(line: str) -> bytes:
    out, i = [], 0
    while i < len(line):
        c = line[i]
        if c == "\\" and i + 1 < len(line):
            out.append("\n" if line[i + 1] == "n" else line[i + 1])
            i += 2
        else:
            out.append(c)
            i += 1
    return "".join(out).encode("latin-1")


def record(args) -> int:
    to_player = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    to_player.bind(("127.0.0.1", args.listen_port))
    if args.port_file:
        with open(args.port_file + ".tmp", "w") as f:
            f.write(str(to_player.getsockname()[1]))
        os.rename(args.port_file + ".tmp", args.port_file)
    to_server = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    to_server.bind(("127.0.0.1", 0))
    server = (args.server_host, args.server_port)
    player = None
    last = time.monotonic()
    with open(args.out, "w") as out:
        while time.monotonic() - last < args.quiet:
            ready, _, _ = select.select([to_player, to_server], [], [], 0.5)
            for s in ready:
                data, sender = s.recvfrom(65536)
                last = time.monotonic()
                if s is to_player:
                    player = sender
                    out.write("P " + encode(data) + "\n")
                    to_server.sendto(data, server)
                    if data.startswith(b"(bye)"):
                        return 0
                else:
                    server = sender  # the per-client port after the first reply
                    out.write("S " + encode(data) + "\n")
                    if player is not None:
                        to_player.sendto(data, player)
    return 0


def replay(args) -> int:
    datagrams = []
    with open(args.recording) as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("S "):
                datagrams.append(decode(line[2:]) + b"\0")
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    command = [args.player, "--host", "127.0.0.1", "--port", str(port)] + args.player_args
    # A learning player loads and saves its weights (and appends its episodes): replayed in a folder
    # it wrote to before, it would start from what it learnt then and decide differently. Unless told
    # otherwise it gets a fresh folder each time, so that a replay repeats.
    scratch = None
    if not any(a == "--weights" or a.startswith("--weights=") for a in args.player_args):
        scratch = tempfile.TemporaryDirectory(prefix="player-replay-weights-")
        command += ["--weights", scratch.name]
    try:
        return play_recording(args, datagrams, sock, command)
    finally:
        if scratch is not None:
            scratch.cleanup()


def play_recording(args, datagrams, sock, command) -> int:
    started = time.monotonic()
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    sent_by_player = []
    peer = None

    def take(timeout):
        nonlocal peer
        ready, _, _ = select.select([sock], [], [], timeout)
        if not ready:
            return None
        data, peer = sock.recvfrom(65536)
        sent_by_player.append(data.rstrip(b"\0"))
        return data

    # The init.
    while take(args.timeout) is None:
        if child.poll() is not None:
            err = child.stderr.read().decode(errors="replace")
            print(f"replay: the player ended before its init: {err}", file=sys.stderr)
            return 1
    cycles = 0
    first_think = None
    for data in datagrams:
        sock.sendto(data, peer)
        if data.startswith(b"(think)"):
            if first_think is None:
                first_think = time.monotonic()
            cycles += 1
            while True:
                reply = take(args.timeout)
                if reply is not None and reply.startswith(b"(bye)"):
                    break  # time over
                if reply is None:
                    print(f"replay: no (done) after think {cycles}", file=sys.stderr)
                    child.kill()
                    return 1
                if b"(done)" in reply:
                    break
    # Time over is in the recording: the player says bye and ends.
    while take(2.0) is not None:
        pass
    child.wait(timeout=30)
    ended = time.monotonic()
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    digest = hashlib.sha256(b"\n".join(sent_by_player)).hexdigest()[:16]
    if args.commands:
        with open(args.commands, "w") as out:
            for d in sent_by_player:
                out.write(encode(d) + "\n")
    per_cycle = 1e6 / max(cycles, 1)
    print(f"cycles {cycles} player_datagrams {len(sent_by_player)} digest {digest}")
    print(f"player_user_us_per_cycle {usage.ru_utime * per_cycle:.1f} player_sys_us_per_cycle "
          f"{usage.ru_stime * per_cycle:.1f} voluntary_switches_per_cycle {usage.ru_nvcsw / max(cycles, 1):.2f}")
    print(f"replay_wall_s {ended - started:.2f} (from the first think {ended - (first_think or started):.2f})")
    err = child.stderr.read().decode(errors="replace")
    if child.returncode != 0:
        print(f"replay: player exit {child.returncode}: {err}", file=sys.stderr)
        return 1
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="mode", required=True)
    r = sub.add_parser("record")
    r.add_argument("--server-host", default="127.0.0.1")
    r.add_argument("--server-port", type=int, required=True)
    r.add_argument("--listen-port", type=int, default=0, help="0: any free port (see --port-file)")
    r.add_argument("--port-file", help="write the listening port here")
    r.add_argument("--out", required=True)
    r.add_argument("--quiet", type=float, default=5.0, help="stop after this many silent seconds")
    p = sub.add_parser("replay")
    p.add_argument("--recording", required=True)
    p.add_argument("--player", required=True)
    p.add_argument("--commands", help="write the player's datagrams here")
    p.add_argument("--timeout", type=float, default=5.0, help="seconds to wait for the player's answer")
    p.add_argument("player_args", nargs="*")
    args = parser.parse_args()
    return record(args) if args.mode == "record" else replay(args)


if __name__ == "__main__":
    sys.exit(main())
