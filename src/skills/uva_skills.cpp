// The skills of UvA Trilearn Base 2003 that its deMeer5 team uses and ours does differently: the
// one-cycle kick (BasicPlayer::kickTo and the skills it calls), the goalkeeper's close intercept
// (BasicPlayer::interceptCloseGoalie, first step) and the head that always follows the ball
// (BasicPlayer::turnNeckToObject). Written from UvA's rules, in this project's model and frame.
#include <algorithm>
#include <cmath>

#include "skills/skills.h"
#include "skills/uva_interception_point.h"
#include "skills/uva_move_to_pos.h"
#include "worldmodel/kick_model.h"

namespace pg::skills {
namespace {

// Where the ball would be relative to us after the step, if nothing is kicked.
struct KickView {
  Vec2 ball;         // ball position now (own frame)
  Vec2 ball_vel;
  Vec2 self_next;    // our position after the step without a dash (UvA: predictAgentPos(1, 0))
  AngleDeg body;
  double rate;       // effective kick power rate now (UvA: getActualKickPowerRate)
};

KickView kickViewOf(const WorldModel& wm) {
  const Self& self = wm.self();
  KickView v;
  v.ball = wm.ball().pos;
  v.ball_vel = wm.ball().vel;
  v.self_next = self.pos + self.vel;
  v.body = self.body;
  v.rate = std::max(kickEffectiveRate(wm.ball().rel_pos, self.body, self.type, wm.serverParam()), 1e-6);
  return v;
}

double relativeDir(const Vec2& direction, AngleDeg body) { return (directionOf(direction) - body).degrees(); }

// UvA's accelerateBallToVelocity: the kick that gives the ball velocity `wanted`; when that is out of
// one kick's reach, full power in the direction that keeps the ball on the line of `wanted`.
BodyCommand accelerateBallToVelocity(const KickView& v, const Vec2& wanted, const ServerParam& sp) {
  const Vec2 accel = wanted - v.ball_vel;
  if (accel.norm() < sp.ball_accel_max) {
    const double power = accel.norm() / v.rate;
    if (power <= sp.maxpower) return BodyCommand::kick(power, relativeDir(accel, v.body));
  }
  const double speed = v.rate * sp.maxpower;
  const AngleDeg heading = directionOf(wanted);
  // The ball's velocity across `wanted` must be cancelled by the kick.
  const Vec2 across = rotated(v.ball_vel, -heading);
  const double ratio = std::clamp(across.y() / speed, -1.0, 1.0);
  const AngleDeg dir = heading - AngleDeg(std::asin(ratio) * kDegPerRad);
  return BodyCommand::kick(sp.maxpower, (dir - v.body).degrees());
}

// UvA's freezeBall: stop the ball dead; if that would leave it out of reach, kick it close instead.
BodyCommand freezeBall(const KickView& v, const WorldModel& wm) {
  const ServerParam& sp = wm.serverParam();
  const double speed = v.ball_vel.norm();
  const double power = std::min(speed / v.rate, sp.maxpower);
  const double dir = (directionOf(v.ball_vel) + AngleDeg(180.0) - v.body).degrees();
  const Vec2 accel = polar(power * v.rate, v.body + AngleDeg(dir));
  const Vec2 ball_next = v.ball + ballVelocityWithAccel(v.ball_vel, accel, sp);
  const double kick_dist = wm.self().kickableArea(sp);
  if ((ball_next - v.self_next).norm() < 0.8 * kick_dist) return BodyCommand::kick(power, dir);
  const Vec2 to_ball = v.ball - v.self_next;
  const Vec2 target = v.self_next + polar(std::min(0.7 * kick_dist, to_ball.norm() - 0.1), directionOf(to_ball));
  return accelerateBallToVelocity(v, target - v.ball, sp);
}

// UvA's kickBallCloseToBody(angle, ratio): put the ball at `angle` from the body, player_size +
// ball_size + ratio * kickable_margin from where we will be, inside the field.
BodyCommand kickBallCloseToBody(const KickView& v, const WorldModel& wm, double angle, double ratio = 0.16) {
  const ServerParam& sp = wm.serverParam();
  const PlayerType& type = wm.self().type;
  const AngleDeg global = v.body + AngleDeg(angle);
  double dist = type.player_size + sp.ball_size + type.kickable_margin * ratio;
  Vec2 wanted_pos = v.self_next + polar(dist, global);
  const double hx = ServerParam::kPitchLength / 2, hy = ServerParam::kPitchWidth / 2;
  if (std::fabs(wanted_pos.x()) > hx || std::fabs(wanted_pos.y()) > hy) {
    // Short of the line the body direction crosses, 0.2 m inside.
    const Vec2 d = polar(1.0, global);
    double t = dist;
    if (std::fabs(wanted_pos.y()) > hy && std::fabs(d.y()) > 1e-9)
      t = ((wanted_pos.y() > 0 ? hy : -hy) - v.self_next.y()) / d.y();
    else if (std::fabs(d.x()) > 1e-9)
      t = ((wanted_pos.x() > 0 ? hx : -hx) - v.self_next.x()) / d.x();
    dist = std::max(t - 0.2, 0.0);
    wanted_pos = v.self_next + polar(dist, global);
  }
  const Vec2 shot = (wanted_pos - v.ball) - v.ball_vel;
  double power = shot.norm() / v.rate;
  if (power > sp.maxpower && v.ball_vel.norm() > 0.1) return freezeBall(v, wm);
  if (power > sp.maxpower) {
    if (ballAwardedTo(wm.playMode(), wm.side())) {
      // A dead ball far off the body's side: face it first (no second touch at a set play).
      if (std::fabs((directionOf(wm.ball().rel_pos) - v.body).degrees()) > 25.0)
        return turnBodyTo(wm, wm.ball().pos);
    } else {
      power = sp.maxpower;
    }
  }
  return BodyCommand::kick(power, relativeDir(shot, v.body));
}

// UvA's getKickSpeedToTravel: the first speed of a ball that covers `distance` and still has
// `end_speed` there (the number of steps rounded, as UvA does).
double kickSpeedToTravel(double distance, double end_speed, double decay) {
  if (end_speed < 1e-4) return distance * (1.0 - decay);
  // Steps n of the series end_speed, end_speed/decay, ... that sums to distance.
  const double r = 1.0 / decay;
  const double n = std::log(1.0 + distance * (r - 1.0) / end_speed) / std::log(r);
  return end_speed * std::pow(r, std::rint(n));
}

}  // namespace

BodyCommand uvaKickTo(const WorldModel& wm, const Vec2& target, double end_speed, double when_to_kick) {
  if (!wm.ballKickable()) return BodyCommand::none();
  const ServerParam& sp = wm.serverParam();
  const PlayerType& type = wm.self().type;
  const KickView v = kickViewOf(wm);
  const Vec2 trajectory = target - v.ball;
  if (trajectory.norm() < 1e-6) return BodyCommand::none();
  Vec2 wanted = polar(kickSpeedToTravel(trajectory.norm(), end_speed, sp.ball_decay), directionOf(trajectory));
  // A ball that would run into us after the kick stops at our body instead (UvA shortens it).
  if ((v.self_next - (v.ball + wanted)).norm() < sp.ball_size + type.player_size) {
    const Vec2 unit = wanted.normalized();
    const double along = (wm.self().pos - v.ball).dot(unit);
    double dist = along;
    dist += wanted.norm() < along ? -(sp.ball_size + type.player_size) : sp.ball_size + type.player_size;
    wanted = unit * dist;
  }
  if (wanted.norm() > sp.ball_speed_max) {
    // Out of reach even for a perfect kick: shoot anyway if the ball would leave fast enough.
    const double speed = v.rate * sp.maxpower;
    const Vec2 across = rotated(v.ball_vel, -directionOf(wanted));
    const AngleDeg dir = directionOf(wanted) - AngleDeg(std::asin(std::clamp(across.y() / speed, -1.0, 1.0)) * kDegPerRad);
    const double predicted = (v.ball_vel + polar(speed, dir)).norm();
    if (predicted > when_to_kick * sp.ball_accel_max) return accelerateBallToVelocity(v, wanted, sp);
    if (v.rate > when_to_kick * type.kick_power_rate) return freezeBall(v, wm);
    return kickBallCloseToBody(v, wm, 0.0);
  }
  const double power = (wanted - v.ball_vel).norm() / v.rate;
  double nearest_opponent = 1e9;
  for (const Player* o : wm.opponents())
    if (o->confidence(wm.cycle()) > 0.0) nearest_opponent = std::min(nearest_opponent, (o->pos - v.ball).norm());
  if (power <= 1.05 * sp.maxpower || (nearest_opponent < 2.0 && power <= 1.30 * sp.maxpower))
    return accelerateBallToVelocity(v, wanted, sp);
  return kickBallCloseToBody(v, wm, 0.0);
}

namespace {

// The heading UvA wants when it gets the ball (interceptClose): towards +x, or at the opponent goal
// when far up front (x > PENALTY_X - 5).
AngleDeg uvaInterceptHeading(const Self& self) {
  if (self.pos.x() > ServerParam::kPitchLength / 2 - 16.5 - 5.0)
    return directionOf(Vec2(ServerParam::kPitchLength / 2, 0.0) - self.pos);
  return AngleDeg(0.0);
}

// The close part of UvA's interceptClose that matters when the ball is two cycles away or less: an
// opponent within 3 m and one dash along the body bringing the ball within 0.95 of the kickable
// distance (to beside the ball, not into it): that dash; else, if a turn to the wanted heading still leaves the ball's next position
// within 0.8 of it: the turn (the ball then comes to the side); else that one dash. (UvA's deliberate
// collision and its turn-plus-stop sequences are not modelled.)
std::optional<BodyCommand> uvaInterceptClose(const WorldModel& wm) {
  const Self& self = wm.self();
  const ServerParam& sp = wm.serverParam();
  const double kick_dist = self.kickableArea(sp);
  const Vec2 ball_next = wm.ballPositionIn(1);
  const Vec2 self_next = self.pos + self.vel;
  bool opponent_close = false;
  for (const Player* o : wm.opponents())
    if (o->confidence(wm.cycle()) > 0.0 && (o->pos - self.pos).norm() < 3.0) opponent_close = true;
  // One dash to where the body line meets the circle of radius player_size + ball_size +
  // kickable_margin / 6 around the ball's next position (the point further up the pitch first, then
  // the other), else one dash at the ball's next position: whichever ends within 0.95 of the
  // kickable distance (UvA: "dash 1x possible at s1 / s2 / (special)").
  const auto reaches = [&](double power) {
    const Vec2 accel = polar(power * self.type.dash_power_rate * self.effort, self.body);
    return std::fabs(power) > 1e-9 && (self_next + accel - ball_next).norm() < 0.95 * kick_dist;
  };
  std::optional<BodyCommand> dash;
  const Vec2 heading = polar(1.0, self.body);
  const double radius = self.type.player_size + sp.ball_size + sp.kickable_margin / 6.0;
  const Vec2 from_ball = self_next - ball_next;
  const double b_half = heading.dot(from_ball);
  const double disc = b_half * b_half - (from_ball.squaredNorm() - radius * radius);
  if (disc >= 0.0) {
    Vec2 s1 = self_next + heading * (-b_half - std::sqrt(disc));
    Vec2 s2 = self_next + heading * (-b_half + std::sqrt(disc));
    if (s2.x() > s1.x()) std::swap(s1, s2);
    for (const Vec2& s_point : {s1, s2}) {
      const double power = uvaPowerForDash(self, sp, s_point - self.pos, 1);
      if (reaches(power)) {
        dash = BodyCommand::dash(power, 0.0);
        break;
      }
    }
  }
  if (!dash) {
    const double power = uvaPowerForDash(self, sp, ball_next - self.pos, 1);
    if (reaches(power)) dash = BodyCommand::dash(power, 0.0);
  }
  if (opponent_close && dash) return dash;
  const double turn_by = (uvaInterceptHeading(self) - self.body).degrees();
  // (Also a turn by nothing when already headed so: UvA then sends a turn of about 0 and lets the ball come.)
  if ((self_next - ball_next).norm() < 0.8 * kick_dist) return BodyCommand::turn(turnMomentFor(turn_by, self, sp));
  return dash;
}

}  // namespace

BodyCommand uvaIntercept(const WorldModel& wm, bool close_part, double max_power, UvaInterceptMemory* memory) {
  if (wm.ballKickable()) return BodyCommand::none();
  const Self& self = wm.self();
  const ServerParam& sp = wm.serverParam();
  const std::optional<Vec2> previous = memory ? rememberedPoint(*memory, wm.time()) : std::nullopt;
  const UvaInterceptChoice choice = chooseUvaInterceptionPoint(self, sp, wm.ball().pos, wm.ball().vel, previous);
  // UvA remembers the point it chose, whatever it then sends.
  if (memory) *memory = UvaInterceptMemory{choice.point, wm.time()};
  BodyCommand cmd = BodyCommand::none();
  if (close_part && choice.cycles < 3) {
    if (auto close = uvaInterceptClose(wm)) cmd = *close;
  }
  if (cmd.empty()) {
    // Already (nearly) where the ball will be: UvA does not move and turns to body angle 0.
    if ((uvaDriftedPosition(self, std::min(choice.cycles, 4)) - choice.point).norm() < 0.5)
      return turnBodyTo(wm, self.pos + self.vel + polar(1.0, AngleDeg(0.0)));
    cmd = uvaMoveToPos(self, sp, choice.point, choice.cycles);
  }
  // deMeer5's tired chase sets the dash power outright (30 * recovery).
  if (cmd.kind == BodyCommand::Kind::Dash && max_power < sp.max_dash_power) cmd.power = max_power;
  return cmd;
}

std::optional<BodyCommand> uvaGoalieInterceptClose(const WorldModel& wm) {
  const Self& self = wm.self();
  const ServerParam& sp = wm.serverParam();
  const double reach = self.type.catchableAreaLengthMin(sp);
  const Vec2 ball_next = wm.ballPositionIn(1);
  const Vec2 self_next = self.pos + self.vel;
  if ((wm.ball().pos - self.pos).norm() >= sp.ball_speed_max + self.type.player_speed_max + reach) return std::nullopt;
  // The point of our body line nearest the ball's next position, reached by one dash along the line.
  const Vec2 heading = polar(1.0, self.body);
  const double along = (ball_next - self_next).dot(heading);
  const double speed_along = self.vel.dot(heading);
  const double accel_per_power = self.type.dash_power_rate * self.effort;
  double power = (std::min(along / (1.0), self.type.player_speed_max) - speed_along) / accel_per_power;
  // Backwards only where the server allows it (rcssserver 13: min_dash_power -100; 19: 0).
  power = std::clamp(power, sp.min_dash_power, sp.max_dash_power);
  const Vec2 reached = self.pos + self.vel + heading * (power * accel_per_power);
  if ((reached - ball_next).norm() >= reach) return std::nullopt;
  if (std::fabs(power) < 1e-9) return std::nullopt;
  return BodyCommand::dash(power, 0.0);
}

LookCommands uvaLookAtBall(const WorldModel& wm, const BodyCommand& body_this_cycle, bool align_with_body) {
  const Self& self = wm.self();
  const ServerParam& sp = wm.serverParam();
  LookCommands out;
  AngleDeg body_next = self.body;
  if (body_this_cycle.kind == BodyCommand::Kind::Turn)
    body_next += AngleDeg(std::clamp(body_this_cycle.power, sp.minmoment, sp.maxmoment) /
                          (1.0 + self.type.inertia_moment * self.vel.norm()));
  double neck_target = 0.0;
  if (!align_with_body) {
    const Vec2 self_next = self.pos + self.vel;
    neck_target = (directionOf(wm.ballPositionIn(1) - self_next) - body_next).degrees();
  }
  neck_target = std::clamp(neck_target, sp.minneckang, sp.maxneckang);
  const double moment = neck_target - self.neck.degrees();
  if (std::fabs(moment) >= 0.5) out.turn_neck = moment;
  return out;
}

}  // namespace pg::skills
