// UvA Trilearn Base 2003's choice of the interception point (WorldModel::predictCommandToInterceptBall,
// WorldModelPredict.cpp) as our player makes it: the first reachable point, or the point of the cycle
// before while it still qualifies, on hand-made worlds of the default player type (kickable distance
// 0.3 + 0.085 + 0.7 = 1.085 m) and the default server parameters (ball_decay 0.94).
#include <gtest/gtest.h>

#include <optional>
#include <utility>
#include <vector>

#include "skills/uva_interception_point.h"
#include "skills/uva_move_to_pos.h"
#include "worldmodel/ball_model.h"

namespace pg::skills {
namespace {

const ServerParam kServer{};

Self standing(const Vec2& pos, double body_deg) {
  Self self;
  self.pos = pos;
  self.vel = Vec2::Zero();
  self.body = AngleDeg(body_deg);
  self.effort = 1.0;
  return self;
}

Vec2 ballAt(const Vec2& pos, const Vec2& vel, int t) { return ballPositionAfter(pos, vel, t, kServer.ball_decay); }

// How far from the ball's position at cycle t UvA's forecast run of t cycles ends.
double endDistance(const Self& self, const Vec2& ball, const Vec2& vel, int t) {
  const Vec2 target = ballAt(ball, vel, t);
  return (uvaForecastRun(self, kServer, target, t).pos - target).norm();
}

// We stand at the origin facing +x; the ball comes from (12, 1.3) at (-1.2, -0.08), drawing nearer
// to our body line as it comes: the later we take it, the closer it passes our body.
const Vec2 kDiagonalBall(12.0, 1.3), kDiagonalVel(-1.2, -0.08);

TEST(UvaInterceptionPoint, WithoutAPreviousPointTheFirstReachableIsChosenNotALaterSaferOne) {
  const Self me = standing(Vec2::Zero(), 0.0);
  const UvaInterceptChoice c = chooseUvaInterceptionPoint(me, kServer, kDiagonalBall, kDiagonalVel, std::nullopt);
  EXPECT_EQ(c.first, 6);
  EXPECT_EQ(c.cycles, 6);
  EXPECT_LT((c.point - ballAt(kDiagonalBall, kDiagonalVel, 6)).norm(), 1e-9);
  // The safer chain runs on to cycle 14, where the run ends 0.53 m from the ball against 1.00 m at
  // cycle 6, and stops there: its end lies within 0.50 kickable distances (0.54 m), UvA's bound.
  EXPECT_EQ(c.safer, 14);
  const double at_first = endDistance(me, kDiagonalBall, kDiagonalVel, 6);
  const double at_safer = endDistance(me, kDiagonalBall, kDiagonalVel, 14);
  EXPECT_LT(at_safer, at_first);
  EXPECT_GT(at_first, 0.70 * me.kickableArea(kServer));  // the first could not even serve as an old point
  EXPECT_LT(at_safer, 0.50 * me.kickableArea(kServer));
  EXPECT_EQ(c.old, -1);
}

TEST(UvaInterceptionPoint, APreviousPointOnTheSaferChainIsCarriedAlongItToItsEnd) {
  // The point chosen the cycle before is where the ball is at cycle 9: it qualifies as the old point
  // (the run ends 0.73 m from it, under 0.70 * 1.085 = 0.76 m; the ball still moves at 0.73
  // m/cycle, over 0.6), and each following cycle of the safer chain is the one right after it, so
  // the old point moves with the chain (UvA: iOldIntercept == iMinCyclesBall - 1) up to cycle 14.
  const Self me = standing(Vec2::Zero(), 0.0);
  const Vec2 previous = ballAt(kDiagonalBall, kDiagonalVel, 9);
  const UvaInterceptChoice c = chooseUvaInterceptionPoint(me, kServer, kDiagonalBall, kDiagonalVel, previous);
  EXPECT_EQ(c.first, 6);
  EXPECT_EQ(c.old, 14);
  EXPECT_EQ(c.safer, 14);
  EXPECT_EQ(c.cycles, 14);
  EXPECT_LT((c.point - ballAt(kDiagonalBall, kDiagonalVel, 14)).norm(), 1e-9);
}

// The ball comes from (10, 0.6) straight along x at 1.2 m/cycle; we stand at the origin facing +x.
// Runs planned to arrive at cycles 5..11 all end 0.6-0.7 m from the ball (its offset from our line).
const Vec2 kStraightBall(10.0, 0.6), kStraightVel(-1.2, 0.0);

// Plays `cycles` cycles of UvA's intercept on our forecast physics (the ball noise-free, no
// interceptClose): each cycle the point is chosen (with or without the one of the cycle before)
// and one move-to-pos command towards it is executed. Returns the cycle at which the ball first lies
// within the kickable distance, and records the points chosen.
struct Chase {
  int kickable_at = -1;
  Vec2 ball_then = Vec2::Zero();
  std::vector<Vec2> points;
};

Chase chase(bool with_memory) {
  Self me = standing(Vec2::Zero(), 0.0);
  Vec2 ball = kStraightBall, vel = kStraightVel;
  std::optional<Vec2> previous;
  Chase out;
  for (int cycle = 0; cycle < 20; ++cycle) {
    if ((me.pos - ball).norm() < me.kickableArea(kServer)) {
      out.kickable_at = cycle;
      out.ball_then = ball;
      return out;
    }
    const std::optional<Vec2> remembered = with_memory ? previous : std::nullopt;
    const UvaInterceptChoice c = chooseUvaInterceptionPoint(me, kServer, ball, vel, remembered);
    previous = c.point;
    out.points.push_back(c.point);
    uvaPredictStep(me, uvaMoveToPos(me, kServer, c.point, c.cycles), kServer);
    ball += vel;
    vel *= kServer.ball_decay;
  }
  return out;
}

TEST(UvaInterceptionPoint, ThePreviousPointIsKeptAcrossCyclesSoTheBallIsTakenLater) {
  // Re-planned from scratch every cycle, the run goes for the first reachable point, where the ball
  // is at cycle 5 (x = 4.68), and gets it there.
  const Chase fresh = chase(false);
  ASSERT_EQ(fresh.kickable_at, 5);
  EXPECT_NEAR(fresh.ball_then.x(), 4.68, 0.01);
  // With UvA's memory: in cycle 1 the first point is no old point (the run to it would end more than
  // 0.76 m from the ball), but the ball passes within 1 m of it a cycle later (x = 3.80), which does
  // qualify; from then on the player keeps that point and takes the ball a cycle later, 0.88 m
  // further back.
  const Chase kept = chase(true);
  ASSERT_EQ(kept.kickable_at, 6);
  EXPECT_NEAR(kept.ball_then.x(), 3.80, 0.01);
  ASSERT_GE(kept.points.size(), 5u);
  for (std::size_t i = 2; i < kept.points.size(); ++i)
    EXPECT_LT((kept.points[i] - kept.points[1]).norm(), 1e-6) << "cycle " << i;
}

TEST(UvaInterceptionPoint, ThePreviousPointIsForgottenAfterTwoCyclesWithoutAnIntercept) {
  // UvA: reset when (now - time of the last intercept) > 2, counted as its Time counts.
  UvaInterceptMemory memory{Vec2(3.0, 1.0), GameTime{100, 0}};
  EXPECT_TRUE(rememberedPoint(memory, GameTime{101, 0}).has_value());
  EXPECT_TRUE(rememberedPoint(memory, GameTime{102, 0}).has_value());
  EXPECT_FALSE(rememberedPoint(memory, GameTime{103, 0}).has_value());
  // With the clock stopped (a dead ball), the stoppage steps count.
  memory.when = GameTime{100, 4};
  EXPECT_TRUE(rememberedPoint(memory, GameTime{100, 6}).has_value());
  EXPECT_FALSE(rememberedPoint(memory, GameTime{100, 7}).has_value());
  EXPECT_FALSE(rememberedPoint(UvaInterceptMemory{}, GameTime{100, 0}).has_value());
}

TEST(UvaInterceptionPoint, TheEarliestIsChosenWhenItIsTheOnlyReachableOne) {
  // At (0, 31) facing +y, the ball at (-0.8, 30) crossing at 1.6 m/cycle towards the touch line: it
  // is reachable at cycle 1 only, and at cycle 2 lies beyond 33 m (the field less UvA's 1 m
  // margin), where UvA's scan stops. A previous point further along the path changes nothing.
  const Self me = standing(Vec2(0.0, 31.0), 90.0);
  const Vec2 ball(-0.8, 30.0), vel(0.0, 1.6);
  for (const std::optional<Vec2>& previous : {std::optional<Vec2>(), std::optional<Vec2>(ballAt(ball, vel, 2))}) {
    const UvaInterceptChoice c = chooseUvaInterceptionPoint(me, kServer, ball, vel, previous);
    EXPECT_EQ(c.first, 1);
    EXPECT_EQ(c.cycles, 1);
    EXPECT_EQ(c.old, -1);
    EXPECT_LT((c.point - ballAt(ball, vel, 1)).norm(), 1e-9);
  }
  // Nothing reachable (a ball running away at 2.5 m/cycle): UvA runs for the ball's position in 100
  // cycles, with the power that gets there in 100 cycles.
  const UvaInterceptChoice away = chooseUvaInterceptionPoint(standing(Vec2::Zero(), 0.0), kServer, Vec2(20.0, 0.0),
                                                             Vec2(2.5, 0.0), std::nullopt);
  EXPECT_EQ(away.first, -1);
  EXPECT_EQ(away.cycles, 100);
  EXPECT_NEAR(away.point.x(), ballAt(Vec2(20.0, 0.0), Vec2(2.5, 0.0), 100).x(), 1e-9);
}

TEST(UvaInterceptionPoint, TheOldPointTakesTheOriginalsConstants) {
  const Self me = standing(Vec2::Zero(), 0.0);
  const Vec2 at8 = ballAt(kStraightBall, kStraightVel, 8);
  // Within 1.0 m of the previous point (UvA: min(1.0, the nearest so far)): 0.95 m beside the ball's
  // path is kept, 1.05 m is not (then the first reachable, cycle 5).
  EXPECT_EQ(chooseUvaInterceptionPoint(me, kServer, kStraightBall, kStraightVel, at8 + Vec2(0.0, 0.95)).cycles, 8);
  EXPECT_EQ(chooseUvaInterceptionPoint(me, kServer, kStraightBall, kStraightVel, at8 + Vec2(0.0, 1.05)).cycles, 5);
  // The run must end within 0.70 kickable distances (0.76 m): the ball on a line 0.74 m beside ours
  // qualifies, 0.78 m does not.
  for (const auto& [offset, expected] : {std::pair{0.74, 8}, std::pair{0.78, 5}}) {
    const Vec2 ball(10.0, offset);
    const Vec2 previous = ballAt(ball, kStraightVel, 8);
    EXPECT_EQ(chooseUvaInterceptionPoint(me, kServer, ball, kStraightVel, previous).cycles, expected) << offset;
  }
  // The ball must be faster than 0.6 m/cycle there: from (4.3, 0.6) at 0.7 m/cycle it comes to the
  // previous point at cycle 4 at 0.58 m/cycle, so the old point is cycle 3 (0.62 m/cycle, 0.58 m
  // from it), not 4.
  const Vec2 slow_ball(4.3, 0.6), slow_vel(-0.7, 0.0);
  const UvaInterceptChoice slow =
      chooseUvaInterceptionPoint(me, kServer, slow_ball, slow_vel, ballAt(slow_ball, slow_vel, 4));
  EXPECT_EQ(slow.old, 3);
  EXPECT_EQ(slow.cycles, 3);
}

}  // namespace
}  // namespace pg::skills
