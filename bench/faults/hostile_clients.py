#!/usr/bin/env python3
"""Hostile clients against a soccer server on loopback (bench/faults, tests/faults).

    hostile_clients.py --port P [--seed S] [--random N] [--bogus-inits N] [--big N] [--empty N]
                       [--unconnected-flood PER_BURST --bursts B] [--flood-player TEAM --flood-per-cycle K]
                       [--silent-player TEAM] [--observer TEAM] [--seconds T] [--out FILE]

Every kind is optional; with several, they run interleaved for --seconds (default 10):
  --random N           N datagrams of seeded random bytes (1..600 bytes, some of them text) to the init port
  --bogus-inits N      N malformed or refused (init ...) datagrams (bad versions, names, forms, a third
                       team, a twelfth player); never (reconnect ...), which may replace a player by design
  --big N / --empty N  datagrams of 8 KiB / of 0 bytes
  --unconnected-flood K --bursts B   B bursts of K commands from a socket that never sent init
  --flood-player TEAM --flood-per-cycle K   a connected player of TEAM that sends K commands per
                       sense_body it gets
  --silent-player TEAM  a player of TEAM that connects and never sends again
  --observer TEAM      a connected player that only reads, timing the gaps between its sense_bodies
Prints (and writes to --out) key value lines: what was sent, the replies by kind (error texts counted),
the observer's worst and median gap between sense_bodies in ms. Loopback only.
"""
import argparse
import random
import select
import socket
import sys
import time

BOGUS_INITS = [
    b"(init)", b"(init ", b"(init Alpha", b"(init Alpha (version))", b"(init Alpha (version abc))",
    b"(init Alpha (version 19)", b"(init Alpha (version 1))", b"(init Alpha (version 99))",
    b"(init (version 19))", b"(init Gamma (version 19))", b"(init Alpha (version 19) (goalie))",
    b"(init Alpha (version 19))", b"(init Beta (version 19) (goali))", b"(init A" + b"x" * 200 + b" (version 19))",
    b"(init Al\x01pha (version 19))", b"(init Alpha (version 19)) trailing", b"((init Alpha (version 19)))",
    b"(init Alpha (version 1e400))", b"(init Alpha (version nan))", b"(init Alpha (version -19))",
]


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, required=True)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--random", type=int, default=0)
    p.add_argument("--bogus-inits", type=int, default=0)
    p.add_argument("--big", type=int, default=0)
    p.add_argument("--empty", type=int, default=0)
    p.add_argument("--unconnected-flood", type=int, default=0)
    p.add_argument("--bursts", type=int, default=0)
    p.add_argument("--flood-player")
    p.add_argument("--flood-per-cycle", type=int, default=1000)
    p.add_argument("--silent-player")
    p.add_argument("--observer")
    p.add_argument("--seconds", type=float, default=10.0)
    p.add_argument("--out")
    a = p.parse_args()
    if not a.host.startswith("127."):
        p.error("loopback only (127.0.0.0/8)")
    return a


def random_datagram(rng):
    n = rng.randint(1, 600)
    if rng.random() < 0.5:
        return bytes(rng.getrandbits(8) for _ in range(n))
    alphabet = b"()  abcdefghijklmnopqrstuvwxyz0123456789.-\"_"
    text = bytes(rng.choice(alphabet) for _ in range(n))
    return b"(" + text if rng.random() < 0.5 else text


class Player:
    """A connected client: init to the server's port, then talk to the per-client port of its reply."""

    def __init__(self, host, port, team):
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.bind(("127.0.0.1", 0))
        self.sock.setblocking(False)
        self.peer = None
        self.sock.sendto(b"(init " + team.encode() + b" (version 19))\0", (host, port))
        self.init_reply = b""
        self.sense_times = []

    def read(self, replies):
        while True:
            try:
                data, addr = self.sock.recvfrom(65536)
            except BlockingIOError:
                return
            if data.startswith(b"(init ") or data.startswith(b"(error"):
                self.init_reply = data.rstrip(b"\0")
                if data.startswith(b"(init "):
                    self.peer = addr
                else:
                    replies[data.rstrip(b"\0").decode(errors="replace")] = replies.get(data.rstrip(b"\0").decode(errors="replace"), 0) + 1
            if data.startswith(b"(sense_body"):
                self.sense_times.append(time.monotonic())

    def send(self, text):
        if self.peer:
            self.sock.sendto(text + b"\0", self.peer)


