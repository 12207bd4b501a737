#include "worldmodel/intercept.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pg {

DashReach::DashReach(const PlayerType& type, const ServerParam& sp)
    : accel_(std::min(sp.max_dash_power * type.dash_power_rate * type.effort_max, sp.player_accel_max)),
      speed_max_(type.player_speed_max),
      decay_(type.player_decay) {
  covered_[0] = 0.0;
}

double DashReach::operator()(int k) {
  while (computed_ < k) {
    speed_ = std::min(speed_ + accel_, speed_max_);
    total_ += speed_;
    speed_ *= decay_;
    covered_[static_cast<std::size_t>(++computed_)] = total_;
  }
  return covered_[static_cast<std::size_t>(k)];
}

BallPath::BallPath(const Vec2& pos, const Vec2& vel, double decay) : decay_(decay) {
  pos_[0] = pos;
  vel_[0] = vel;
}

void BallPath::extendTo(int t) {
  for (; computed_ < t; ++computed_) {
    const auto i = static_cast<std::size_t>(computed_);
    pos_[i + 1] = pos_[i] + vel_[i];
    vel_[i + 1] = vel_[i] * decay_;
  }
}

DashReach& InterceptCache::dashReach(const PlayerType& type, const ServerParam& sp) {
  const DashReach wanted(type, sp);
  for (DashReach& r : reaches_)
    if (r.sameParameters(wanted)) return r;
  return reaches_.emplace_back(wanted);
}

BallPath& InterceptCache::ballPath(const Vec2& pos, const Vec2& vel, double decay) {
  if (!ball_ || !ball_->startsAt(pos, vel, decay)) ball_.emplace(pos, vel, decay);
  return *ball_;
}


int turnCyclesNeeded(double angle_diff_deg, double speed, const PlayerType& type, const ServerParam& sp,
                     double tolerance_deg) {
  double remaining = std::fabs(angle_diff_deg);
  int cycles = 0;
  while (remaining > tolerance_deg && cycles < 10) {
    remaining -= sp.maxmoment / (1.0 + type.inertia_moment * speed);
    speed *= type.player_decay;
    ++cycles;
  }
  return cycles;
}

// Called for every player each cycle, so the drift is stepped incrementally (no pow), the ball's path
// and the dash reach come from the cache, and the turn estimate (two atan2) is only computed when a
// straight run could make it at all.
// Far from the ball, the cycles that surely fail are stepped through without being evaluated: per
// cycle the ball and the drift move at most their current speeds (both decay) and the run grows by at
// most player_speed_max, so while gap - j * (ball speed + drift speed + top speed) stays above the
// run, cycle t + j fails as well. The margin keeps rounding out of it: the answer is the same as
// evaluating every cycle.
InterceptResult estimateIntercept(const InterceptInput& who, const PlayerType& type, const ServerParam& sp,
                                  const Vec2& ball_pos, const Vec2& ball_vel, int max_cycles, InterceptCache* cache) {
  if (cache == nullptr) {
    InterceptCache own;  // made only here: it is large, and clearing it would cost more than an estimate
    return estimateIntercept(who, type, sp, ball_pos, ball_vel, max_cycles, &own);
  }
  max_cycles = std::clamp(max_cycles, 0, kMaxInterceptHorizon);
  DashReach& dash = cache->dashReach(type, sp);
  BallPath& path = cache->ballPath(ball_pos, ball_vel, sp.ball_decay);
  path.extendTo(max_cycles);
  const double speed = who.vel.norm();
  const double run_step_max = std::max(type.player_speed_max, 0.0);
  // The bound needs speeds that do not grow (any real parameter set; otherwise evaluate every cycle).
  const bool can_skip = std::fabs(sp.ball_decay) <= 1.0 && std::fabs(type.player_decay) <= 1.0;
  Vec2 drift = who.pos, pvel = who.vel;  // where the player drifts to without any command
  int surely_fails_until = -1;           // cycles up to this one are known to fail
  for (int t = 0; t <= max_cycles; ++t) {
    if (t > 0) {
      drift += pvel;
      pvel *= type.player_decay;
    }
    if (t <= surely_fails_until) continue;
    const Vec2& ball = path.pos(t);
    const Vec2& bvel = path.vel(t);
    const Vec2 to_ball = ball - drift;
    const double dist = to_ball.norm();
    const double gap = dist - who.control_radius;
    if (gap <= 0.0) return {t, ball};
    // At least one dash is needed; without a known body at least one turn as well.
    const int min_turns = who.body ? 0 : 1;
    if (t - min_turns <= 0) continue;
    if (const double run = dash(t - min_turns); run < gap) {
      const double closing = bvel.norm() + pvel.norm() + run_step_max;
      const double slack = gap - run - 1e-6 * (1.0 + gap);
      if (can_skip && run >= 0.0 && closing > 0.0 && slack > 2.0 * closing && std::isfinite(slack))
        surely_fails_until = t + static_cast<int>(std::min(slack / closing - 1.0, 1000.0));
      continue;
    }
    int turns = 1;
    if (who.body) {
      const double angle = (directionOf(to_ball) - *who.body).abs();
      // Facing within the angle under which the control circle is seen is good enough.
      const double tolerance = std::max(std::atan2(who.control_radius, dist) * kDegPerRad, 3.0);
      turns = turnCyclesNeeded(angle, speed, type, sp, tolerance);
    }
    const int dashes = t - turns;
    if (dashes > 0 && dash(dashes) >= gap) return {t, ball};
  }
  InterceptResult result;
  result.ball_pos = path.pos(max_cycles);
  return result;
}

}  // namespace pg
