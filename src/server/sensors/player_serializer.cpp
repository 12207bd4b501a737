#include "server/sensors/player_serializer.h"

#include <cmath>
#include <numbers>
#include <numeric>

#include "common/geom/angle.h"
#include "common/params/param_io.h"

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

// ---------------------------------------------------------------- version 7 parameter messages
// Version 7 clients get the values alone, in a fixed order. Names are our parameter table's; a few
// entries are derived values, and the seven quantise steps of an unbuilt rcssserver option are -1.

template <class Owner>
void putPositional(const Owner& owner, const ParamTable<Owner>& table, std::string_view name, std::string& out) {
  out += ' ';
  if (const auto* f = table.find(name)) out += formatParam(owner, *f);
  else out += "0";
}

void putValue(double v, std::string& out) {
  MessageBuffer b;
  b.putNumber(v);
  out += ' ';
  out += b.view();
}

int lcmStep(const ServerParam& sp) {
  int l = std::lcm(sp.simulator_step, sp.send_step);
  l = std::lcm(l, sp.recv_step);
  l = std::lcm(l, sp.sense_body_step);
  l = std::lcm(l, sp.send_vi_step);
  l = std::lcm(l, std::max(sp.synch_see_offset, 1));
  return std::lcm(l, sp.synch_mode ? sp.synch_offset : 1);
}

std::string serverParamV7(const ServerParam& sp) {
  static constexpr std::string_view kFirst[] = {
      "goal_width", "inertia_moment", "player_size", "player_decay", "player_rand", "player_weight",
      "player_speed_max", "player_accel_max", "stamina_max", "stamina_inc_max", "recover_init",
      "recover_dec_thr", "recover_min", "recover_dec", "effort_init", "effort_dec_thr", "effort_min",
      "effort_dec", "effort_inc_thr", "effort_inc", "kick_rand", "team_actuator_noise", "prand_factor_l",
      "prand_factor_r", "kick_rand_factor_l", "kick_rand_factor_r", "ball_size", "ball_decay", "ball_rand",
      "ball_weight", "ball_speed_max", "ball_accel_max", "dash_power_rate", "kick_power_rate", "kickable_margin",
      "control_radius"};
  static constexpr std::string_view kSecond[] = {
      "maxpower", "minpower", "maxmoment", "minmoment", "maxneckmoment", "minneckmoment", "maxneckang",
      "minneckang", "visible_angle", "visible_distance", "wind_dir", "wind_force", "wind_ang", "wind_rand"};
  static constexpr std::string_view kThird[] = {
      "catchable_area_l", "catchable_area_w", "catch_probability", "goalie_max_moves", "ckick_margin",
      "offside_active_area_size", "wind_none", "wind_random", "say_coach_cnt_max", "say_coach_msg_size",
      "clang_win_size", "clang_define_win", "clang_meta_win", "clang_advice_win", "clang_info_win",
      "clang_mess_delay", "clang_mess_per_cycle"};
  static constexpr std::string_view kFourth[] = {"simulator_step", "send_step", "recv_step", "sense_body_step"};
  static constexpr std::string_view kFifth[] = {
      "say_msg_size", "hear_max", "hear_inc", "hear_decay", "catch_ban_cycle", "slow_down_factor", "use_offside",
      "forbid_kick_off_offside", "offside_kick_margin", "audio_cut_dist", "quantize_step", "quantize_step_l"};
  static constexpr std::string_view kLast[] = {"coach", "coach_w_referee", "old_coach_hear", "send_vi_step",
                                               "start_goal_l", "start_goal_r", "fullstate_l", "fullstate_r",
                                               "drop_ball_time"};
  const auto& t = serverParamTable();
  std::string out = "(server_param";
  for (auto n : kFirst) putPositional(sp, t, n, out);
  putValue(sp.control_radius - sp.player_size, out);  // control_radius_width
  for (auto n : kSecond) putPositional(sp, t, n, out);
  putValue(sp.player_size + sp.kickable_margin + sp.ball_size, out);  // kickable_area
  for (auto n : kThird) putPositional(sp, t, n, out);
  // half_time in cycles, as rcssserver keeps it internally
  out += ' ' + std::to_string(static_cast<int>(sp.half_time * (1000.0 / sp.simulator_step) + 0.5));
  for (auto n : kFourth) putPositional(sp, t, n, out);
  out += ' ' + std::to_string(lcmStep(sp));
  for (auto n : kFifth) putPositional(sp, t, n, out);
  for (int i = 0; i < 7; ++i) out += " -1";
  for (auto n : kLast) putPositional(sp, t, n, out);
  out += ')';
  return out;
}

