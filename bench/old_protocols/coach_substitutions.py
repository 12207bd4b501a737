#!/usr/bin/env python3
"""What an online coach's change_player_type requests are answered, as the UvA Trilearn Base 2003
coach sends them before the kick-off (players 2-4 to type 1, 5-7 to 2, 8-10 to 3, 11 to 4), by a
server with 11 connected players of the coach's team (real-time mode; they only connect).

    coach_substitutions.py [--host 127.0.0.1] [--port 6000] [--coach-port 6002] [--version 9.3]

Prints one line per request and its answer, then what the team's players were told, so that two
servers can be compared (bench/old_protocols, issue 22).
"""
import argparse
import socket
import time

REQUESTS = [(2, 1), (3, 1), (4, 1), (5, 2), (6, 2), (7, 2), (8, 3), (9, 3), (10, 3), (11, 4)]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, default=6000)
    ap.add_argument("--coach-port", type=int, default=6002)
    ap.add_argument("--version", default="9.3")
    a = ap.parse_args()
    players = []
    for i in range(11):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.settimeout(2.0)
        goalie = " (goalie)" if i == 0 else ""
        s.sendto(f"(init UvA_A (version {a.version}){goalie})\0".encode(), (a.host, a.port))
        players.append(s)
    time.sleep(0.5)
    for s in players:
        s.setblocking(False)
        try:
            while s.recv(65536):
                pass
        except BlockingIOError:
            pass
    coach = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    coach.settimeout(0.5)
    coach.sendto(f"(init UvA_A (version {a.version}))\0".encode(), (a.host, a.coach_port))
    addr = None
    try:
        while True:
            _, addr = coach.recvfrom(65536)
    except socket.timeout:
        pass
    for unum, ptype in REQUESTS:
        coach.sendto(f"(change_player_type {unum} {ptype})\0".encode(), addr)
        answer = "<none>"
        try:
            while True:
                text = coach.recv(65536).rstrip(b"\0").decode()
                if text.startswith(("(ok", "(error", "(warning")):
                    answer = text
                    break
        except socket.timeout:
            pass
        print(f"(change_player_type {unum} {ptype}) -> {answer}")
    time.sleep(0.3)
    told = set()
    for s in players:
        try:
            while True:
                text = s.recv(65536).rstrip(b"\0").decode()
                if text.startswith("(change_player_type"):
                    told.add(text)
        except (BlockingIOError, socket.timeout):
            pass
    print("players were told: " + " ".join(sorted(told)))


if __name__ == "__main__":
    main()
