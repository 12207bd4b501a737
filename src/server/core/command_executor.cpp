#include "server/core/command_executor.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "server/core/command_parser.h"
#include "server/core/physics.h"
#include "server/core/referee/referees.h"

namespace pg::server {
namespace {

void markLeg(LegCommand& leg, LegCommand::Type type) {
  if (leg.type == LegCommand::Type::None) leg.type = type;
}

}  // namespace

void CommandExecutor::operator()(const PlayerCommand& c) {
  switch (c.kind) {
    case CommandKind::Dash: return dash(c.a, c.has_b ? c.b : 0.0);
    case CommandKind::DashLeftLeg: return dashLeg(self().slots.left, c.a, c.b);
    case CommandKind::DashRightLeg: return dashLeg(self().slots.right, c.a, c.b);
    case CommandKind::Turn: return turn(c.a);
    case CommandKind::TurnNeck: return turnNeck(c.a);
    case CommandKind::ChangeFocus: return changeFocus(c.a, c.b);
    case CommandKind::Kick: return kick(c.a, c.b);
    case CommandKind::LongKick: return;  // parsed but disabled in v19
    case CommandKind::Catch: return goalieCatch(c.a);
    case CommandKind::Say: return say(c.text);
    case CommandKind::SenseBody: result_.sense_body_requested = true; return;
    case CommandKind::Score: return score();
    case CommandKind::Move: return move(c.a, c.b);
    case CommandKind::ChangeView: return changeView(c.view_width, c.quality);
    case CommandKind::Compression:
      if (c.i > 9) return;
      reply("(ok compression " + std::to_string(c.i) + ")");
      result_.compression = c.i;
      return;
    case CommandKind::Bye:
      sim_.disconnect(id_);
      self().slots.body_done = true;
      result_.bye = true;
      return;
    case CommandKind::Done: result_.done = true; return;
    case CommandKind::PointTo: return pointTo(true, c.a, c.b);
    case CommandKind::PointToOff: return pointTo(false, 0.0, 0.0);
    case CommandKind::AttentionTo: return attentionTo(c);
    case CommandKind::AttentionToOff:
      self().attention.reset();
      ++self().counters.attentionto;
      return;
    case CommandKind::Tackle: return tackle(c.a, c.has_flag && c.flag);
    case CommandKind::Clang:
      reply("(ok clang (ver " + std::to_string(c.i) + " " + std::to_string(c.j) + "))");
      return;
    case CommandKind::Ear: return ear(c);
    case CommandKind::SynchSee: return synchSee();
    case CommandKind::GaussianSee:
      self().gaussian_see = true;
      reply("(ok gaussian_see)");
      return;
  }
}

void CommandExecutor::dash(double power, double dir) {
  if (self().slots.body_done) return;
  dashLeg(self().slots.left, power, dir);
  dashLeg(self().slots.right, power, dir);
}

// Each leg is its own slot: the split form only checks the legs (the real server's quirk, spec 3).
void CommandExecutor::dashLeg(LegCommand& leg, double power, double dir) {
  if (leg.type != LegCommand::Type::None) return;
  leg = {LegCommand::Type::Dash, clampDashPower(sp(), power), clampDashDirection(sp(), dir)};
  self().slots.dash_cycles = 1;
  self().slots.body_done = true;
}

void CommandExecutor::turn(double moment) {
  PlayerState& p = self();
  if (p.slots.body_done) return;
  markLeg(p.slots.left, LegCommand::Type::Turn);
  markLeg(p.slots.right, LegCommand::Type::Turn);
  p.body = turnedBody(p.body_committed, moment, p.vel.norm(), type(), sp(),
                      [this](double lo, double hi) { return sim_.uniform(lo, hi); });
  ++p.counters.turn;
  p.slots.body_done = true;
}

void CommandExecutor::turnNeck(double moment) {
  PlayerState& p = self();
  if (p.slots.turn_neck_done) return;
  const double m = std::clamp(moment, sp().minneckmoment, sp().maxneckmoment);
  p.neck = std::clamp(p.neck_committed + m, sp().minneckang, sp().maxneckang);
  ++p.counters.turn_neck;
  p.slots.turn_neck_done = true;
}

double CommandExecutor::visibleAngle() const {
  const PlayerState& p = sim_.state_.player(id_);
  const double base = sp().visible_angle;
  static constexpr double kSynch[] = {2.0 / 3.0, 4.0 / 3.0, 2.0};
  static constexpr double kPlain[] = {0.5, 1.0, 2.0};
  const int w = static_cast<int>(p.view_width);
  return base * (p.synch_see ? kSynch[w] : kPlain[w]);
}

void CommandExecutor::changeFocus(double dist, double dir) {
  PlayerState& p = self();
  const double half = visibleAngle() * 0.5;
  p.focus_dist = std::clamp(p.focus_dist + dist, 0.0, 40.0);
  p.focus_dir = std::clamp(normalizeDeg(p.focus_dir + dir), -half, half);
  ++p.counters.change_focus;
}

void CommandExecutor::kick(double power, double dir) {
  PlayerState& p = self();
  if (p.slots.body_done) return;
  // Even a failed kick uses the cycle's body slot and shows as `k` (fixture README).
  p.slots.body_done = true;
  p.slots.kick_cycles = 1;
  p.flags.kick = true;
  if (sim_.isDeadBallMode()) {
    p.flags.kick_fault = true;
    return;
  }
  if (!sim_.ballKickable(p)) {
    p.flags.kick_fault = true;
    sim_.referees().failedKickTaken(id_);
    return;
  }
  BallState& ball = sim_.state_.ball;
  const KickResult k = kickAcceleration(p, ball, power, dir, type(), sp());
  const double factor = id_.side == Side::Left ? sp().kick_rand_factor_l : sp().kick_rand_factor_r;
  const double max_noise = k.max_noise * (sp().team_actuator_noise ? factor : 1.0);
  const Vec2 accel = k.accel + polar(sim_.uniform(0.0, max_noise),
                                     AngleDeg::fromRadians(sim_.uniform(-std::numbers::pi, std::numbers::pi)));
  sim_.clearBallCatcher();
  ball.accel += accel;
  sim_.referees().kickTaken(id_, accel.norm());
  ++p.counters.kick;
}

void CommandExecutor::goalieCatch(double dir) {
  PlayerState& p = self();
  if (p.slots.body_done) return;
  p.slots.body_done = true;
  p.flags.catch_ = true;
  dir = std::clamp(std::clamp(dir, sp().min_catch_angle, sp().max_catch_angle), sp().minmoment, sp().maxmoment);
  // The keeper may catch in play_on and during a penalty shoot-out.
  const bool shoot_out = isPenaltyShootOutMode(sim_.state_.game.play_mode);
  if (!p.goalie || p.catch_ban > 0 || (sim_.state_.game.play_mode != PlayMode::PlayOn && !shoot_out)) {
    p.flags.catch_fault = true;
    return;
  }
  const bool era13 = sim_.catch_rules_ == CatchRules::Rcssserver13;
  if (!era13) p.catch_ban = sp().catch_ban_cycle;  // 19: also after a catch that misses the area
  const double l_max = era13 ? sp().catchable_area_l : type().catchableAreaLengthMax(sp());
  const double l_min = era13 ? sp().catchable_area_l : type().catchableAreaLengthMin(sp());
  const double half_w = sp().catchable_area_w * 0.5;
  const AngleDeg catch_angle(p.body_committed + dir);
  BallState& ball = sim_.state_.ball;
  const Vec2 rel = rotated(ball.pos - p.pos, -catch_angle);
  auto inside = [&](double length) { return rel.x() >= 0.0 && rel.x() <= length && std::fabs(rel.y()) <= half_w; };
  if (!inside(l_max)) {
    p.flags.catch_fault = true;
    return;
  }
  if (era13) {
    // 13.2.2: a failed draw is a plain miss (no ban, no punch); the ban follows a catch that holds.
    if (!sim_.bernoulli(sp().catch_probability)) {
      p.flags.catch_fault = true;
      return;
    }
    p.catch_ban = sp().catch_ban_cycle;
  }
  double prob = sp().catch_probability;
  if (!inside(l_min)) prob = std::clamp(prob - prob * ((rel.x() - l_min) / (l_max - l_min)), 0.0, 1.0);
  const bool success = era13 || sim_.bernoulli(prob);
  ++p.counters.catch_;
  p.goalie_moves = 0;
  if (success) {
    // The goalie steps to the ball until they touch and faces it.
    Vec2 to_ball = ball.pos - p.pos;
    const double step = to_ball.norm() - sp().ball_size - type().player_size;
    if (to_ball.norm() > 0) to_ball = to_ball.normalized() * step;
    p.pos += to_ball;
    p.body = directionOf(to_ball).degrees();
    p.vel.setZero();
    if (!shoot_out) sim_.announce(std::string("goalie_catch_ball_") + sideChar(id_.side));
    sim_.collisions();
    sim_.referees().ballTouched(id_);
    sim_.referees().ballCaught(id_);
    const PlayMode pm = sim_.state_.game.play_mode;
    if (pm == PlayMode::FreeKickLeft || pm == PlayMode::FreeKickRight) sim_.state_.ball_holder = id_;
    return;
  }
  // The ball bounces off the hands: its velocity along the catch direction is reversed.
  p.flags.catch_fault = true;
  Vec2 v = rotated(ball.vel, -catch_angle);
  v.x() = -v.x();
  ball.accel += rotated(v, catch_angle) - ball.vel;
  sim_.referees().ballTouched(id_);
  sim_.referees().ballPunched(id_);
}

void CommandExecutor::say(const std::string& text) {
  if (static_cast<int>(text.size()) > sp().say_msg_size) return;
  sim_.events_.says.push_back({id_, self().pos, text, sim_.state_.game.time});
  ++self().counters.say;
}

void CommandExecutor::score() {
  const auto& g = sim_.state_.game;
  const int ours = g.score[sideIndex(id_.side)];
  const int theirs = g.score[sideIndex(opposite(id_.side))];
  reply("(score " + std::to_string(g.time) + " " + std::to_string(ours) + " " + std::to_string(theirs) + ")");
}

void CommandExecutor::move(double x, double y) {
  PlayerState& p = self();
  if (p.slots.body_done) return;
  const PlayMode pm = sim_.state_.game.play_mode;
  const double sign = id_.side == Side::Left ? 1.0 : -1.0;
  if (pm == PlayMode::BeforeKickOff || pm == PlayMode::GoalLeft || pm == PlayMode::GoalRight) {
    if (pm == PlayMode::BeforeKickOff && sp().forbid_kick_off_offside && x >= -type().player_size)
      reply("(warning moving_to_opponent_field)");
    p.pos = Vec2(x * sign, y * sign);
    sim_.collisions();
  } else if ((pm == PlayMode::FreeKickLeft || pm == PlayMode::FreeKickRight) && sim_.state_.ball_holder &&
             *sim_.state_.ball_holder == id_) {
    if (sp().goalie_max_moves < 0 || p.goalie_moves < sp().goalie_max_moves) {
      p.pos = Vec2(x * sign, y * sign);
      ++p.goalie_moves;
    } else {
      reply("(error too_many_moves)");
    }
  } else {
    return;  // a refused move leaves the body slot free
  }
  markLeg(p.slots.left, LegCommand::Type::Move);
  markLeg(p.slots.right, LegCommand::Type::Move);
  p.slots.body_done = true;
  ++p.counters.move;
}

void CommandExecutor::changeView(int width, ViewQuality quality) {
  PlayerState& p = self();
  // Synch-see players only have high quality: a low request is ignored entirely.
  if (p.synch_see && quality == ViewQuality::Low) return;
  p.view_width = static_cast<ViewWidth>(width);
  p.view_high = quality != ViewQuality::Low;
  if (quality == ViewQuality::Unspecified) {
    const double half = visibleAngle() * 0.5;
    p.focus_dir = std::clamp(p.focus_dir, -half, half);
  }
  ++p.counters.change_view;
}

void CommandExecutor::pointTo(bool on, double dist, double dir) {
  PlayerState& p = self();
  if (!p.arm.movable(sp().point_to_ban)) return;
  if (on) {
    const AngleDeg head(p.body_committed + p.neck_committed);
    p.arm.target = p.pos + rotated(polar(dist, AngleDeg(dir)), head);
    p.arm.timer = 0;
  } else {
    p.arm.target.setZero();
    p.arm.timer = sp().point_to_duration;
  }
  ++p.counters.pointto;
}

void CommandExecutor::attentionTo(const PlayerCommand& c) {
  const auto& names = sim_.state_.game.team_names;
  std::optional<Side> side;
  switch (c.team) {
    case TeamRef::Our: side = id_.side; break;
    case TeamRef::Opp: side = opposite(id_.side); break;
    case TeamRef::Left: side = Side::Left; break;
    case TeamRef::Right: side = Side::Right; break;
    default:
      if (c.text == names[0]) side = Side::Left;
      else if (c.text == names[1]) side = Side::Right;
  }
  if (!side || !sim_.teamEnabled(*side) || c.i < 1 || c.i > kTeamSize) return;
  const PlayerId target{*side, c.i};
  if (target == id_ || !sim_.state_.player(target).connected) return;
  self().attention = target;
  ++self().counters.attentionto;
}

void CommandExecutor::tackle(double angle, bool foul) {
  PlayerState& p = self();
  if (p.slots.body_done) return;
  markLeg(p.slots.left, LegCommand::Type::Tackle);
  markLeg(p.slots.right, LegCommand::Type::Tackle);
  p.slots.body_done = true;
  p.tackle_cycles = sp().tackle_cycles;
  ++p.counters.tackle;
  BallState& ball = sim_.state_.ball;
  const Vec2 rel = rotated(ball.pos - p.pos, AngleDeg(-p.body_committed));
  const double reach = rel.x() > 0.0 ? sp().tackle_dist : sp().tackle_back_dist;
  if (std::fabs(reach) <= 1e-5) {
    p.flags.tackle_fault = true;
    return;
  }
  double exponent = sp().tackle_exponent;
  if (foul) {
    foul = false;
    for (const PlayerState& o : sim_.state_.players)
      if (o.enabled && o.id.side != id_.side && sim_.ballKickable(o)) foul = true;
    if (foul) exponent = sp().foul_exponent;
  }
  const double fail = std::pow(std::fabs(rel.x()) / reach, exponent) + std::pow(std::fabs(rel.y()) / sp().tackle_width, exponent);
  if (fail >= 1.0 || !sim_.bernoulli(1.0 - fail)) {
    p.flags.tackle_fault = true;
    if (fail < 1.0) p.flags.tackle = true;
    sim_.referees().failedTackleTaken(id_, foul);
    return;
  }
  p.flags.tackle = true;
  const PlayMode pm = sim_.state_.game.play_mode;
  if (sim_.isDeadBallMode() && pm != PlayMode::CatchFaultLeft && pm != PlayMode::CatchFaultRight) return;
  if (foul) p.tackle_cycles = 0;
  double power_rate = 1.0;
  Vec2 accel;
  if (p.version >= 12.0) {
    // The v12 model: the argument is a direction relative to the body.
    const double a = std::clamp(angle, sp().minmoment, sp().maxmoment);
    double eff = (sp().max_back_tackle_power + (sp().max_tackle_power - sp().max_back_tackle_power) * (1.0 - std::fabs(a) / 180.0)) *
                 sp().tackle_power_rate;
    eff *= 1.0 - 0.5 * (std::fabs(directionOf(rel).radians()) / std::numbers::pi);
    accel = polar(eff, AngleDeg(a + p.body_committed));
  } else {
    // Older clients (rcssserver keeps their model): the argument is a power, the ball goes along the
    // body (backwards for a negative power), and the noise scales with the power used.
    const double power = std::clamp(angle, -sp().max_back_tackle_power, sp().max_tackle_power);
    if (power >= 0.0) power_rate = power / sp().max_tackle_power;
    else if (std::fabs(power) < 1.0e-10) power_rate = 0.0;
    else if (std::fabs(sp().max_back_tackle_power) > 1.0e-10) power_rate = -power / sp().max_back_tackle_power;
    double eff = power * sp().tackle_power_rate;
    eff *= 1.0 - 0.5 * (std::fabs(directionOf(rel).radians()) / std::numbers::pi);
    accel = polar(eff, AngleDeg(p.body_committed));
  }
  const double pos_rate = 0.5 + 0.5 * (1.0 - fail);
  const double speed_rate = 0.5 + 0.5 * (ball.vel.norm() / (sp().ball_speed_max * sp().ball_decay));
  const double max_rand = type().kick_rand * sp().tackle_rand_factor * power_rate * (pos_rate + speed_rate);
  accel += polar(sim_.uniform(0.0, max_rand), AngleDeg::fromRadians(sim_.uniform(-std::numbers::pi, std::numbers::pi)));
  sim_.clearBallCatcher();
  ball.accel += accel;
  sim_.referees().tackleTaken(id_, accel.norm(), foul);
}

void CommandExecutor::ear(const PlayerCommand& c) {
  std::optional<Side> side;
  switch (c.team) {
    case TeamRef::Our: side = id_.side; break;
    case TeamRef::Opp: side = opposite(id_.side); break;
    case TeamRef::Left: side = Side::Left; break;
    case TeamRef::Right: side = Side::Right; break;
    case TeamRef::Named:
      if (c.text == sim_.state_.game.team_names[0]) side = Side::Left;
      else if (c.text == sim_.state_.game.team_names[1]) side = Side::Right;
      else {
        reply("(error no team with name " + c.text + ")");
        return;
      }
      break;
    case TeamRef::None: break;
  }
  const bool complete = c.ear_mode != EarMode::Partial;
  const bool partial = c.ear_mode != EarMode::Complete;
  EarState& e = self().ear;
  for (Side s : {Side::Left, Side::Right}) {
    if (side && *side != s) continue;
    const int idx = s == id_.side ? 0 : 1;  // EarState is indexed own team / opponents
    if (complete) e.complete[idx] = c.flag;
    if (partial) e.partial[idx] = c.flag;
  }
}

void CommandExecutor::synchSee() {
  self().synch_see = true;
  self().view_high = true;
  reply("(ok synch_see)");
}

}  // namespace pg::server

namespace pg::server {

CommandResult Simulation::executePlayerCommands(PlayerId id, std::string_view datagram) {
  CommandResult result;
  if (!state_.player(id).enabled) return result;
  freshenFlags();
  CommandExecutor executor(*this, id, result);
  const bool ok = parsePlayerCommands(datagram, [&](const PlayerCommand& c) {
    // After a bye the rest of the datagram has no effect.
    if (!result.bye) executor(c);
  });
  if (!ok) result.replies.push_back("(error illegal_command_form)");
  return result;
}

}  // namespace pg::server