std::string playerParamV7(const PlayerParam& pp) {
  static constexpr std::string_view kNames[] = {
      "player_types", "subs_max", "pt_max", "player_speed_max_delta_min", "player_speed_max_delta_max",
      "stamina_inc_max_delta_factor", "player_decay_delta_min", "player_decay_delta_max",
      "inertia_moment_delta_factor", "dash_power_rate_delta_min", "dash_power_rate_delta_max",
      "player_size_delta_factor", "kickable_margin_delta_min", "kickable_margin_delta_max",
      "kick_rand_delta_factor", "extra_stamina_delta_min", "extra_stamina_delta_max", "effort_max_delta_factor",
      "effort_min_delta_factor"};
  std::string out = "(player_param";
  for (auto n : kNames) putPositional(pp, playerParamTable(), n, out);
  out += ')';
  return out;
}

// Version 7: the id and the eleven values of the first heterogeneous model.
std::string playerTypeV7(const PlayerType& type) {
  std::string out = "(player_type " + std::to_string(type.id);
  for (const auto& f : playerTypeTable().fields())
    if (f.since_version <= 8) out += ' ' + formatParam(type, f);
  out += ')';
  return out;
}

// ---------------------------------------------------------------- the families

class SerializerV7 : public PlayerSerializer {
 public:
  int family() const override { return 7; }
  std::string serverParam(const ServerParam& sp, int) const override { return serverParamV7(sp); }
  std::string playerParam(const PlayerParam& pp, int) const override { return playerParamV7(pp); }
  std::string playerType(const PlayerType& type, int) const override { return playerTypeV7(type); }
  void playerHear(int time, int dir, bool, int, std::string_view text, MessageBuffer& out) const override {
    out.put("(hear ").putInt(time).put(' ').putInt(dir).put(" \"").put(text).put("\")");
  }
  void fullstate(const WorldState& world, const ServerParam& sp, const PlayerState& me,
                 MessageBuffer& out) const override;
};

// rcssserver's full state of versions 5-7 (FullStateSenderPlayerV5 with the v1 serializer): no counts
// and no arm, the ball as (ball ...), players as (l_UNUM ...) without goalie mark or type, and the
// values quantised: positions, velocities and angles to 0.001 (a float step), stamina to an integer,
// effort and recovery to 0.0001. Its score has rcssserver's slip: with a left team the first figure
// is the right team's goals and the second always 0.
void SerializerV7::fullstate(const WorldState& world, const ServerParam&, const PlayerState& me,
                             MessageBuffer& out) const {
  const double step = static_cast<double>(0.001f);
  const GameState& g = world.game;
  out.put("(fullstate ").putInt(g.time);
  out.put(" (pmode ");
  if (world.ball_holder) out.put(world.ball_holder->side == Side::Left ? "goalie_catch_ball_l" : "goalie_catch_ball_r");
  else out.put(toString(g.play_mode));
  out.put(')');
  out.put(" (vmode ").put(me.view_high ? "high " : "low ").put(widthName(me.view_width)).put(')');
  const int first = g.team_names[0].empty() ? 0 : g.score[1];
  out.put(" (score ").putInt(first).put(" 0)");
  out.put(" (ball").spaceNumber(quantize(world.ball.pos.x(), step)).spaceNumber(quantize(world.ball.pos.y(), step));
  out.spaceNumber(quantize(world.ball.vel.x(), step)).spaceNumber(quantize(world.ball.vel.y(), step)).put(')');
  for (const PlayerState& p : world.players) {
    if (!p.enabled) continue;
    out.put(" (").put(sideChar(p.id.side)).put('_').putInt(p.id.unum);
    out.spaceNumber(quantize(p.pos.x(), step)).spaceNumber(quantize(p.pos.y(), step));
    out.spaceNumber(quantize(p.vel.x(), step)).spaceNumber(quantize(p.vel.y(), step));
    out.spaceNumber(quantize(p.body_committed, step)).spaceNumber(quantize(p.neck_committed, step));
    out.spaceInt(static_cast<int>(p.stamina)).spaceNumber(quantize(p.effort, 0.0001));
    out.spaceNumber(quantize(p.recovery, 0.0001)).put(')');
  }
  out.put(')');
}

