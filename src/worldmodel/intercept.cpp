#include "worldmodel/intercept.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "worldmodel/ball_model.h"

namespace pg {
namespace {

// Distance covered by k full dashes straight ahead from rest, for k = 0..n (the server's order: accel,
// speed clamp, move, decay).
std::vector<double> dashDistances(const PlayerType& type, const ServerParam& sp, int n) {
  std::vector<double> out(static_cast<std::size_t>(n) + 1, 0.0);
  const double accel = std::min(sp.max_dash_power * type.dash_power_rate * type.effort_max, sp.player_accel_max);
  double speed = 0.0, covered = 0.0;
  for (int k = 1; k <= n; ++k) {
    speed = std::min(speed + accel, type.player_speed_max);
    covered += speed;
    speed *= type.player_decay;
    out[static_cast<std::size_t>(k)] = covered;
  }
  return out;
}

}  // namespace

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

InterceptResult estimateIntercept(const InterceptInput& who, const PlayerType& type, const ServerParam& sp,
                                  const Vec2& ball_pos, const Vec2& ball_vel, int max_cycles) {
  const std::vector<double> dash = dashDistances(type, sp, max_cycles);
  InterceptResult result;
  for (int t = 0; t <= max_cycles; ++t) {
    const Vec2 ball = ballPositionAfter(ball_pos, ball_vel, t, sp.ball_decay);
    // Where the player drifts to without any command.
    const Vec2 drift = ballPositionAfter(who.pos, who.vel, t, type.player_decay);
    const Vec2 to_ball = ball - drift;
    const double gap = to_ball.norm() - who.control_radius;
    if (gap <= 0.0) return {t, ball};
    int turns = 1;
    if (who.body) {
      const double angle = (directionOf(to_ball) - *who.body).abs();
      // Facing within the angle under which the control circle is seen is good enough.
      const double tolerance = std::max(std::atan2(who.control_radius, to_ball.norm()) * kDegPerRad, 3.0);
      turns = turnCyclesNeeded(angle, who.vel.norm(), type, sp, tolerance);
    }
    const int dashes = t - turns;
    if (dashes > 0 && dash[static_cast<std::size_t>(dashes)] >= gap) return {t, ball};
  }
  result.ball_pos = ballPositionAfter(ball_pos, ball_vel, max_cycles, sp.ball_decay);
  return result;
}

}  // namespace pg
