#include "server/log/show_frame.h"

#include <cmath>

#include "common/sexp/sexp_reader.h"
#include "server/sensors/visual_sensor.h"

namespace pg::server {
namespace {

double round4(double v) { return std::rint(v * 10000.0) / 10000.0; }
double round3(double v) { return std::rint(v * 1000.0) / 1000.0; }

unsigned stateMask(const PlayerState& p) {
  using namespace player_state_bits;
  if (!p.enabled) return 0;
  unsigned s = kStand;
  const CycleFlags& f = p.flags;
  if (f.kick) s |= kKick;
  if (f.kick_fault) s |= kKickFault;
  if (p.goalie) s |= kGoalie;
  if (f.catch_) s |= kCatch;
  if (f.catch_fault) s |= kCatchFault;
  if (f.ball_collision) s |= kBallCollide;
  if (f.player_collision) s |= kPlayerCollide;
  if (f.tackle) s |= kTackle;
  if (f.tackle_fault) s |= kTackleFault;
  if (f.back_pass) s |= kBackPass;
  if (f.free_kick_fault) s |= kFreeKickFault;
  if (f.post_collision) s |= kPostCollide;
  if (f.foul_charged || p.foul_charged_cycles > 0) s |= kFoulCharged;
  if (p.card == Card::Yellow) s |= kYellowCard;
  if (p.card == Card::Red) s |= kRedCard;
  return s;
}

void putHex(unsigned v, MessageBuffer& out) {
  if (v == 0) {
    out.put('0');
    return;
  }
  char buf[16];
  int n = 0;
  while (v) {
    buf[n++] = "0123456789abcdef"[v & 0xF];
    v >>= 4;
  }
  out.put("0x");
  while (n) out.put(buf[--n]);
}

}  // namespace

ShowFrame frameFromWorld(const WorldState& world, const ServerParam& sp) {
  ShowFrame f;
  f.time = world.game.time;
  f.bx = round4(world.ball.pos.x());
  f.by = round4(world.ball.pos.y());
  f.bvx = round4(world.ball.vel.x());
  f.bvy = round4(world.ball.vel.y());
  for (std::size_t i = 0; i < world.players.size(); ++i) {
    const PlayerState& p = world.players[i];
    ShowPlayer& s = f.players[i];
    const PlayerId id = PlayerId::fromIndex(static_cast<int>(i));
    s.side = id.side;
    s.unum = id.unum;
    s.type = p.type;
    s.state = stateMask(p);
    s.x = round4(p.pos.x());
    s.y = round4(p.pos.y());
    s.vx = round4(p.vel.x());
    s.vy = round4(p.vel.y());
    s.body = round3(p.body_committed);
    s.neck = round3(p.neck_committed);
    if (p.enabled && p.arm.pointing(sp.point_to_duration))
      s.arm = std::array<double, 2>{round4(p.arm.target.x()), round4(p.arm.target.y())};
    s.view_high = p.view_high;
    s.view_angle = viewAngleDeg(p, sp);
    s.focus_dist = round4(p.focus_dist);
    s.focus_dir = round3(p.focus_dir);
    s.stamina = p.stamina;  // the real server prints these unrounded
    s.effort = p.effort;
    s.recovery = p.recovery;
    s.capacity = p.capacity;
    if (p.attention) s.focus = std::pair{p.attention->side, p.attention->unum};
    const CommandCounters& c = p.counters;
    s.counts = {c.kick, c.dash, c.turn, c.catch_, c.move, c.turn_neck, c.change_view, c.say, c.tackle, c.pointto,
                c.attentionto, c.change_focus};
  }
  return f;
}

void formatShow(const ShowFrame& frame, int log_version, MessageBuffer& out) {
  const bool v6 = log_version >= 6;
  out.put("(show ").putInt(frame.time).put(" ((b)").spaceNumber(frame.bx).spaceNumber(frame.by);
  out.spaceNumber(frame.bvx).spaceNumber(frame.bvy).put(')');
  for (const ShowPlayer& p : frame.players) {
    out.put(" ((").put(sideChar(p.side)).put(' ').putInt(p.unum).put(')').spaceInt(p.type).put(' ');
    putHex(p.state, out);
    out.spaceNumber(p.x).spaceNumber(p.y).spaceNumber(p.vx).spaceNumber(p.vy).spaceNumber(p.body).spaceNumber(p.neck);
    if (p.arm) out.spaceNumber((*p.arm)[0]).spaceNumber((*p.arm)[1]);
    out.put(" (v ").put(p.view_high ? 'h' : 'l').spaceNumber(p.view_angle).put(')');
    if (v6) out.put(" (fp ").putNumber(p.focus_dist).spaceNumber(p.focus_dir).put(')');
    out.put(" (s ").putNumber(p.stamina).spaceNumber(p.effort).spaceNumber(p.recovery).spaceNumber(p.capacity).put(')');
    if (p.focus) out.put(" (f ").put(sideChar(p.focus->first)).spaceInt(p.focus->second).put(')');
    out.put(" (c");
    const int n = v6 ? 12 : 11;
    for (int i = 0; i < n; ++i) out.spaceInt(p.counts[static_cast<std::size_t>(i)]);
    out.put("))");
  }
  out.put(')');
}

namespace {

bool fail(std::string* error, const std::string& what) {
  if (error) *error = what;
  return false;
}

bool num(sexp::Node n, double& v) {
  const auto d = n.toDouble();
  if (!d) return false;
  v = *d;
  return true;
}

bool readPlayer(sexp::Node node, ShowPlayer& p, std::string* error) {
  sexp::Node it = node.first();
  if (!it.isList() || it.size() != 2) return fail(error, "player id");
  const std::string_view side = it.child(0).text();
  const auto side_value = side.size() == 1 ? sideFromChar(side[0]) : std::nullopt;
  const auto unum = it.child(1).toInt();
  if (!side_value || !unum) return fail(error, "player id");
  p.side = *side_value;
  p.unum = static_cast<int>(*unum);
  it = it.next();
  const auto type = it.toInt();
  if (!type) return fail(error, "player type");
  p.type = static_cast<int>(*type);
  it = it.next();
  const std::string_view state = it.text();
  if (state == "0") p.state = 0;
  else if (state.size() > 2 && state.substr(0, 2) == "0x") p.state = static_cast<unsigned>(std::stoul(std::string(state.substr(2)), nullptr, 16));
  else return fail(error, "player state");
  double values[8];
  int count = 0;
  for (it = it.next(); it.valid() && !it.isList(); it = it.next()) {
    if (count == 8 || !num(it, values[count])) return fail(error, "player numbers");
    ++count;
  }
  if (count != 6 && count != 8) return fail(error, "player numbers");
  p.x = values[0], p.y = values[1], p.vx = values[2], p.vy = values[3], p.body = values[4], p.neck = values[5];
  if (count == 8) p.arm = std::array<double, 2>{values[6], values[7]};
  for (; it.valid(); it = it.next()) {
    const std::string_view head = it.head();
    if (head == "v") {
      p.view_high = it.child(1).text() == "h";
      if (!num(it.child(2), p.view_angle)) return fail(error, "view");
    } else if (head == "fp") {
      if (!num(it.child(1), p.focus_dist) || !num(it.child(2), p.focus_dir)) return fail(error, "fp");
    } else if (head == "s") {
      if (!num(it.child(1), p.stamina) || !num(it.child(2), p.effort) || !num(it.child(3), p.recovery) ||
          !num(it.child(4), p.capacity))
        return fail(error, "stamina");
    } else if (head == "f") {
      const auto fs = it.child(1).text();
      const auto fu = it.child(2).toInt();
      if (fs.size() != 1 || !sideFromChar(fs[0]) || !fu) return fail(error, "focus");
      p.focus = std::pair{*sideFromChar(fs[0]), static_cast<int>(*fu)};
    } else if (head == "c") {
      if (it.size() > 13) return fail(error, "counts");
      for (std::size_t i = 1; i < it.size(); ++i) {
        const auto c = it.child(i).toInt();
        if (!c) return fail(error, "counts");
        p.counts[i - 1] = static_cast<int>(*c);
      }
    } else {
      return fail(error, "unknown player field");
    }
  }
  return true;
}

std::optional<ShowFrame> bad(std::string* error, const char* what) {
  fail(error, what);
  return std::nullopt;
}

}  // namespace

std::optional<ShowFrame> parseShow(std::string_view line, std::string* error) {
  sexp::Document doc;
  if (const auto e = doc.parse(line)) {
    if (error) *error = std::string(e->reason) + " at " + std::to_string(e->position);
    return std::nullopt;
  }
  const sexp::Node show = doc.top();
  if (show.head() != "show") return bad(error, "not a show");
  ShowFrame f;
  const auto time = show.child(1).toInt();
  if (!time) return bad(error, "time");
  f.time = static_cast<int>(*time);
  const sexp::Node ball = show.child(2);
  if (ball.size() != 5 || !num(ball.child(1), f.bx) || !num(ball.child(2), f.by) || !num(ball.child(3), f.bvx) ||
      !num(ball.child(4), f.bvy))
    return bad(error, "ball");
  std::size_t count = 0;
  for (sexp::Node p = ball.next(); p.valid(); p = p.next()) {
    if (count == f.players.size()) return bad(error, "too many players");
    if (!readPlayer(p, f.players[count], error)) return std::nullopt;
    ++count;
  }
  if (count != f.players.size()) return bad(error, "expected 22 players");
  return f;
}

}  // namespace pg::server