class SerializerV8 : public SerializerV7 {
 public:
  int family() const override { return 8; }
  std::string serverParam(const ServerParam& sp, int version) const override {
    return PlayerSerializer::serverParam(sp, version);
  }
  std::string playerParam(const PlayerParam& pp, int version) const override {
    return PlayerSerializer::playerParam(pp, version);
  }
  std::string playerType(const PlayerType& type, int version) const override {
    return PlayerSerializer::playerType(type, version);
  }
  void playerHear(int time, int dir, bool teammate, int unum, std::string_view text,
                  MessageBuffer& out) const override {
    PlayerSerializer::playerHear(time, dir, teammate, unum, text, out);
  }
  bool seesPointing() const override { return true; }
  void seenPlayerState(const PlayerState& other, MessageBuffer& out) const override {
    if (other.tackling()) out.put(" t");
  }
  void fullstate(const WorldState& world, const ServerParam& sp, const PlayerState& me,
                 MessageBuffer& out) const override {
    PlayerSerializer::fullstate(world, sp, me, out);
  }

 protected:
  void senseBodyData(const WorldState& world, const ServerParam& sp, const PlayerState& p,
                     MessageBuffer& out) const override {
    SerializerV7::senseBodyData(world, sp, p, out);
    putArm(p, sp, out);
    out.put(" (focus (target ");
    if (p.attention) out.put(sideChar(p.attention->side)).put(' ').putInt(p.attention->unum);
    else out.put("none");
    out.put(") (count ").putInt(p.counters.attentionto).put("))");
    out.put(" (tackle (expires ").putInt(p.tackle_cycles).put(") (count ").putInt(p.counters.tackle).put("))");
  }
};

class SerializerV12 : public SerializerV8 {
 public:
  int family() const override { return 12; }

 protected:
  void senseBodyData(const WorldState& world, const ServerParam& sp, const PlayerState& p,
                     MessageBuffer& out) const override {
    SerializerV8::senseBodyData(world, sp, p, out);
    out.put(" (collision");
    const bool any = p.flags.ball_collision || p.flags.player_collision || p.flags.post_collision;
    if (p.flags.ball_collision) out.put(" (ball)");
    if (p.flags.player_collision) out.put(" (player)");
    if (p.flags.post_collision) out.put(" (post)");
    if (!any) out.put(" none");
    out.put(')');
  }
};

class SerializerV13 : public SerializerV12 {
 public:
  int family() const override { return 13; }
  void seenPlayerState(const PlayerState& other, MessageBuffer& out) const override {
    if (other.tackling()) out.put(" t");
    else if (other.kickedLastCycle()) out.put(" k");
  }

 protected:
  void putBodyStamina(const PlayerState& p, MessageBuffer& out) const override {
    out.put(" (stamina ").putNumber(p.stamina).put(' ').putNumber(p.effort).put(' ').putNumber(p.capacity).put(')');
  }
  void putFullstateStamina(const PlayerState& p, MessageBuffer& out) const override {
    out.put(" (stamina ").putNumber(p.stamina).put(' ').putNumber(p.effort).put(' ').putNumber(p.recovery);
    out.put(' ').putNumber(p.capacity).put(')');
  }
  void putFullstateState(const PlayerState& p, MessageBuffer& out) const override {
    if (p.tackling()) out.put(" t");
    else if (p.kickedLastCycle()) out.put(" k");
  }
};

class SerializerV14 : public SerializerV13 {
 public:
  int family() const override { return 14; }

 protected:
  void senseBodyData(const WorldState& world, const ServerParam& sp, const PlayerState& p,
                     MessageBuffer& out) const override {
    SerializerV13::senseBodyData(world, sp, p, out);
    out.put(" (foul (charged ").putInt(p.foul_charged_cycles).put(") (card ");
    out.put(p.card == Card::Red ? "red" : p.card == Card::Yellow ? "yellow" : "none").put("))");
  }
  void putFullstatePlayerHead(const PlayerState& p, MessageBuffer& out) const override {
    out.put(" ((p ").put(sideChar(p.id.side)).put(' ').putInt(p.id.unum);
    if (p.goalie) out.put(" g");
    out.spaceInt(p.type).put(')');
  }
  void putFullstateState(const PlayerState& p, MessageBuffer& out) const override {
    if (p.tackling()) out.put(" t");
    else if (p.kickedLastCycle()) out.put(" k");
    else if (p.foul_charged_cycles > 0) out.put(" f");
    if (p.card == Card::Red) out.put(" r");
    else if (p.card == Card::Yellow) out.put(" y");
  }
};

