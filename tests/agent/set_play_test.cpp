#include <gtest/gtest.h>

#include "agent/decision.h"
#include "agent/set_play.h"
#include "decision_test_support.h"

namespace pg {
namespace {

using test::mate;
using test::playOn;

struct SetPlayTest : ::testing::Test {
  FormationSet formations = test::projectFormations();
  test::ScriptedPassSelector passes{PassDecision{true, 0, Vec2::Zero()}};
  std::mt19937_64 rng{1};
  Intent run(const Situation& s) {
    DecisionContext c{formations, passes, rng, {}};
    return decide(s, c);
  }
};

TEST_F(SetPlayTest, NearestPlayerTakesOurKickIn) {
  Situation s = playOn(11, Vec2(10.0, 25.0), Vec2(15.0, 34.0));
  s.mode = PlayMode::KickInLeft;
  s.cycles_in_mode = 2;
  s.teammates = {mate(9, Vec2(5.0, 22.0)), mate(10, Vec2(20.0, 10.0))};
  EXPECT_TRUE(isSetPlayTaker(s, 30));
  const Intent go = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::InterceptBall>(go));
  EXPECT_TRUE(std::get<intent::InterceptBall>(go).urgent);  // the kick must not wait for stamina
  // Once at the ball it kicks as in play on (11 is a forward: shoot).
  s.ball_kickable = true;
  EXPECT_TRUE(std::holds_alternative<intent::Shoot>(run(s)));
  // Player 9 is not the nearest and takes its position.
  Situation other = s;
  other.self_unum = 9;
  other.self_pos = Vec2(5.0, 22.0);
  other.ball_kickable = false;
  other.teammates = {mate(11, Vec2(10.0, 25.0)), mate(10, Vec2(20.0, 10.0))};
  EXPECT_FALSE(isSetPlayTaker(other, 30));
  EXPECT_TRUE(std::holds_alternative<intent::GoTo>(run(other)));
}

TEST_F(SetPlayTest, MidfielderTakingASetPlayUsesThePassChoice) {
  Situation s = playOn(8, Vec2(0.0, 33.0), Vec2(0.3, 33.5));
  s.mode = PlayMode::KickInLeft;
  s.ball_kickable = true;
  EXPECT_TRUE(std::holds_alternative<intent::Dribble>(run(s)));
  EXPECT_EQ(passes.calls, 1);
}

TEST_F(SetPlayTest, NearTiesBothGo) {
  // 11 is 1 m nearer than 9 by 9's model: too close to call, both go; 3 m nearer: 9 stays.
  Situation s = playOn(9, Vec2(15.0, 20.0), Vec2(15.0, 34.0));
  s.mode = PlayMode::CornerKickLeft;
  s.cycles_in_mode = 1;
  s.teammates = {mate(11, Vec2(15.0, 21.0))};
  EXPECT_TRUE(isSetPlayTaker(s, 30));
  s.teammates = {mate(11, Vec2(15.0, 23.0))};
  EXPECT_FALSE(isSetPlayTaker(s, 30));
}

TEST_F(SetPlayTest, SecondNearestGoesWhenTheKickIsOverdue) {
  Situation s = playOn(9, Vec2(5.0, 22.0), Vec2(15.0, 34.0));
  s.mode = PlayMode::FreeKickLeft;
  s.teammates = {mate(11, Vec2(10.0, 25.0)), mate(10, Vec2(30.0, 10.0))};
  s.cycles_in_mode = 10;
  EXPECT_FALSE(isSetPlayTaker(s, 30));
  s.cycles_in_mode = 30;
  EXPECT_TRUE(isSetPlayTaker(s, 30));
  // The third nearest still stays.
  s.teammates.push_back(mate(7, Vec2(12.0, 30.0)));
  EXPECT_FALSE(isSetPlayTaker(s, 30));
}

TEST_F(SetPlayTest, GoalieTakesOnlySetPlaysInItsArea) {
  Situation g = playOn(1, Vec2(-49.0, 0.0), Vec2(-47.0, 9.16));
  g.mode = PlayMode::GoalKickLeft;
  g.teammates = {mate(2, Vec2(-32.0, -6.0)), mate(3, Vec2(-32.0, 6.0))};
  EXPECT_TRUE(isSetPlayTaker(g, 30));
  // A free kick at midfield: the goalie is never the taker, and the field player nearest goes
  // even though the goalie would be nearer.
  Situation f = playOn(3, Vec2(-30.0, 6.0), Vec2(-35.5, 10.0));
  f.mode = PlayMode::FreeKickLeft;
  f.teammates = {mate(1, Vec2(-36.0, 9.0), -1, true), mate(2, Vec2(-32.0, -6.0))};
  EXPECT_FALSE(inOwnPenaltyArea(f.ball_pos));
  EXPECT_TRUE(isSetPlayTaker(f, 30));
  Situation gf = playOn(1, Vec2(-36.0, 9.0), Vec2(-35.5, 10.0));
  gf.mode = PlayMode::FreeKickLeft;
  EXPECT_FALSE(isSetPlayTaker(gf, 30));
}

TEST_F(SetPlayTest, OurKickOffIsTakenByTheNearest) {
  Situation s = playOn(10, formations.kickOff().home[9], Vec2(0.0, 0.0));
  s.mode = PlayMode::KickOffLeft;
  s.teammates = {mate(11, formations.kickOff().home[10])};
  EXPECT_TRUE(std::holds_alternative<intent::InterceptBall>(run(s)));
  // Everyone else stays in our half.
  Situation o = playOn(11, formations.kickOff().home[10], Vec2(0.0, 0.0));
  o.mode = PlayMode::KickOffLeft;
  o.teammates = {mate(10, formations.kickOff().home[9])};
  const Intent i = run(o);
  if (const auto* go = std::get_if<intent::GoTo>(&i)) EXPECT_LE(go->pos.x(), -0.5);
  else EXPECT_TRUE(std::holds_alternative<intent::FaceBall>(i));
}

TEST_F(SetPlayTest, KickOffTakerFollowsTheFormationEvenWithStalePositions) {
  EXPECT_EQ(kickOffTaker(formations), 10);
  // Player 10's world model still places it far away and a teammate next to the centre spot.
  Situation s = playOn(10, Vec2(40.0, 10.0), Vec2(0.0, 0.0));
  s.mode = PlayMode::KickOffLeft;
  s.teammates = {mate(7, Vec2(-1.0, 1.0))};
  EXPECT_TRUE(std::holds_alternative<intent::InterceptBall>(run(s)));
}

TEST_F(SetPlayTest, TheirSetPlayKeepsTheDistance) {
  // The ball lies near player 7's strategic position; it must stand at least 9.15 m away.
  Situation s = playOn(7, Vec2(-14.0, -7.0), Vec2(-12.0, -6.0));
  s.mode = PlayMode::FreeKickRight;
  s.self_intercept_cycles = 1;  // it would be fastest in play on, but this is their kick
  const Intent i = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::GoTo>(i));
  EXPECT_GE((std::get<intent::GoTo>(i).pos - s.ball_pos).norm(), 9.15);
  // Their kick-off: never inside the centre circle or their half.
  s.mode = PlayMode::KickOffRight;
  s.ball_pos = Vec2(0.0, 0.0);
  s.self_unum = 10;
  s.self_pos = Vec2(-1.0, 0.0);
  const Intent k = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::GoTo>(k));
  EXPECT_GE(std::get<intent::GoTo>(k).pos.norm(), 9.15);
  EXPECT_LE(std::get<intent::GoTo>(k).pos.x(), 0.0);
  // A midfielder whose strategic spot lies just across the halfway line, near the ball.
  s.self_unum = 8;
  s.ball_pos = Vec2(0.0, 0.0);
  s.self_pos = Vec2(-20.0, 0.0);
  const Intent m = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::GoTo>(m));
  EXPECT_GE(std::get<intent::GoTo>(m).pos.norm(), 9.15);
  EXPECT_LE(std::get<intent::GoTo>(m).pos.x(), 0.0);
}

TEST_F(SetPlayTest, KeepAwayGeometry) {
  EXPECT_EQ(keepAwayFromBall(Vec2(20.0, 0.0), Vec2(0.0, 0.0)), Vec2(20.0, 0.0));
  const Vec2 p = keepAwayFromBall(Vec2(3.0, 4.0), Vec2(0.0, 0.0), 10.0);
  EXPECT_NEAR(p.x(), 6.0, 1e-12);
  EXPECT_NEAR(p.y(), 8.0, 1e-12);
  // On the ball itself: back towards our goal.
  EXPECT_EQ(keepAwayFromBall(Vec2(1.0, 1.0), Vec2(1.0, 1.0), 10.0), Vec2(-9.0, 1.0));
}

}  // namespace
}  // namespace pg
