#!/usr/bin/env python3
"""Drives one scripted player and a trainer (and optionally an online coach) through a fixed sequence
of commands on a server in synch mode and records every message they receive, so that two servers
(ours and a real rcssserver 19) can be compared message by message.

  server_probe.py record --out FILE [--host H] [--port 6000] [--coach-port 6001] [--version V]
                         [--olcoach-version W [--olcoach-port 6002]]
  server_probe.py compare A B [--ignore-ports] [--strict]

--version V (7 <= V < 20, default 19) is the protocol version of both the player and the trainer.
--olcoach-version W adds an online coach of version W for the player's team (COACH_STEPS below): it
connects after the player's init, turns its eye on (so it gets see_global and, in synch mode, (think),
which it answers with (done)), asks look/team_names/check_ball, says something before and during
play_on, tries substitutions that the server refuses, sends one command without its NUL, and at the
end, after the trainer set before_kick_off, makes one substitution that the server grants and says
again (the player, which declared its coach-language versions meanwhile, now understands it).
--coach-says-every-phase (with --olcoach-version) lets the coach say something in every phase as
well: started with small server::freeform_wait_period / freeform_send_period, the records show the
server's freeform windows in play_on and its count (say_coach_cnt_max).

--rival (with --olcoach-version) adds a v19 player of a second team ("rival") that connects after the
probe player and stays far away until the steps after STEPS (RIVAL_STEPS): there the trainer puts it
behind the probe player, which has the ball, and it tackles with a foul just after the probe player
dashed, so that the coach's see_global shows the foul and the card (start the server with
server::foul_detect_probability=1 for the card to be certain).

Below 18 the player does not ask for synch see (it would change its see timing): it gets its see
messages on rcssserver's send_step/4 visual ticks, whose place in the server's 300 ms window depends
on the think phase in which the init arrived. `record` prints the see pattern of the first phases and
the window places that give it; two records compare message for message only when they share the
place (record the real server again until they do: our server's window starts with the first player,
so its probe player always connects in place 0).

Start the server with noise off and the trainer allowed, e.g.

  SERVER server::synch_mode=true server::coach_w_referee=true server::player_rand=0 \\
         server::ball_rand=0 server::kick_rand=0 server::wind_rand=0 server::game_logging=false \\
         server::text_logging=false

The script (STEPS below) places the player and the ball with the trainer, then sends a dash, a side
dash, a back dash, turns, a turn_neck, kicks, a view change and a say, one think phase each. The record
is one line per message: think phase, receiver (player or trainer), text. `compare` prints, phase by
phase, which message kinds differ in order and, for messages present in both, the differing fields.
"""
import argparse
import re
import socket
import sys

TEAM = "probe"

# One entry per think phase after the handshake: (trainer commands, player commands).
# The trainer's commands are sent first and their replies awaited, so both servers apply them before
# the player's commands of the same phase.
STEPS = [
    (["(ear on)"], ["(synch_see)"]),
    (["(move (player probe 1) -10 0 0 0 0)", "(move (ball) -5 0 0 0 0)", "(change_mode play_on)"], []),
    ([], ["(dash 100)"]),
    ([], ["(dash 100)"]),
    ([], ["(dash 60 90)"]),
    ([], ["(dash -50)"]),
    ([], ["(turn 60)"]),
    ([], ["(dash 80)"]),
    ([], ["(turn -120)"]),
    ([], ["(turn_neck 40)"]),
    ([], ["(change_view narrow)"]),
    ([], []),
    ([], ["(change_view wide)"]),
    ([], []),
    ([], []),
    (["(move (player probe 1) 0 0 0 0 0)", "(move (ball) 0.6 0 0 0 0)"], ["(kick 100 0)"]),
    ([], []),
    ([], []),
    (["(move (player probe 1) 20 10 90 0 0)", "(move (ball) 20.3 10.5 0 0 0)"], ["(kick 60 -45)"]),
    ([], ["(say hello)"]),
    ([], ["(turn_neck -90)"]),
    ([], ["(change_view normal)"]),
    ([], ["(dash 100 -90)"]),
    ([], []),
    ([], []),
]