class SerializerV18 : public SerializerV14 {
 public:
  int family() const override { return 18; }
  VisualFade fade(const PlayerType& t) const override {
    return {t.flag_chg_far_length, t.flag_chg_too_far_length, t.ball_vel_far_length, t.ball_vel_too_far_length,
            t.team_far_length,     t.team_too_far_length,     t.unum_far_length,     t.unum_too_far_length};
  }
  bool focusPointNoise() const override { return true; }

 protected:
  void senseBodyData(const WorldState& world, const ServerParam& sp, const PlayerState& p,
                     MessageBuffer& out) const override {
    SerializerV14::senseBodyData(world, sp, p, out);
    out.put(" (focus_point ").putNumber(p.focus_dist).put(' ').putNumber(p.focus_dir).put(')');
  }
  void putBodyCounts(const CommandCounters& c, MessageBuffer& out) const override {
    SerializerV14::putBodyCounts(c, out);
    out.put(" (change_focus ").putInt(c.change_focus).put(')');
  }
  void putFullstateCounts(const CommandCounters& c, MessageBuffer& out) const override {
    out.put(" (count ").putInt(c.kick).spaceInt(c.dash).spaceInt(c.turn).spaceInt(c.catch_).spaceInt(c.move);
    out.spaceInt(c.turn_neck).spaceInt(c.change_view).spaceInt(c.say).spaceInt(c.change_focus).put(')');
  }
  void putFullstateFocus(const PlayerState& p, MessageBuffer& out) const override {
    out.put(" (focus_point ").putNumber(p.focus_dist).put(' ').putNumber(p.focus_dir).put(')');
  }
};

}  // namespace

const PlayerSerializer& PlayerSerializer::forVersion(double version) {
  static const SerializerV7 v7;
  static const SerializerV8 v8;
  static const SerializerV12 v12;
  static const SerializerV13 v13;
  static const SerializerV14 v14;
  static const SerializerV18 v18;
  if (version >= 18.0) return v18;
  if (version >= 14.0) return v14;
  if (version >= 13.0) return v13;
  if (version >= 12.0) return v12;
  if (version >= 8.0) return v8;
  return v7;
}

std::string PlayerSerializer::serverParam(const ServerParam& sp, int version) const {
  return serializeServerParam(sp, version);
}
std::string PlayerSerializer::playerParam(const PlayerParam& pp, int version) const {
  return serializePlayerParam(pp, version);
}
std::string PlayerSerializer::playerType(const PlayerType& type, int version) const {
  return serializePlayerType(type, version);
}

VisualFade PlayerSerializer::fade(const PlayerType&) const {
  // rcssserver's Player keeps these fixed for clients before 18: the unum lengths also fade the
  // change fields of landmarks and the ball.
  return {20.0, 40.0, 20.0, 40.0, 40.0, 60.0, 20.0, 40.0};
}

void PlayerSerializer::playerHear(int time, int dir, bool teammate, int unum, std::string_view text,
                                  MessageBuffer& out) const {
  out.put("(hear ").putInt(time).put(' ').putInt(dir);
  if (teammate) out.put(" our ").putInt(unum);
  else out.put(" opp");
  out.put(" \"").put(text).put("\")");
}

void PlayerSerializer::selfHear(int time, std::string_view text, MessageBuffer& out) const {
  out.put("(hear ").putInt(time).put(" self \"").put(text).put("\")");
}

void PlayerSerializer::coachHear(int time, Side coach, std::string_view text, MessageBuffer& out) const {
  out.put("(hear ").putInt(time).put(coach == Side::Left ? " online_coach_left \"" : " online_coach_right \"");
  out.put(text).put("\")");
}

void PlayerSerializer::senseBody(const WorldState& world, const ServerParam& sp, const PlayerState& p,
                                 MessageBuffer& out) const {
  out.put("(sense_body ").putInt(world.game.time);
  senseBodyData(world, sp, p, out);
  out.put(')');
}

void PlayerSerializer::senseBodyData(const WorldState&, const ServerParam&, const PlayerState& p,
                                     MessageBuffer& out) const {
  out.put(" (view_mode ").put(p.view_high ? "high " : "low ").put(widthName(p.view_width)).put(')');
  putBodyStamina(p, out);
  const double speed = quantize(p.vel.norm(), 0.01);
  const double vel_dir = (p.vel.x() == 0.0 && p.vel.y() == 0.0) ? 0.0 : std::atan2(p.vel.y(), p.vel.x());
  out.put(" (speed ").putNumber(speed).put(' ')
      .putInt(truncatedDegFromRad(normalizeRad(vel_dir - toRad(p.body_committed) - toRad(p.neck_committed)))).put(')');
  out.put(" (head_angle ").putInt(truncatedDegFromRad(toRad(p.neck_committed))).put(')');
  putBodyCounts(p.counters, out);
}

