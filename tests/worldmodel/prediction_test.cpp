#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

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

// The estimate as it was before cycles were skipped: every cycle evaluated. The fast one must give
// exactly the same answer (cycles and ball position) on random situations, near and far.
InterceptResult interceptEvaluatingEveryCycle(const InterceptInput& who, const PlayerType& type, const ServerParam& sp,
                                              const Vec2& ball_pos, const Vec2& ball_vel, int max_cycles) {
  max_cycles = std::clamp(max_cycles, 0, 200);
  std::vector<double> dash(static_cast<std::size_t>(max_cycles) + 1, 0.0);
  const double accel = std::min(sp.max_dash_power * type.dash_power_rate * type.effort_max, sp.player_accel_max);
  double run_speed = 0.0, covered = 0.0;
  for (int k = 1; k <= max_cycles; ++k) {
    run_speed = std::min(run_speed + accel, type.player_speed_max);
    covered += run_speed;
    run_speed *= type.player_decay;
    dash[static_cast<std::size_t>(k)] = covered;
  }
  const double speed = who.vel.norm();
  Vec2 ball = ball_pos, bvel = ball_vel, drift = who.pos, pvel = who.vel;
  for (int t = 0; t <= max_cycles; ++t) {
    if (t > 0) {
      ball += bvel;
      bvel *= sp.ball_decay;
      drift += pvel;
      pvel *= type.player_decay;
    }
    const Vec2 to_ball = ball - drift;
    const double dist = to_ball.norm();
    const double gap = dist - who.control_radius;
    if (gap <= 0.0) return {t, ball};
    const int min_turns = who.body ? 0 : 1;
    if (t - min_turns <= 0 || dash[static_cast<std::size_t>(t - min_turns)] < gap) continue;
    int turns = 1;
    if (who.body) {
      const double angle = (directionOf(to_ball) - *who.body).abs();
      const double tolerance = std::max(std::atan2(who.control_radius, dist) * kDegPerRad, 3.0);
      turns = turnCyclesNeeded(angle, speed, type, sp, tolerance);
    }
    const int dashes = t - turns;
    if (dashes > 0 && dash[static_cast<std::size_t>(dashes)] >= gap) return {t, ball};
  }
  InterceptResult result;
  result.ball_pos = ball;
  return result;
}

TEST(Intercept, SkippingHopelessCyclesChangesNoAnswer) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-60.0, 60.0), y(-40.0, 40.0), v(-3.0, 3.0), pv(-1.0, 1.0),
      angle(-180.0, 180.0);
  const ServerParam sp;
  PlayerType fast = PlayerType::fromServerParam(sp);
  PlayerType slow = fast;
  slow.player_speed_max = 0.6;
  slow.player_decay = 0.3;
  int found = 0;
  for (int i = 0; i < 20000; ++i) {
    InterceptInput who;
    who.pos = Vec2(x(rng), y(rng));
    who.vel = Vec2(pv(rng), pv(rng));
    if (i % 3 != 0) who.body = AngleDeg(angle(rng));
    who.control_radius = i % 2 ? 1.085 : 1.2;
    // Balls near the player as well as far, slow and fast.
    const Vec2 ball = i % 4 == 0 ? who.pos + Vec2(v(rng), v(rng)) : Vec2(x(rng), y(rng));
    const Vec2 ball_vel = i % 5 == 0 ? Vec2::Zero() : Vec2(v(rng), v(rng));
    const PlayerType& type = i % 7 == 0 ? slow : fast;
    const int horizon = i % 11 == 0 ? 200 : 60;
    const InterceptResult a = estimateIntercept(who, type, sp, ball, ball_vel, horizon);
    const InterceptResult b = interceptEvaluatingEveryCycle(who, type, sp, ball, ball_vel, horizon);
    ASSERT_EQ(a.cycles, b.cycles) << i;
    ASSERT_EQ(a.ball_pos.x(), b.ball_pos.x()) << i;
    ASSERT_EQ(a.ball_pos.y(), b.ball_pos.y()) << i;
    found += a.cycles >= 0 ? 1 : 0;
  }
  EXPECT_GT(found, 2000);  // reachable and unreachable balls both covered
  EXPECT_LT(found, 18000);
}

// A cycle's estimates share one cache (the ball's path, each type's dash reach): the answers are those
// of estimates without it, whatever the order of balls, types and horizons.
TEST(Intercept, ASharedCacheChangesNoAnswer) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> x(-60.0, 60.0), y(-40.0, 40.0), v(-3.0, 3.0), pv(-1.0, 1.0),
      angle(-180.0, 180.0);
  const ServerParam sp;
  std::vector<PlayerType> types(3, PlayerType::fromServerParam(sp));
  types[1].player_speed_max = 0.6;
  types[1].player_decay = 0.3;
  types[2].dash_power_rate = 0.008;
  InterceptCache cache;
  int found = 0, estimates = 0;
  Vec2 ball = Vec2::Zero(), ball_vel = Vec2::Zero();
  for (int cycle = 0; cycle < 2000; ++cycle) {
    // A new ball most cycles; now and then the same one again, as in a cycle without a see.
    if (cycle % 5 != 4) {
      ball = Vec2(x(rng), y(rng));
      ball_vel = cycle % 7 == 0 ? Vec2::Zero() : Vec2(v(rng), v(rng));
    }
    for (int k = 0; k < 6; ++k, ++estimates) {
      InterceptInput who;
      who.pos = k % 3 == 0 ? ball + Vec2(v(rng), v(rng)) : Vec2(x(rng), y(rng));
      who.vel = Vec2(pv(rng), pv(rng));
      if (k % 4 != 0) who.body = AngleDeg(angle(rng));
      const PlayerType& type = types[static_cast<std::size_t>((cycle + k) % 3)];
      const int horizon = k == 5 ? 200 : static_cast<int>(rng() % 61);
      const InterceptResult shared = estimateIntercept(who, type, sp, ball, ball_vel, horizon, &cache);
      const InterceptResult alone = estimateIntercept(who, type, sp, ball, ball_vel, horizon);
      ASSERT_EQ(shared.cycles, alone.cycles) << cycle << ' ' << k;
      ASSERT_EQ(shared.ball_pos.x(), alone.ball_pos.x()) << cycle << ' ' << k;
      ASSERT_EQ(shared.ball_pos.y(), alone.ball_pos.y()) << cycle << ' ' << k;
      const InterceptResult reference = interceptEvaluatingEveryCycle(who, type, sp, ball, ball_vel, horizon);
      ASSERT_EQ(shared.cycles, reference.cycles) << cycle << ' ' << k;
      ASSERT_EQ(shared.ball_pos.x(), reference.ball_pos.x()) << cycle << ' ' << k;
      found += shared.cycles >= 0 ? 1 : 0;
    }
  }
  EXPECT_GT(found, estimates / 10);  // reachable and unreachable balls both covered
  EXPECT_LT(found, estimates * 9 / 10);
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