# The online coach's commands by step (index into STEPS, sent after the trainer's and before the
# player's). "RAW:" sends the command without its terminating NUL. Its say differs by version: before
# 7 a bare text, from 7 on a freeform message of the coach language.
SAY = "SAY"
COACH_STEPS = {
    0: ["(eye on)", "(team_names)", "(change_player_type 5 2)", "(change_player_type 1 99)", SAY],
    2: [SAY, "(look)"],
    4: ["(check_ball)", "(change_player_type 1 1)"],
    6: ["RAW:(team_names)"],
    8: ["(unknown_thing)"],
    22: ["(eye off)"],
    25: ["(change_player_type 1 1)", "(look)", SAY],
}
# The player's commands added when an online coach takes part: it declares the coach-language
# versions it understands after the coach's first say (which it then heard as unsupported), so
# that it hears the last one.
PLAYER_COACH_STEPS = {2: ["(clang (ver 8 8))"]}
# Appended to STEPS when an online coach takes part: the trainer puts the player in its own half
# (rcssserver moves a player found in the other half at before_kick_off to a random place) and
# stops play, so that the coach's last substitution and say are allowed.
COACH_EXTRA_STEPS = [
    (["(move (player probe 1) -20 0 0 0 0)", "(move (ball) 0 0 0 0 0)", "(change_mode before_kick_off)"], []),
    ([], []),
    ([], []),
]


# --rival: the trainer's move that keeps the rival out of the way during STEPS (added to step 1), and
# the steps appended after STEPS: (trainer commands, probe player's commands, rival's commands).
RIVAL = "rival"
RIVAL_AWAY = f"(move (player {RIVAL} 1) -50 30 0 0 0)"
RIVAL_STEPS = [
    # The rival behind the probe player, which has the ball in front of it, all facing the ball.
    ([f"(move (player {TEAM} 1) 9.3 0 0 0 0)", "(move (ball) 9.95 0 0 0 0)",
      f"(move (player {RIVAL} 1) 8.65 0 0 0 0)", "(change_mode play_on)"], [], []),
    # The victim must have dashed in the cycle before the foul for the referee to show a card.
    ([], ["(dash 20)"], []),
    # rcssserver puts the ball on the fouler's place; a fouler at rest there would then collide with
    # it from no direction at all, which rcssserver settles at random. Running back, it is clear of
    # the ball after the step.
    ([f"(move (player {RIVAL} 1) 8.65 0 0 -0.5 0)"], [], ["(tackle 0 true)"]),
    ([], [], []),
    ([], [], []),
    ([], [], []),
    ([], [], []),
]
# Before the coach's last steps the rival goes back to its own half (at before_kick_off rcssserver
# would put it at a random place in the other one) and out of the probe player's sight.
RIVAL_HOME = f"(move (player {RIVAL} 1) 50 30 0 0 0)"
# The coach's eye is on while the rival steps run (COACH_STEPS turns it off at step 22).
RIVAL_COACH_STEPS = {0: ["(eye on)"]}


def coach_say(version):
    return "(say hello_players)" if float(version) < 7 else '(say (freeform "hello players"))'


class Peer:
    """One UDP client; the server answers from a per-client port, which becomes the peer after init."""

    def __init__(self, host, port, name):
        self.name = name
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        self.sock.settimeout(3.0)
        self.addr = (host, port)

    def send(self, text, terminate=True):
        self.sock.sendto(text.encode() + (b"\0" if terminate else b""), self.addr)

    def receive(self):
        data, addr = self.sock.recvfrom(65536)
        self.addr = addr
        return data.rstrip(b"\0").decode(errors="replace")

    def pending(self):
        """Messages already waiting, without blocking."""
        self.sock.setblocking(False)
        out = []
        try:
            while True:
                out.append(self.receive())
        except BlockingIOError:
            pass
        finally:
            self.sock.settimeout(3.0)
        return out

    def reply_to_init(self):
        """The init reply and what follows it at once (parameters, substitutions so far): everything
        that arrives within 0.3 s of the first message."""
        out = [self.receive()]
        self.sock.settimeout(0.3)
        try:
            while True:
                out.append(self.receive())
        except socket.timeout:
            pass
        finally:
            self.sock.settimeout(3.0)
        return out

    def reply(self):
        """Messages up to and including the answer to a command ((ok ...) or (error ...))."""
        out = []
        while not out or not re.match(r"\((ok|error|warning)", out[-1]):
            out.append(self.receive())
        return out


def see_pattern(lines, phases=4):
    """Per think phase 0..phases-1 of the player: "P" for a see before its sense_body (the visual tick
    before the step), "S" for one after it, "-" for none."""
    out = []
    for p in range(phases):
        seq, seen_body = "", False
        for phase, who, msg in lines:
            if phase != p or who != "player":
                continue
            if kind(msg) == "sense_body":
                seen_body = True
            elif kind(msg) == "see":
                seq += "S" if seen_body else "P"
        out.append(seq or "-")
    return tuple(out)


