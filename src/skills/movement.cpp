// Turning, running, intercepting, moving before kick-off and searching for the ball.
#include <algorithm>
#include <cmath>

#include "skills/skills.h"

namespace pg::skills {

double turnMomentFor(double angle_deg, const Self& self, const ServerParam& sp) {
  // The server divides the moment by 1 + inertia * speed, so ask for that much more.
  const double moment = angle_deg * (1.0 + self.type.inertia_moment * self.vel.norm());
  return std::clamp(moment, sp.minmoment, sp.maxmoment);
}

BodyCommand turnBodyTo(const WorldModel& wm, const Vec2& target) {
  const Self& self = wm.self();
  // Turn from where we will be after this step's drift.
  const Vec2 next = self.pos + self.vel;
  const double angle = (directionOf(target - next) - self.body).degrees();
  return BodyCommand::turn(turnMomentFor(angle, self, wm.serverParam()));
}

double dashPowerWithinBudget(const Self& self, double wanted, const StaminaBudget& budget) {
  const double affordable = std::max(self.stamina - budget.reserve, 0.0);
  return std::clamp(wanted, 0.0, affordable);
}

BodyCommand dashTo(const WorldModel& wm, const Vec2& target, double tolerance, double max_power,
                   const StaminaBudget& budget, double turn_angle) {
  const Self& self = wm.self();
  const ServerParam& sp = wm.serverParam();
  const Vec2 next = self.pos + self.vel;  // where inertia takes us anyway
  const Vec2 to_target = target - next;
  const double dist = to_target.norm();
  if ((target - self.pos).norm() <= tolerance || dist <= tolerance * 0.5) return BodyCommand::none();

  const double angle = (directionOf(to_target) - self.body).degrees();
  // A small error is corrected by dashing sideways a little (dir_rate stays above 0.9 up to ~15 deg);
  // a larger one costs less as a turn first.
  const double allowed = turn_angle > 0.0 ? turn_angle : std::max(15.0, std::atan2(tolerance, dist) * kDegPerRad);
  if (std::fabs(angle) > allowed) return BodyCommand::turn(turnMomentFor(angle, self, sp));

  // UvA's dashes go along the body (dashToPoint); a direction only where the sideways rule asks it.
  const double dir = turn_angle > 0.0 ? 0.0 : std::round(angle);
  const double dir_rate = sp.side_dash_rate + (1.0 - sp.side_dash_rate) * (1.0 - std::fabs(dir) / 90.0);
  const double accel_per_power = self.type.dash_power_rate * self.effort * dir_rate;
  // Do not overshoot: aim for a speed no larger than the remaining distance.
  const double along = self.vel.dot(to_target / dist);
  const double wanted_speed = std::min(dist, self.type.player_speed_max);
  const double needed_power = std::max(wanted_speed - along * self.type.player_decay, 0.0) / accel_per_power;
  const double power = dashPowerWithinBudget(self, std::min(needed_power, max_power), budget);
  if (power <= 0.0) return BodyCommand::none();
  return BodyCommand::dash(power, dir);
}

BodyCommand moveBeforeKickOff(const Vec2& position) {
  const double x = std::clamp(position.x(), -ServerParam::kPitchLength / 2, -0.5);
  const double y = std::clamp(position.y(), -ServerParam::kPitchWidth / 2, ServerParam::kPitchWidth / 2);
  return BodyCommand::move(Vec2(x, y));
}

BodyCommand intercept(const WorldModel& wm, const StaminaBudget& budget, double max_power) {
  if (wm.ballKickable()) return BodyCommand::none();
  const InterceptResult r = wm.selfIntercept();
  const Vec2 target = r.cycles >= 0 ? r.ball_pos : wm.ballPositionIn(20);
  const double tolerance = wm.self().kickableArea(wm.serverParam()) * 0.5;
  BodyCommand cmd = dashTo(wm, target, tolerance, std::min(max_power, wm.serverParam().max_dash_power), budget);
  if (cmd.empty() && r.cycles > 0) {
    // Already where the ball will pass: face it so the next kick is strong.
    cmd = turnBodyTo(wm, wm.ballPositionIn(r.cycles));
  }
  return cmd;
}

BodyCommand searchBall(const WorldModel& wm) {
  // Turn by most of the view cone so consecutive sights overlap a little.
  const double sweep = viewAngleDeg(wm.self().view_width) * 0.8;
  return BodyCommand::turn(turnMomentFor(sweep, wm.self(), wm.serverParam()));
}

}  // namespace pg::skills
