// Each physics formula against hand-computed values (spec 3.1-3.4, 4.2-4.5).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "server/core/physics.h"

namespace pg::server {
namespace {

const Noise kNoNoise = [](double lo, double hi) { return std::clamp(0.0, lo, hi); };

PlayerState standingPlayer() {
  PlayerState p;
  p.id = {Side::Left, 1};
  p.enabled = true;
  p.pos = Vec2(0, 10);
  return p;
}

TEST(DashFormula, DirectionRates) {
  const ServerParam sp;
  EXPECT_DOUBLE_EQ(dashDirectionRate(sp, 0), 1.0);
  EXPECT_DOUBLE_EQ(dashDirectionRate(sp, 90), 0.4);
  EXPECT_DOUBLE_EQ(dashDirectionRate(sp, -90), 0.4);
  EXPECT_DOUBLE_EQ(dashDirectionRate(sp, 180), 0.7);
  EXPECT_DOUBLE_EQ(dashDirectionRate(sp, 45), 0.4 + 0.6 * 0.5);
  EXPECT_DOUBLE_EQ(dashDirectionRate(sp, 135), 0.7 - 0.3 * 0.5);
}

TEST(DashFormula, ClampsAndAngleStep) {
  const ServerParam sp;
  EXPECT_EQ(clampDashPower(sp, -50), 0.0);
  EXPECT_EQ(clampDashPower(sp, 150), 100.0);
  EXPECT_EQ(clampDashDirection(sp, 30.4), 30.0);
  EXPECT_EQ(clampDashDirection(sp, 200), 180.0);
  EXPECT_EQ(clampDashDirection(sp, -30.6), -31.0);
}

TEST(DashFormula, OrdinaryDashAccelerationAndCost) {
  const ServerParam sp;
  const PlayerType t = PlayerType::fromServerParam(sp);
  PlayerState p = standingPlayer();
  p.slots.left = p.slots.right = {LegCommand::Type::Dash, 100, 90};
  ASSERT_TRUE(applyDashEffect(p, t, sp, kNoNoise));
  // 1 * 100 * 0.4 * 0.006 = 0.24 along body + 90.
  EXPECT_NEAR(p.accel.x(), 0.0, 1e-12);
  EXPECT_NEAR(p.accel.y(), 0.24, 1e-12);
  EXPECT_DOUBLE_EQ(p.stamina, 8000 - 100);
  EXPECT_DOUBLE_EQ(p.body, 0.0);
}

TEST(DashFormula, UnequalLegsRotateTheBody) {
  const ServerParam sp;
  const PlayerType t = PlayerType::fromServerParam(sp);
  PlayerState p = standingPlayer();
  p.slots.left = {LegCommand::Type::Dash, 100, 0};
  p.slots.right = {LegCommand::Type::Dash, 50, 0};
  applyDashEffect(p, t, sp, kNoNoise);
  // left accel 0.6, right 0.3: omega = (0.6 - 0.3) / 0.6 = 0.5 rad; average accel 0.45; cost 75.
  EXPECT_NEAR(p.body, 0.5 * 180.0 / std::numbers::pi, 1e-9);
  EXPECT_NEAR(p.accel.x(), 0.45, 1e-12);
  EXPECT_DOUBLE_EQ(p.stamina, 8000 - 75);
}

TEST(DashFormula, ShortStaminaQuirkSplitsUnevenly) {
  const ServerParam sp;
  const PlayerType t = PlayerType::fromServerParam(sp);
  PlayerState p = standingPlayer();
  p.stamina = 30;  // + extra 50 = 80 < 100
  p.slots.left = p.slots.right = {LegCommand::Type::Dash, 100, 0};
  applyDashEffect(p, t, sp, kNoNoise);
  // left = 80 * 50/100 = 40; right = 80 * 50 / (40 + 50) = 44.44: powers 80 and 88.9.
  const double left = 80 * 0.006, right = 2 * (80.0 * 50 / 90) * 0.006;
  EXPECT_NEAR(p.accel.x(), (left + right) / 2, 1e-12);
  EXPECT_NEAR(p.body, (left - right) / 0.6 * 180 / std::numbers::pi, 1e-9);
  EXPECT_DOUBLE_EQ(p.stamina, 0.0);
}

TEST(TurnFormula, MomentOverInertia) {
  const ServerParam sp;
  const PlayerType t = PlayerType::fromServerParam(sp);
  EXPECT_NEAR(turnedBody(10, 60, 0.0, t, sp, kNoNoise), 70.0, 1e-12);
  EXPECT_NEAR(turnedBody(0, 180, 0.5, t, sp, kNoNoise), 180.0 / 3.5, 1e-12);
  EXPECT_NEAR(turnedBody(170, 300, 0.0, t, sp, kNoNoise), -10.0, 1e-12);  // clamped to 180, normalised
}

TEST(KickFormula, EffectivePowerAndNoiseRadius) {
  const ServerParam sp;
  const PlayerType t = PlayerType::fromServerParam(sp);
  PlayerState p = standingPlayer();
  p.pos = Vec2(0, 0);
  BallState ball;
  ball.pos = Vec2(0.6, 0);  // dist_ball = 0.6 - 0.385 = 0.215, straight ahead
  const KickResult k = kickAcceleration(p, ball, 100, 0, t, sp);
  const double eff = 100 * 0.027 * (1 - 0.25 * 0.215 / 0.7);
  EXPECT_NEAR(k.accel.x(), eff, 1e-12);
  EXPECT_NEAR(k.accel.y(), 0.0, 1e-12);
  EXPECT_NEAR(k.max_noise, 0.1 * 1.0 * ((0.5 + 0.25 * (0.215 / 0.7)) + 0.5), 1e-12);
  // Ball at 90 degrees: a quarter less from direction alone.
  ball.pos = Vec2(0, 0.385);
  const KickResult side = kickAcceleration(p, ball, 100, 45, t, sp);
  EXPECT_NEAR(side.accel.norm(), 2.7 * (1 - 0.25 * 0.5), 1e-9);
  EXPECT_NEAR(directionOf(side.accel).degrees(), 45.0, 1e-9);
}

TEST(MovementFormula, AccelClampSpeedClampPositionDecay) {
  const ServerParam sp;
  Vec2 pos(0, 0), vel(2.5, 0), accel(3.0, 0);
  // accel clamped to 2.7, vel 5.2 clamped to 3, moved 3, then decayed to 2.82.
  moveBody({pos, vel, accel, 0.085, 0.94, 0.0, 2.7, 3.0}, sp, kNoNoise);
  EXPECT_NEAR(pos.x(), 3.0, 1e-12);
  EXPECT_NEAR(vel.x(), 2.82, 1e-12);
  EXPECT_EQ(accel, Vec2(0, 0));
}

TEST(MovementFormula, GoalPostBouncesTheBall) {
  const ServerParam sp;
  // Aim straight at the centre of the post at (52.44, 7.07) from the left.
  Vec2 pos(51.0, 7.07), vel(2.0, 0), accel(0, 0);
  const bool hit = moveBody({pos, vel, accel, 0.085, 0.94, 0.0, 2.7, 3.0}, sp, kNoNoise);
  EXPECT_TRUE(hit);
  EXPECT_LT(vel.x(), 0.0);                      // reflected
  EXPECT_LT(pos.x(), 52.44 - 0.06 - 0.085 + 1e-6);  // never inside the post
}

TEST(StaminaFormula, RecoveryEffortCapacity) {
  const ServerParam sp;
  const PlayerType t = PlayerType::fromServerParam(sp);
  PlayerState p;
  p.stamina = 2000;  // below both thresholds (2400)
  p.effort = 0.9;
  p.recovery = 0.8;
  p.capacity = 10;
  updateStamina(p, t, sp);
  EXPECT_NEAR(p.recovery, 0.798, 1e-12);
  EXPECT_NEAR(p.effort, 0.895, 1e-12);
  EXPECT_NEAR(p.stamina, 2010, 1e-9);  // min(0.798 * 45, capacity 10)
  EXPECT_NEAR(p.capacity, 0, 1e-12);
  p.stamina = 5000;
  p.capacity = 1000;
  updateStamina(p, t, sp);
  EXPECT_NEAR(p.effort, 0.905, 1e-12);  // above effort_inc_thr (4800)
  EXPECT_NEAR(p.stamina, 5000 + 0.798 * 45, 1e-9);
}

}  // namespace
}  // namespace pg::server