void PlayerSerializer::putBodyStamina(const PlayerState& p, MessageBuffer& out) const {
  out.put(" (stamina ").putNumber(p.stamina).put(' ').putNumber(p.effort).put(')');
}

void PlayerSerializer::putBodyCounts(const CommandCounters& c, MessageBuffer& out) const {
  out.put(" (kick ").putInt(c.kick).put(") (dash ").putInt(c.dash).put(") (turn ").putInt(c.turn);
  out.put(") (say ").putInt(c.say).put(") (turn_neck ").putInt(c.turn_neck).put(") (catch ").putInt(c.catch_);
  out.put(") (move ").putInt(c.move).put(") (change_view ").putInt(c.change_view).put(')');
}

void PlayerSerializer::putArm(const PlayerState& p, const ServerParam& sp, MessageBuffer& out) {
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

void PlayerSerializer::putFullstateCounts(const CommandCounters& c, MessageBuffer& out) const {
  out.put(" (count ").putInt(c.kick).spaceInt(c.dash).spaceInt(c.turn).spaceInt(c.catch_).spaceInt(c.move);
  out.spaceInt(c.turn_neck).spaceInt(c.change_view).spaceInt(c.say).put(')');
}

void PlayerSerializer::putFullstatePlayerHead(const PlayerState& p, MessageBuffer& out) const {
  // Before 14 a goalie is marked g instead of its type.
  out.put(" ((p ").put(sideChar(p.id.side)).put(' ').putInt(p.id.unum);
  if (p.goalie) out.put(" g");
  else out.spaceInt(p.type);
  out.put(')');
}

void PlayerSerializer::putFullstateStamina(const PlayerState& p, MessageBuffer& out) const {
  out.put(" (stamina ").putNumber(p.stamina).put(' ').putNumber(p.effort).put(' ').putNumber(p.recovery).put(')');
}

void PlayerSerializer::fullstate(const WorldState& world, const ServerParam& sp, const PlayerState& me,
                                 MessageBuffer& out) const {
  const GameState& g = world.game;
  out.put("(fullstate ").putInt(g.time);
  out.put(" (pmode ");
  if (world.ball_holder) out.put(world.ball_holder->side == Side::Left ? "goalie_catch_ball_l" : "goalie_catch_ball_r");
  else out.put(toString(g.play_mode));
  out.put(')');
  out.put(" (vmode ").put(me.view_high ? "high " : "low ").put(widthName(me.view_width)).put(')');
  putFullstateCounts(me.counters, out);
  putArm(me, sp, out);
  const int own = sideIndex(me.id.side);
  out.put(" (score ").putInt(g.score[static_cast<std::size_t>(own)]).spaceInt(g.score[static_cast<std::size_t>(1 - own)]).put(')');
  out.put(" ((b)").spaceNumber(world.ball.pos.x()).spaceNumber(world.ball.pos.y());
  out.spaceNumber(world.ball.vel.x()).spaceNumber(world.ball.vel.y()).put(')');
  for (const PlayerState& p : world.players) {
    if (!p.enabled) continue;
    putFullstatePlayerHead(p, out);
    out.spaceNumber(p.pos.x()).spaceNumber(p.pos.y()).spaceNumber(p.vel.x()).spaceNumber(p.vel.y());
    out.spaceNumber(p.body_committed).spaceNumber(p.neck_committed);
    if (p.arm.pointing(sp.point_to_duration)) {
      const Vec2 rel = p.arm.target - p.pos;
      out.spaceNumber(rel.norm()).spaceNumber(normalizeDeg(std::atan2(rel.y(), rel.x()) * kDegPerRad));
    }
    putFullstateFocus(p, out);
    putFullstateStamina(p, out);
    putFullstateState(p, out);
    out.put(')');
  }
  out.put(')');
}

int visualSendInterval(ViewWidth width, bool high_quality) {
  int ticks = width == ViewWidth::Narrow ? 2 : width == ViewWidth::Wide ? 8 : 4;
  return high_quality ? ticks : ticks / 2;
}

}  // namespace pg::server