def main():
    a = parse_args()
    rng = random.Random(a.seed)
    target = (a.host, a.port)
    attacker = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    attacker.bind(("127.0.0.1", 0))
    attacker.setblocking(False)
    attacker.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 1 << 22)
    flooder = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    flooder.bind(("127.0.0.1", 0))
    flooder.setblocking(False)
    replies = {}
    sent = {"random": 0, "bogus_inits": 0, "big": 0, "empty": 0, "unconnected_flood": 0, "flood_player": 0}
    players = {}
    for role in ("observer", "flood_player", "silent_player"):
        team = getattr(a, role)
        if team:
            players[role] = Player(a.host, a.port, team)
    # The work to do, spread over the time: (kind, count) queues drained in small slices.
    todo = {"random": a.random, "bogus_inits": a.bogus_inits, "big": a.big, "empty": a.empty,
            "unconnected_flood": a.unconnected_flood * a.bursts}
    total = sum(todo.values())
    start = time.monotonic()
    end = start + a.seconds
    flood_sense_seen = 0

    def send_one(kind):
        try:
            if kind == "random":
                attacker.sendto(random_datagram(rng), target)
            elif kind == "bogus_inits":
                attacker.sendto(rng.choice(BOGUS_INITS) + b"\0", target)
            elif kind == "big":
                attacker.sendto(b"(" + b"x" * (8192 - 2) + b")", target)
            elif kind == "empty":
                attacker.sendto(b"", target)
            else:
                flooder.sendto(b"(dash 100)\0", target)
        except (BlockingIOError, ConnectionRefusedError):
            pass
        sent[kind] += 1

    def drain(sock):
        while True:
            try:
                data, _ = sock.recvfrom(65536)
            except BlockingIOError:
                return
            key = data.rstrip(b"\0").decode(errors="replace")
            if not key.startswith("(error"):
                key = "(other " + key[:20] + ")"
            replies[key] = replies.get(key, 0) + 1

    while time.monotonic() < end:
        now = time.monotonic()
        # Spread the datagrams evenly over the first 80 % of the time.
        due = total if a.seconds <= 0 else int(total * min(1.0, (now - start) / (0.8 * a.seconds)))
        done = sum(sent[k] for k in todo)
        for _ in range(max(0, due - done)):
            kinds = [k for k, n in todo.items() if sent[k] < n]
            if not kinds:
                break
            send_one(rng.choice(kinds))
        drain(attacker)
        drain(flooder)
        for p in players.values():
            p.read(replies)
        fp = players.get("flood_player")
        if fp and len(fp.sense_times) > flood_sense_seen:
            flood_sense_seen = len(fp.sense_times)
            for i in range(a.flood_per_cycle):
                try:
                    fp.send(b"(dash 100)" if i % 2 else b"(turn 30)")
                    sent["flood_player"] += 1
                except BlockingIOError:
                    break
        waiting = [attacker, flooder] + [p.sock for p in players.values()]
        select.select(waiting, [], [], 0.002)
    # Whatever the time did not allow (a slow machine) goes now, so that the counts are always sent.
    for kind, n in todo.items():
        while sent[kind] < n:
            send_one(kind)
            if sent[kind] % 200 == 0:
                drain(attacker)
                drain(flooder)
    drain(attacker)
    drain(flooder)
    lines = [f"sent_{k} {v}" for k, v in sent.items()]
    for role, p in players.items():
        lines.append(f"{role}_init_reply {p.init_reply.decode(errors='replace')[:40]!r}")
    obs = players.get("observer")
    if obs and len(obs.sense_times) > 2:
        gaps = sorted(1000 * (b - a_) for a_, b in zip(obs.sense_times, obs.sense_times[1:]))
        lines.append(f"observer_sense_bodies {len(obs.sense_times)}")
        lines.append(f"observer_gap_ms_median {gaps[len(gaps) // 2]:.1f}")
        lines.append(f"observer_gap_ms_max {gaps[-1]:.1f}")
    for key in sorted(replies):
        lines.append(f"reply {replies[key]} {key}")
    text = "\n".join(lines) + "\n"
    sys.stdout.write(text)
    if a.out:
        with open(a.out, "w") as f:
            f.write(text)


if __name__ == "__main__":
    main()
