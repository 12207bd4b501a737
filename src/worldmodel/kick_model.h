#pragma once
// The server's kick effect without noise (spec 3.4), shared by the world model (to predict the ball
// after our own kicks) and the kick planner.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/geom/vector2.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"

namespace pg {

// Effective power per unit POWER: kick_power_rate * (1 - 0.25 dir_diff/pi - 0.25 dist_ball/kickable_margin).
inline double kickEffectiveRate(const Vec2& ball_rel, AngleDeg body, const PlayerType& type, const ServerParam& sp) {
  const double dir_diff = (directionOf(ball_rel) - body).abs() * kRadPerDeg;
  const double dist_ball = std::max(ball_rel.norm() - type.player_size - sp.ball_size, 0.0);
  return type.kick_power_rate *
         (1.0 - 0.25 * dir_diff / std::numbers::pi - 0.25 * dist_ball / type.kickable_margin);
}

// Acceleration given to the ball by (kick POWER DIR); zero when the ball is out of reach.
inline Vec2 kickAcceleration(const Vec2& ball_rel, AngleDeg body, double power, double dir, const PlayerType& type,
                             const ServerParam& sp) {
  if (ball_rel.norm() > type.kickableArea(sp)) return Vec2::Zero();
  power = std::clamp(power, sp.minpower, sp.maxpower);
  dir = std::clamp(dir, -180.0, 180.0);
  return polar(power * kickEffectiveRate(ball_rel, body, type, sp), body + AngleDeg(dir));
}

// Ball velocity after adding `accel` at the step: accel clamped to ball_accel_max, speed to ball_speed_max.
inline Vec2 ballVelocityWithAccel(const Vec2& vel, Vec2 accel, const ServerParam& sp) {
  if (accel.norm() > sp.ball_accel_max) accel *= sp.ball_accel_max / accel.norm();
  Vec2 v = vel + accel;
  if (v.norm() > sp.ball_speed_max) v *= sp.ball_speed_max / v.norm();
  return v;
}

}  // namespace pg
