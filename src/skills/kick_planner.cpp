// Kick sequences by search over a fixed set of intermediate ball positions around the player.
//
// Why this way: one kick is limited by where the ball lies (the effective power falls with its distance
// from the body and its angle off the body direction), so a fast or backwards kick first moves the ball
// to a better spot and then kicks again, adding to the speed it already has. The server only checks
// ball/player overlap after the step, so a plan is safe when every intermediate ball position ends
// outside our body and inside the kickable area (with a margin for noise). With ~100 waypoints a
// three-kick search is about 10^4 cheap evaluations, well within a cycle.
#include "skills/kick_planner.h"

#include <algorithm>
#include <cmath>

#include "worldmodel/kick_model.h"

namespace pg::skills {
namespace {

constexpr double kTargetTolerance = 0.05;  // m/cycle: close enough to the wanted velocity
constexpr double kBodyClearance = 0.1;     // beyond player_size + ball_size
constexpr double kReachMargin = 0.1;       // inside the kickable area

}  // namespace

double kickPowerFactor(const Vec2& ball_rel, AngleDeg body, const PlayerType& type, const ServerParam& sp) {
  return kickEffectiveRate(ball_rel, body, type, sp) / type.kick_power_rate;
}

Vec2 ballVelocityAfterKick(const KickState& s, double power, double dir, const PlayerType& type, const ServerParam& sp) {
  return ballVelocityWithAccel(s.ball_vel, kickAcceleration(s.ball_rel, s.body, power, dir, type, sp), sp);
}

KickStep bestSingleKick(const KickState& s, const Vec2& wanted, const PlayerType& type, const ServerParam& sp) {
  KickStep step;
  const double rate = kickEffectiveRate(s.ball_rel, s.body, type, sp);
  if (rate <= 0.0 || s.ball_rel.norm() > type.kickableArea(sp)) {
    step.ball_vel_after = s.ball_vel;
    return step;
  }
  Vec2 accel = wanted - s.ball_vel;
  const double max_accel = std::min(sp.maxpower * rate, sp.ball_accel_max);
  if (accel.norm() > max_accel) {
    // Cannot reach it: push as hard as possible so that the result lies closest to the wanted
    // velocity, which is along the needed acceleration.
    accel *= max_accel / accel.norm();
  }
  step.power = std::min(accel.norm() / rate, sp.maxpower);
  step.dir = (directionOf(accel) - s.body).degrees();
  step.ball_vel_after = ballVelocityAfterKick(s, step.power, step.dir, type, sp);
  return step;
}

KickState stepAfterKick(const KickState& s, const KickStep& kick, const PlayerType& type, const ServerParam& sp) {
  KickState next = s;
  const Vec2 vel = ballVelocityAfterKick(s, kick.power, kick.dir, type, sp);
  next.ball_rel = s.ball_rel + vel - s.self_vel;  // both move, then both decay
  next.ball_vel = vel * sp.ball_decay;
  next.self_vel = s.self_vel * type.player_decay;
  return next;
}

KickPlanner::KickPlanner(const ServerParam& sp, const PlayerType& type) : sp_(sp), type_(type) {
  const double inner = type.player_size + sp.ball_size + kBodyClearance;
  const double outer = type.kickableArea(sp) - kReachMargin;
  constexpr int kRings = 4, kAngles = 24;
  for (int r = 0; r < kRings; ++r) {
    const double radius = inner + (outer - inner) * r / (kRings - 1);
    for (int a = 0; a < kAngles; ++a) waypoints_.push_back(polar(radius, AngleDeg(360.0 * a / kAngles)));
  }
}

bool KickPlanner::safeIntermediate(const Vec2& ball_rel_next) const {
  const double d = ball_rel_next.norm();
  return d >= type_.player_size + sp_.ball_size + kBodyClearance * 0.5 && d <= type_.kickableArea(sp_) - kReachMargin * 0.5;
}

KickPlan KickPlanner::plan(const KickState& state, const Vec2& wanted, int max_kicks) const {
  KickPlan best;
  double best_error = 1e9;
  const auto consider = [&](std::vector<KickStep> steps, const Vec2& final_vel) {
    const double error = (final_vel - wanted).norm();
    // Fewer kicks win unless a longer plan gets clearly closer.
    const double score = error + 0.02 * static_cast<double>(steps.size());
    if (score < best_error) {
      best_error = score;
      best.steps = std::move(steps);
      best.final_vel = final_vel;
      best.reaches_target = error <= kTargetTolerance;
    }
  };
  if (state.ball_rel.norm() > type_.kickableArea(sp_)) return best;

  const KickStep direct = bestSingleKick(state, wanted, type_, sp_);
  consider({direct}, direct.ball_vel_after);
  if (best.reaches_target || max_kicks < 2) return best;

  // A kick that puts the ball on `waypoint` (own frame, relative to the player after the step).
  const auto kickTowards = [&](const KickState& s, const Vec2& waypoint) -> std::optional<KickStep> {
    const Vec2 needed_vel = waypoint + s.self_vel - s.ball_rel;
    if (needed_vel.norm() > sp_.ball_speed_max) return std::nullopt;
    const KickStep k = bestSingleKick(s, needed_vel, type_, sp_);
    if ((k.ball_vel_after - needed_vel).norm() > 1e-3) return std::nullopt;
    return k;
  };

  for (const Vec2& w1_body : waypoints_) {
    const Vec2 w1 = rotated(w1_body, state.body);
    const auto k1 = kickTowards(state, w1);
    if (!k1) continue;
    const KickState s1 = stepAfterKick(state, *k1, type_, sp_);
    if (!safeIntermediate(s1.ball_rel)) continue;
    const KickStep k2 = bestSingleKick(s1, wanted, type_, sp_);
    consider({*k1, k2}, k2.ball_vel_after);
    if (max_kicks < 3 || (best.reaches_target && best.steps.size() <= 2)) continue;
    for (const Vec2& w2_body : waypoints_) {
      const auto k2b = kickTowards(s1, rotated(w2_body, s1.body));
      if (!k2b) continue;
      const KickState s2 = stepAfterKick(s1, *k2b, type_, sp_);
      if (!safeIntermediate(s2.ball_rel)) continue;
      const KickStep k3 = bestSingleKick(s2, wanted, type_, sp_);
      consider({*k1, *k2b, k3}, k3.ball_vel_after);
      if (best.reaches_target) return best;  // the first three-kick solution is good enough
    }
  }
  return best;
}

}  // namespace pg::skills