def expected_patterns(phases=4):
    """The see pattern of a normal-view client that connected in each place (0-2) of rcssserver's
    300 ms window: per phase one tick before the step, then 2, 1, 2 after it by the place; a see on
    every 4th tick since the init (rcssserver's visual_send_interval)."""
    result = {}
    for place in range(3):
        ticks, pattern = 0, []
        for k in range(phases):
            seq = ""
            pos = (place + k) % 3
            for when in ["P"] + ["S"] * (1 if pos == 1 else 2):
                ticks += 1
                if ticks >= 4:
                    ticks = 0
                    seq += when
            pattern.append(seq or "-")
        result[place] = tuple(pattern)
    return result


def steps_for(version):
    """STEPS, without the (synch_see) request for a client below 18."""
    if float(version) >= 18:
        return STEPS
    return [([t for t in trainer], [c for c in player if c != "(synch_see)"]) for trainer, player in STEPS]


def coach_until_think(coach, phase):
    """The coach's messages up to and including its (think)."""
    out = []
    while not out or out[-1] != "(think)":
        try:
            out.append(coach.receive())
        except socket.timeout:
            sys.exit(f"server_probe: the online coach got no (think) for 3 s in phase {phase}")
    return out


def with_rival(steps):
    """STEPS as (trainer, player, rival) steps, the rival kept away from step 1 on, then RIVAL_STEPS."""
    out = [(list(t) + ([RIVAL_AWAY] if k == 1 else []), p, []) for k, (t, p) in enumerate(steps)]
    return out + RIVAL_STEPS


def coach_steps_for(args, plain_steps):
    """COACH_STEPS by step index, moved behind the rival's steps and with a say in every phase when
    those options ask for it."""
    steps = {}
    for k, cmds in COACH_STEPS.items():
        steps[k + (len(RIVAL_STEPS) if args.rival and k >= plain_steps else 0)] = list(cmds)
    if args.rival:
        for k, cmds in RIVAL_COACH_STEPS.items():
            steps.setdefault(plain_steps + k, []).extend(cmds)
    if args.coach_says_every_phase:
        last = plain_steps + (len(RIVAL_STEPS) if args.rival else 0) + len(COACH_EXTRA_STEPS)
        for k in range(last):
            # Not beside a command sent without its NUL: that one's warning would be read as the say's answer.
            if SAY not in steps.get(k, []) and not any(c.startswith("RAW:") for c in steps.get(k, [])):
                steps.setdefault(k, []).append(SAY)
    return steps


def until_think_or_quiet(peer, quiet=1.0):
    """A peer's messages up to its (think), or all that came before it fell quiet for `quiet` s."""
    out = []
    peer.sock.settimeout(quiet)
    try:
        while not out or out[-1] != "(think)":
            out.append(peer.receive())
    except socket.timeout:
        pass
    finally:
        peer.sock.settimeout(3.0)
    return out


