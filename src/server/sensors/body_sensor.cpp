#include "server/sensors/body_sensor.h"

#include <cmath>
#include <numbers>

#include "common/geom/angle.h"

namespace pg::server {
namespace {

double quantize(double v, double q) { return std::rint(v / q) * q; }

// rcssserver keeps the body and neck angles in radians and prints sense_body angles as
// (int)(rad * 180/pi), truncating towards zero. Our state holds degrees, so a value such as 30 makes
// the same round trip (30 deg -> 0.5235987... rad -> 29.999999... -> 29) to print the same integer.
constexpr double kRadPerDegree = std::numbers::pi / 180.0;
constexpr double kDegreePerRad = 180.0 / std::numbers::pi;
double toRad(double deg) { return deg * kRadPerDegree; }
int truncatedDegFromRad(double rad) { return static_cast<int>(rad * kDegreePerRad); }

// rcssserver's normalize_angle: into [-pi, pi].
double normalizeRad(double rad) {
  if (std::abs(rad) > 2.0 * std::numbers::pi) rad = std::fmod(rad, 2.0 * std::numbers::pi);
  if (rad < -std::numbers::pi) rad += 2.0 * std::numbers::pi;
  if (rad > std::numbers::pi) rad -= 2.0 * std::numbers::pi;
  return rad;
}

const char* widthName(ViewWidth w) {
  switch (w) {
    case ViewWidth::Narrow: return "narrow";
    case ViewWidth::Wide: return "wide";
    case ViewWidth::Normal: break;
  }
  return "normal";
}

void putArm(const PlayerState& p, const ServerParam& sp, MessageBuffer& out) {
  double dist = 0.0;
  int dir = 0;
  if (p.arm.pointing(sp.point_to_duration)) {
    const Vec2 rel = p.arm.target - p.pos;
    dist = quantize(rel.norm(), 0.1);
    const double head = p.body_committed + p.neck_committed;
    dir = static_cast<int>(quantize(normalizeDeg(std::atan2(rel.y(), rel.x()) * kDegPerRad - head), 0.1));
  }
  out.put(" (arm (movable ").putInt(p.arm.movableIn(sp.point_to_ban)).put(") (expires ").putInt(p.arm.expiresIn(sp.point_to_duration));
  out.put(") (target ").putNumber(dist).put(' ').putInt(dir).put(") (count ").putInt(p.counters.pointto).put("))");
}

}  // namespace

void buildSenseBody(const WorldState& world, const ServerParam& sp, PlayerId id, MessageBuffer& out) {
  const PlayerState& p = world.player(id);
  const bool v18 = p.version >= 18.0;
  out.put("(sense_body ").putInt(world.game.time);
  out.put(" (view_mode ").put(p.view_high ? "high " : "low ").put(widthName(p.view_width)).put(')');
  out.put(" (stamina ").putNumber(p.stamina).put(' ').putNumber(p.effort).put(' ').putNumber(p.capacity).put(')');
  const double speed = quantize(p.vel.norm(), 0.01);
  const double vel_dir = (p.vel.x() == 0.0 && p.vel.y() == 0.0) ? 0.0 : std::atan2(p.vel.y(), p.vel.x());
  out.put(" (speed ").putNumber(speed).put(' ')
      .putInt(truncatedDegFromRad(normalizeRad(vel_dir - toRad(p.body_committed) - toRad(p.neck_committed)))).put(')');
  out.put(" (head_angle ").putInt(truncatedDegFromRad(toRad(p.neck_committed))).put(')');
  const CommandCounters& c = p.counters;
  out.put(" (kick ").putInt(c.kick).put(") (dash ").putInt(c.dash).put(") (turn ").putInt(c.turn);
  out.put(") (say ").putInt(c.say).put(") (turn_neck ").putInt(c.turn_neck).put(") (catch ").putInt(c.catch_);
  out.put(") (move ").putInt(c.move).put(") (change_view ").putInt(c.change_view).put(')');
  if (v18) out.put(" (change_focus ").putInt(c.change_focus).put(')');
  putArm(p, sp, out);
  out.put(" (focus (target ");
  if (p.attention) out.put(sideChar(p.attention->side)).put(' ').putInt(p.attention->unum);
  else out.put("none");
  out.put(") (count ").putInt(c.attentionto).put("))");
  out.put(" (tackle (expires ").putInt(p.tackle_cycles).put(") (count ").putInt(c.tackle).put("))");
  out.put(" (collision");
  const bool any = p.flags.ball_collision || p.flags.player_collision || p.flags.post_collision;
  if (p.flags.ball_collision) out.put(" (ball)");
  if (p.flags.player_collision) out.put(" (player)");
  if (p.flags.post_collision) out.put(" (post)");
  if (!any) out.put(" none");
  out.put(')');
  out.put(" (foul (charged ").putInt(p.foul_charged_cycles).put(") (card ");
  out.put(p.card == Card::Red ? "red" : p.card == Card::Yellow ? "yellow" : "none").put("))");
  if (v18) out.put(" (focus_point ").putNumber(p.focus_dist).put(' ').putNumber(p.focus_dir).put(')');
  out.put(')');
}

void buildFullstate(const WorldState& world, const ServerParam& sp, PlayerId id, MessageBuffer& out) {
  const PlayerState& me = world.player(id);
  const GameState& g = world.game;
  out.put("(fullstate ").putInt(g.time);
  out.put(" (pmode ");
  if (world.ball_holder) out.put(world.ball_holder->side == Side::Left ? "goalie_catch_ball_l" : "goalie_catch_ball_r");
  else out.put(toString(g.play_mode));
  out.put(')');
  out.put(" (vmode ").put(me.view_high ? "high " : "low ").put(widthName(me.view_width)).put(')');
  const CommandCounters& c = me.counters;
  out.put(" (count ").putInt(c.kick).spaceInt(c.dash).spaceInt(c.turn).spaceInt(c.catch_).spaceInt(c.move);
  out.spaceInt(c.turn_neck).spaceInt(c.change_view).spaceInt(c.say);
  if (me.version >= 18.0) out.spaceInt(c.change_focus);
  out.put(')');
  putArm(me, sp, out);
  const int own = sideIndex(id.side);
  out.put(" (score ").putInt(g.score[static_cast<std::size_t>(own)]).spaceInt(g.score[static_cast<std::size_t>(1 - own)]).put(')');
  out.put(" ((b)").spaceNumber(world.ball.pos.x()).spaceNumber(world.ball.pos.y());
  out.spaceNumber(world.ball.vel.x()).spaceNumber(world.ball.vel.y()).put(')');
  for (const PlayerState& p : world.players) {
    if (!p.enabled) continue;
    out.put(" ((p ").put(sideChar(p.id.side)).put(' ').putInt(p.id.unum);
    if (p.goalie) out.put(" g");
    out.spaceInt(p.type).put(')');
    out.spaceNumber(p.pos.x()).spaceNumber(p.pos.y()).spaceNumber(p.vel.x()).spaceNumber(p.vel.y());
    out.spaceNumber(p.body_committed).spaceNumber(p.neck_committed);
    if (p.arm.pointing(sp.point_to_duration)) {
      const Vec2 rel = p.arm.target - p.pos;
      out.spaceNumber(rel.norm()).spaceNumber(normalizeDeg(std::atan2(rel.y(), rel.x()) * kDegPerRad));
    }
    if (me.version >= 18.0) out.put(" (focus_point ").putNumber(p.focus_dist).put(' ').putNumber(p.focus_dir).put(')');
    out.put(" (stamina ").putNumber(p.stamina).put(' ').putNumber(p.effort).put(' ').putNumber(p.recovery);
    out.put(' ').putNumber(p.capacity).put(')');
    if (p.tackling()) out.put(" t");
    else if (p.kickedLastCycle()) out.put(" k");
    else if (p.foul_charged_cycles > 0) out.put(" f");
    if (p.card == Card::Red) out.put(" r");
    else if (p.card == Card::Yellow) out.put(" y");
    out.put(')');
  }
  out.put(')');
}

}  // namespace pg::server
