#include "skills/kick_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace pg::skills {
namespace {

// The spec's kick (section 3.4) and movement (4.2) with noise off, written out independently of the
// planner so the test checks the plan against the rules, not against itself.
struct SimBall {
  Vec2 rel;  // ball - player
  Vec2 vel;
};

void simulateKick(SimBall& b, const Vec2& self_vel, AngleDeg body, double power, double dir, const ServerParam& sp,
                  const PlayerType& t) {
  const double dir_diff = std::fabs(normalizeDeg(std::atan2(b.rel.y(), b.rel.x()) * kDegPerRad - body.degrees())) * kRadPerDeg;
  const double dist_ball = b.rel.norm() - t.player_size - sp.ball_size;
  const double eff = std::clamp(power, -100.0, 100.0) * t.kick_power_rate *
                     (1.0 - 0.25 * dir_diff / std::numbers::pi - 0.25 * dist_ball / t.kickable_margin);
  Vec2 accel = polar(eff, body + AngleDeg(dir));
  if (accel.norm() > sp.ball_accel_max) accel *= sp.ball_accel_max / accel.norm();
  b.vel += accel;
  if (b.vel.norm() > sp.ball_speed_max) b.vel *= sp.ball_speed_max / b.vel.norm();
  b.rel += b.vel - self_vel;  // ball and (undashing) player move
}

struct Outcome {
  double final_speed = 0.0;
  Vec2 final_vel = Vec2::Zero();
  int kicks = 0;
  bool hit_body = false;
  bool lost = false;
};

Outcome runSequence(Vec2 ball_rel, Vec2 self_vel, AngleDeg body, const Vec2& wanted, const ServerParam& sp,
                    const PlayerType& t) {
  const KickPlanner planner(sp, t);
  SimBall ball{ball_rel, Vec2::Zero()};
  Outcome out;
  for (int cycle = 0; cycle < 3; ++cycle) {
    KickState s{ball.rel, ball.vel, self_vel, body};
    const KickPlan plan = planner.plan(s, wanted, 3 - cycle);
    if (plan.steps.empty()) break;
    simulateKick(ball, self_vel, body, plan.steps[0].power, plan.steps[0].dir, sp, t);
    ++out.kicks;
    out.final_vel = ball.vel;
    out.final_speed = ball.vel.norm();
    if (ball.rel.norm() < t.player_size + sp.ball_size) out.hit_body = true;
    ball.vel *= sp.ball_decay;
    self_vel *= t.player_decay;
    if (plan.steps.size() == 1) return out;  // that was the last kick
    if (ball.rel.norm() > t.kickableArea(sp)) {
      out.lost = true;
      return out;
    }
  }
  return out;
}

TEST(KickPlanner, MultiKickReachesFastBallWithoutTouchingTheBody) {
  const ServerParam sp;
  const PlayerType t = PlayerType::fromServerParam(sp);
  int cases = 0;
  for (double ball_angle : {0.0, 60.0, 120.0, 180.0, -90.0}) {
    for (double kick_angle : {0.0, 45.0, 90.0, 180.0, -135.0}) {
      const Vec2 ball_rel = polar(0.7, AngleDeg(ball_angle));
      const Vec2 wanted = polar(3.0, AngleDeg(kick_angle));
      const Outcome o = runSequence(ball_rel, Vec2::Zero(), AngleDeg(0.0), wanted, sp, t);
      ++cases;
      EXPECT_FALSE(o.hit_body) << ball_angle << " " << kick_angle;
      EXPECT_FALSE(o.lost) << ball_angle << " " << kick_angle;
      EXPECT_GE(o.final_speed, 2.5) << "ball at " << ball_angle << ", kick to " << kick_angle << ": " << o.kicks
                                    << " kicks";
      // ... and in the wanted direction.
      EXPECT_LT(angleBetween(directionOf(o.final_vel), AngleDeg(kick_angle)), 5.0) << ball_angle << " " << kick_angle;
    }
  }
  EXPECT_EQ(cases, 25);
}

TEST(KickPlanner, SingleKickWhenItIsEnough) {
  const ServerParam sp;
  const PlayerType t = PlayerType::fromServerParam(sp);
  const KickPlanner planner(sp, t);
  KickState s;
  s.ball_rel = Vec2(0.5, 0.0);
  const KickPlan plan = planner.plan(s, Vec2(1.5, 0.0));
  ASSERT_EQ(plan.steps.size(), 1u);
  EXPECT_TRUE(plan.reaches_target);
  // Power = 1.5 / (0.027 * (1 - 0.25 * 0.115 / 0.7)).
  EXPECT_NEAR(plan.steps[0].power, 1.5 / (0.027 * (1 - 0.25 * 0.115 / 0.7)), 1e-6);
  EXPECT_NEAR(plan.steps[0].dir, 0.0, 1e-9);
}

TEST(KickPlanner, EffectivePowerFormula) {
  const ServerParam sp;
  const PlayerType t = PlayerType::fromServerParam(sp);
  // Ball touching the body straight ahead: full rate.
  EXPECT_NEAR(kickPowerFactor(Vec2(0.385, 0), AngleDeg(0.0), t, sp), 1.0, 1e-12);
  // Ball at the edge of the kickable area behind: 1 - 0.25 - 0.25.
  EXPECT_NEAR(kickPowerFactor(Vec2(-1.085, 0), AngleDeg(0.0), t, sp), 0.5, 1e-12);
  KickState s;
  s.ball_rel = Vec2(2.0, 0.0);  // out of reach: nothing to plan
  EXPECT_TRUE(KickPlanner(sp, t).plan(s, Vec2(1, 0)).steps.empty());
}

TEST(KickPlanner, MovingPlayerAndMovingBall) {
  const ServerParam sp;
  const PlayerType t = PlayerType::fromServerParam(sp);
  const Outcome o = runSequence(Vec2(0.3, 0.6), Vec2(0.4, 0.0), AngleDeg(0.0), polar(3.0, AngleDeg(-30.0)), sp, t);
  EXPECT_FALSE(o.hit_body);
  EXPECT_FALSE(o.lost);
  EXPECT_GE(o.final_speed, 2.5);
}

}  // namespace
}  // namespace pg::skills