def record(args):
    if (args.rival or args.coach_says_every_phase) and not args.olcoach_version:
        sys.exit("server_probe: --rival and --coach-says-every-phase need --olcoach-version")
    plain = steps_for(args.version)
    steps = with_rival(plain) if args.rival else [(t, p, []) for t, p in plain]
    coach = rival = None
    coach_steps = coach_steps_for(args, len(plain))
    if args.olcoach_version:
        steps = steps + [((([RIVAL_HOME] if args.rival and k == 0 else []) + list(t)), p, [])
                         for k, (t, p) in enumerate(COACH_EXTRA_STEPS)]
    lines = []
    player = Peer(args.host, args.port, "player")
    trainer = Peer(args.host, args.coach_port, "trainer")
    trainer.send(f"(init (version {args.version}))")
    lines.append((0, "trainer", trainer.receive()))
    player.send(f"(init {TEAM} (version {args.version}))")
    phase = 0
    step = -1
    coach_eye = False  # the coach's eye was on when the server sent this phase's (think)
    while step < len(steps):
        try:
            msg = player.receive()
        except socket.timeout:
            sys.exit(f"server_probe: no message from the server for 3 s in phase {phase}")
        lines.append((phase, "player", msg))
        if args.olcoach_version and coach is None and msg.startswith("(init "):
            coach = Peer(args.host, args.olcoach_port, "coach")
            coach.send(f"(init {TEAM} (version {args.olcoach_version}))")
            lines += [(phase, "coach", m) for m in coach.reply_to_init()]
            if args.rival:
                rival = Peer(args.host, args.port, RIVAL)
                rival.send(f"(init {RIVAL} (version 19))")
                lines += [(phase, RIVAL, m) for m in rival.reply_to_init()]
        if msg != "(think)":
            continue
        phase += 1
        step += 1
        if step >= len(steps):
            break
        trainer_cmds, player_cmds, rival_cmds = steps[step]
        lines += [(phase, "trainer", m) for m in trainer.pending()]
        if coach:
            got = coach_until_think(coach, phase) if coach_eye else coach.pending()
            lines += [(phase, "coach", m) for m in got]
        rival_thinks = False
        if rival:
            got = until_think_or_quiet(rival)
            rival_thinks = bool(got) and got[-1] == "(think)"
            lines += [(phase, RIVAL, m) for m in got]
        for cmd in trainer_cmds:
            trainer.send(cmd)
            lines += [(phase, "trainer", m) for m in trainer.reply()]
        if coach:
            thinking = coach_eye
            for cmd in coach_steps.get(step, []):
                if cmd == SAY:
                    cmd = coach_say(args.olcoach_version)
                if cmd.startswith("RAW:"):
                    coach.send(cmd[4:], terminate=False)
                    continue
                coach.send(cmd)
                lines += [(phase, "coach", m) for m in coach.reply()]
                if cmd in ("(eye on)", "(eye off)"):
                    coach_eye = cmd == "(eye on)"
        if coach:
            player_cmds = player_cmds + PLAYER_COACH_STEPS.get(step, [])
        for cmd in player_cmds:
            player.send(cmd)
        player.send("(done)")
        if rival:
            for cmd in rival_cmds:
                rival.send(cmd)
            if rival_thinks:
                rival.send("(done)")
        if coach and thinking:
            coach.send("(done)")
    player.send("(bye)")
    if rival:
        rival.send("(bye)")
    if coach:
        coach.send("(bye)")
    with open(args.out, "w") as out:
        for phase, who, msg in lines:
            # A few replies end in a newline (e.g. (ok team_names ...)): written as \\n.
            out.write(f"{phase}\t{who}\t{msg.replace(chr(10), chr(92) + 'n')}\n")
    print(f"server_probe: {len(lines)} messages in {phase} think phases written to {args.out}")
    if float(args.version) < 18:
        pattern = see_pattern(lines)
        places = [p for p, e in expected_patterns().items() if e == pattern]
        print(f"server_probe: see pattern of phases 0-3: {' '.join(pattern)};"
              f" connected in window place {' or '.join(map(str, places)) or '?'}")


def kind(msg):
    """The message kind: its head, and for a hear also its third word (a player hears (hear TIME SENDER ...))."""
    m = re.match(r"\((\w+)", msg)
    head = m.group(1) if m else msg[:20]
    if head == "hear":
        parts = msg.split()
        return "hear " + (parts[2] if len(parts) > 2 else "")
    return head


def load(path):
    phases = {}
    with open(path) as f:
        for line in f:
            phase, who, msg = line.rstrip("\n").split("\t", 2)
            phases.setdefault(int(phase), []).append((who, msg))
    return phases


def tokens(msg):
    return re.findall(r"[()]|[^\s()]+", msg)


def field_diff(a, b, limit=6):
    ta, tb = tokens(a), tokens(b)
    if len(ta) != len(tb):
        return f"different structure ({len(ta)} vs {len(tb)} tokens)"
    diffs = [(i, x, y) for i, (x, y) in enumerate(zip(ta, tb)) if x != y]
    shown = []
    for i, x, y in diffs[:limit]:
        context = " ".join(ta[max(0, i - 4):i])
        shown.append(f"...{context} [{x} | {y}]")
    more = f" (+{len(diffs) - limit} more)" if len(diffs) > limit else ""
    return "; ".join(shown) + more


def see_objects(msg):
    """{object name: [numbers...]} of a see message."""
    return {m.group(1): m.group(2).split() for m in re.finditer(r"\(\(([^)]*)\)\s*([^()]*)\)", msg)}


def see_diff(a, b):
    """Differences between two see messages, object by object. A flag or ball with its change fields
    (distance and direction change) on one side only is a random draw of both servers (the fade
    probability between *_chg_far_length and *_chg_too_far_length), counted but not a difference."""
    oa, ob = see_objects(a), see_objects(b)
    out, draws = [], 0
    for name in sorted(set(oa) | set(ob)):
        va, vb = oa.get(name), ob.get(name)
        if va == vb:
            continue
        if va is None or vb is None:
            out.append(f"({name}) only in {'B' if va is None else 'A'}")
        elif va[:2] != vb[:2]:
            out.append(f"({name}) {' '.join(va)} | {' '.join(vb)}")
        elif len(va) != len(vb) and name.startswith(("f ", "g ", "b")) and min(len(va), len(vb)) == 2:
            draws += 1
        else:
            out.append(f"({name}) {' '.join(va)} | {' '.join(vb)}")
    return out, draws


