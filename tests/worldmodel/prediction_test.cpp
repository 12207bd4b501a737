#include <gtest/gtest.h>

#include "worldmodel/ball_model.h"
#include "worldmodel/intercept.h"

namespace pg {
namespace {

TEST(BallModel, PositionAndVelocityNCyclesAhead) {
  // By hand: v0 = (2, 0), decay 0.94: positions 2, 2 + 1.88 = 3.88, 3.88 + 1.7672 = 5.6472.
  const Vec2 p = ballPositionAfter(Vec2(1, 1), Vec2(2, 0), 3, 0.94);
  EXPECT_NEAR(p.x(), 1 + 5.6472, 1e-9);
  EXPECT_NEAR(p.y(), 1, 1e-12);
  EXPECT_NEAR(ballVelocityAfter(Vec2(2, 0), 3, 0.94).x(), 2 * 0.830584, 1e-9);
  EXPECT_EQ(ballPositionAfter(Vec2(1, 1), Vec2(2, 0), 0, 0.94), Vec2(1, 1));
  EXPECT_NEAR(ballFinalDistance(3.0, 0.94), 50.0, 1e-9);
  EXPECT_NEAR(ballTravelDistance(2.0, 3, 0.94), 5.6472, 1e-9);
  // Loop equivalence over many steps.
  Vec2 pos(0, 0), vel(1.5, -0.7);
  for (int i = 0; i < 17; ++i) { pos += vel; vel *= 0.94; }
  EXPECT_NEAR((ballPositionAfter(Vec2(0, 0), Vec2(1.5, -0.7), 17, 0.94) - pos).norm(), 0.0, 1e-9);
}

TEST(BallModel, FirstSpeedForArrivalAndCyclesToTravel) {
  const double v0 = ballFirstSpeedForArrival(20.0, 1.0, 0.94);
  EXPECT_NEAR(v0, 2.2, 1e-12);
  const int n = ballCyclesToTravel(20.0, v0, 0.94);
  ASSERT_GT(n, 0);
  EXPECT_GE(ballTravelDistance(v0, n, 0.94), 20.0 - 1e-9);
  EXPECT_LT(ballTravelDistance(v0, n - 1, 0.94), 20.0);
  EXPECT_EQ(ballCyclesToTravel(60.0, 3.0, 0.94), -1);  // a 3 m/cycle ball stops after 50 m
}

TEST(Intercept, CloserPlayerIsFaster) {
  const ServerParam sp;
  const PlayerType type = PlayerType::fromServerParam(sp);
  const Vec2 ball(0, 0), ball_vel(1.0, 0.0);
  int previous = -1;
  for (double d : {0.5, 3.0, 8.0, 15.0, 25.0}) {
    InterceptInput who;
    who.pos = Vec2(5.0, d);  // beside the ball's path
    who.body = AngleDeg(-90.0);
    const auto r = estimateIntercept(who, type, sp, ball, ball_vel);
    ASSERT_GE(r.cycles, 0) << d;
    EXPECT_GE(r.cycles, previous) << d;
    previous = r.cycles;
  }
  // Already in kick range: 0 cycles.
  InterceptInput at_ball;
  at_ball.pos = Vec2(0.5, 0.0);
  EXPECT_EQ(estimateIntercept(at_ball, type, sp, ball, Vec2::Zero()).cycles, 0);
  // Facing away costs turning cycles.
  InterceptInput facing, away;
  facing.pos = away.pos = Vec2(-10, 0);
  facing.body = AngleDeg(0.0);
  away.body = AngleDeg(180.0);
  const int t_facing = estimateIntercept(facing, type, sp, ball, Vec2::Zero()).cycles;
  const int t_away = estimateIntercept(away, type, sp, ball, Vec2::Zero()).cycles;
  EXPECT_GT(t_away, t_facing);
  // A plain run of 10 - 1.085 m at up to 1.0 m/cycle takes about 10 cycles.
  EXPECT_GE(t_facing, 9);
  EXPECT_LE(t_facing, 12);
}

TEST(Intercept, TurnCycles) {
  const ServerParam sp;
  const PlayerType type = PlayerType::fromServerParam(sp);
  EXPECT_EQ(turnCyclesNeeded(5.0, 0.0, type, sp, 10.0), 0);
  EXPECT_EQ(turnCyclesNeeded(170.0, 0.0, type, sp, 1.0), 1);
  // At speed 0.5 one turn gives at most 180/3.5 = 51.4 degrees; speed decays 0.4 per cycle.
  EXPECT_EQ(turnCyclesNeeded(60.0, 0.5, type, sp, 1.0), 2);
}

}  // namespace
}  // namespace pg