PORT_ENTRIES = re.compile(r"\((port|coach_port|olcoach_port) \d+\)")


def compare(args):
    a, b = load(args.a), load(args.b)
    if args.ignore_ports:
        # The server's own ports, when one server ran on other ports than the record's.
        for phases in (a, b):
            for msgs in phases.values():
                msgs[:] = [(who, PORT_ENTRIES.sub(r"(\1 PORT)", msg)) for who, msg in msgs]
    # What the trainer and the online coach hear of the player's say travels on their own sockets
    # while the player thinks: which phase's pending read catches it is a matter of timing, so these
    # are compared in order, apart from the phases. The same holds for everything else the trainer
    # hears (the referee, a coach's freeform): its pending read at the start of a phase races with
    # the server's sending, e.g. of a foul that rcssserver calls as the tackle arrives.
    def take_says(phases, receiver):
        out = []
        for p in sorted(phases):
            keep = []
            for who, msg in phases[p]:
                heard = receiver == "trainer" and msg.startswith("(hear ")
                if who == receiver and (kind(msg) in ("hear (p", "hear (player") or heard):
                    out.append(msg)
                else:
                    keep.append((who, msg))
            phases[p] = keep
        return out
    same = different = draws = kinds_differ = 0
    for receiver in ("trainer", "coach"):
        says_a, says_b = take_says(a, receiver), take_says(b, receiver)
        if says_a != says_b:
            different += 1
            print(f"what the {receiver} hears (the coach: of the player's say) differs:\n  A: {says_a}\n  B: {says_b}")
        else:
            same += len(says_a)
    for phase in sorted(set(a) | set(b)):
        ma, mb = a.get(phase, []), b.get(phase, [])
        ka = [f"{who}:{kind(msg)}" for who, msg in ma]
        kb = [f"{who}:{kind(msg)}" for who, msg in mb]
        if ka != kb:
            kinds_differ += 1
            print(f"phase {phase}: message kinds differ\n  A: {' '.join(ka)}\n  B: {' '.join(kb)}")
        used = set()
        for who, msg in ma:
            match = next((j for j, (w2, m2) in enumerate(mb)
                          if j not in used and w2 == who and kind(m2) == kind(msg)), None)
            if match is None:
                continue
            used.add(match)
            other = mb[match][1]
            if other == msg:
                same += 1
                continue
            if kind(msg) == "see":
                diffs, n = see_diff(msg, other)
                draws += n
                if not diffs:
                    same += 1
                    continue
                different += 1
                print(f"phase {phase} {who} see: " + "; ".join(diffs))
                continue
            different += 1
            if kind(msg) in args.ignore:
                continue
            print(f"phase {phase} {who} {kind(msg)}: {field_diff(msg, other)}")
    print(f"server_probe: {same} messages equal, {different} differ"
          f" ({draws} change fields present on one side only: random draws)")
    if args.strict and (different or kinds_differ):
        sys.exit(1)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)
    rec = sub.add_parser("record")
    rec.add_argument("--out", required=True)
    rec.add_argument("--host", default="127.0.0.1")
    rec.add_argument("--port", type=int, default=6000)
    rec.add_argument("--coach-port", type=int, default=6001)
    rec.add_argument("--version", default="19", help="protocol version of both clients (7 <= V < 20)")
    rec.add_argument("--olcoach-version", default=None, help="add an online coach of this protocol version")
    rec.add_argument("--olcoach-port", type=int, default=6002)
    rec.add_argument("--coach-says-every-phase", action="store_true",
                     help="the online coach also says something in every phase (freeform windows)")
    rec.add_argument("--rival", action="store_true",
                     help="a player of a second team fouls the probe player after STEPS (see_global flags)")
    cmp_ = sub.add_parser("compare")
    cmp_.add_argument("a")
    cmp_.add_argument("b")
    cmp_.add_argument("--ignore", nargs="*", default=[], help="message kinds whose field differences are not printed")
    cmp_.add_argument("--ignore-ports", action="store_true",
                      help="ignore the port, coach_port and olcoach_port entries of server_param")
    cmp_.add_argument("--strict", action="store_true", help="exit 1 when any message or phase differs")
    args = parser.parse_args()
    record(args) if args.command == "record" else compare(args)


if __name__ == "__main__":
    main()
