#include <gtest/gtest.h>

#include "agent/decision.h"
#include "decision_test_support.h"
#include "formations/strategic_position.h"

namespace pg {
namespace {

using test::mate;
using test::playOn;

struct DecisionTest : ::testing::Test {
  FormationSet formations = test::projectFormations();
  test::ScriptedPassSelector passes{PassDecision{false, 10, Vec2(20.0, 5.0)}};
  std::mt19937_64 rng{42};
  Intent run(const Situation& s) {
    DecisionContext c{formations, passes, rng, {}};
    return decide(s, c);
  }
};

TEST_F(DecisionTest, BeforeKickOffMovesToTheKickOffFormationThenWaits) {
  Situation s = playOn(8, Vec2(-24.0, -37.0), Vec2(0.0, 0.0));
  s.mode = PlayMode::BeforeKickOff;
  const Intent first = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::Teleport>(first));
  EXPECT_EQ(std::get<intent::Teleport>(first).pos, formations.kickOff().home[7]);
  s.self_pos = formations.kickOff().home[7];
  EXPECT_TRUE(std::holds_alternative<intent::FaceBall>(run(s)));
}

TEST_F(DecisionTest, AfterAGoalMovesToTheKickOffFormation) {
  Situation s = playOn(4, Vec2(10.0, 10.0), Vec2(52.0, 1.0));
  s.mode = PlayMode::GoalLeft;
  const Intent i = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::Teleport>(i));
  EXPECT_EQ(std::get<intent::Teleport>(i).pos, formations.kickOff().home[3]);
}

TEST_F(DecisionTest, FastestTeammateInterceptsOthersPosition) {
  Situation s = playOn(7, Vec2(-10.0, -5.0), Vec2(0.0, 0.0));
  s.self_intercept_cycles = 8;
  s.teammates = {mate(8, Vec2(-5.0, 3.0), 5), mate(10, Vec2(4.0, -7.0), 12)};
  // 8 is faster: 7 goes to its strategic position.
  EXPECT_TRUE(std::holds_alternative<intent::GoTo>(run(s)));
  s.self_intercept_cycles = 4;
  const Intent chase = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::InterceptBall>(chase));
  EXPECT_FALSE(std::get<intent::InterceptBall>(chase).urgent);  // in play it keeps a stamina reserve
  // A tie: both go (neither waits for the other).
  s.self_intercept_cycles = 5;
  EXPECT_TRUE(std::holds_alternative<intent::InterceptBall>(run(s)));
}

TEST_F(DecisionTest, WithoutInterceptEstimatesTheNearestGoes) {
  Situation s = playOn(7, Vec2(-10.0, -5.0), Vec2(0.0, 0.0));
  s.teammates = {mate(8, Vec2(-2.0, 1.0))};
  EXPECT_FALSE(selfInterceptsBall(s));
  s.self_pos = Vec2(-1.0, 0.5);
  EXPECT_TRUE(selfInterceptsBall(s));
}

TEST_F(DecisionTest, GoalieDoesNotCountOutsideItsArea) {
  // Ball at midfield: the goalie's estimate does not stop a field player from going.
  Situation s = playOn(3, Vec2(-20.0, 0.0), Vec2(-10.0, 0.0));
  s.self_intercept_cycles = 12;
  s.teammates = {mate(1, Vec2(-45.0, 0.0), 3, true)};
  EXPECT_TRUE(selfInterceptsBall(s));
  // Inside our penalty area it does.
  s.ball_pos = Vec2(-44.0, 0.0);
  EXPECT_FALSE(selfInterceptsBall(s));
  // And the goalie itself stays home when the ball is far away, even when it is fastest.
  Situation g = playOn(1, Vec2(-49.0, 0.0), Vec2(-20.0, 0.0));
  g.self_intercept_cycles = 3;
  EXPECT_FALSE(std::holds_alternative<intent::InterceptBall>(run(g)));
  g.ball_pos = Vec2(-45.0, 2.0);
  EXPECT_TRUE(std::holds_alternative<intent::InterceptBall>(run(g)));
}

TEST_F(DecisionTest, MidfielderWithTheBallAsksThePassSelector) {
  Situation s = playOn(8, Vec2(-5.0, 5.0), Vec2(-4.5, 5.0));
  s.ball_kickable = true;
  s.teammates = {mate(10, Vec2(20.0, 5.0)), mate(6, Vec2(-10.0, -20.0))};
  const Intent i = run(s);
  EXPECT_EQ(passes.calls, 1);
  EXPECT_EQ(passes.last_teammates, 2u);
  ASSERT_TRUE(std::holds_alternative<intent::Pass>(i));
  EXPECT_EQ(std::get<intent::Pass>(i).receiver_unum, 10);
  EXPECT_EQ(std::get<intent::Pass>(i).target, Vec2(20.0, 5.0));
}

TEST_F(DecisionTest, MidfielderChoosingSelfDribbles) {
  test::ScriptedPassSelector self_choice{PassDecision{true, 6, Vec2(-5.0, 5.0)}};
  Situation s = playOn(6, Vec2(-5.0, 5.0), Vec2(-4.5, 5.0));
  s.ball_kickable = true;
  DecisionContext c{formations, self_choice, rng, {}};
  EXPECT_TRUE(std::holds_alternative<intent::Dribble>(decide(s, c)));
}

TEST_F(DecisionTest, NonMidfielderWithTheBallShootsAtARandomCorner) {
  int upper = 0, lower = 0;
  for (int unum : {2, 3, 4, 5, 10, 11}) {
    for (int k = 0; k < 20; ++k) {
      Situation s = playOn(unum, Vec2(-20.0, 0.0), Vec2(-19.5, 0.0));
      s.ball_kickable = true;
      const Intent i = run(s);
      ASSERT_TRUE(std::holds_alternative<intent::Shoot>(i)) << "player " << unum;
      const Vec2 t = std::get<intent::Shoot>(i).target;
      EXPECT_DOUBLE_EQ(t.x(), 52.5);
      EXPECT_NEAR(std::fabs(t.y()), 7.01 - 0.7, 1e-9);
      (t.y() < 0 ? upper : lower)++;
    }
  }
  EXPECT_EQ(passes.calls, 0);
  EXPECT_GT(upper, 20);
  EXPECT_GT(lower, 20);
}

TEST_F(DecisionTest, ShotCornersFollowTheSeed) {
  auto corners = [&](std::uint64_t seed) {
    std::mt19937_64 g(seed);
    std::vector<double> ys;
    for (int k = 0; k < 16; ++k) {
      Situation s = playOn(10, Vec2(30.0, 0.0), Vec2(30.5, 0.0));
      s.ball_kickable = true;
      DecisionContext c{formations, passes, g, {}};
      ys.push_back(std::get<intent::Shoot>(decide(s, c)).target.y());
    }
    return ys;
  };
  EXPECT_EQ(corners(7), corners(7));
  EXPECT_NE(corners(7), corners(8));
}

// A ball last touched by a teammate would be a back pass if caught: the goalie kicks it away instead,
// or goes to it when it is not yet at its feet.
TEST_F(DecisionTest, GoalieDoesNotCatchABackPass) {
  Situation s = playOn(1, Vec2(-50.0, 0.0), Vec2(-49.5, 0.5));
  s.ball_catchable = true;
  s.ball_kickable = true;
  s.ball_last_touched_by_us = true;
  EXPECT_TRUE(std::holds_alternative<intent::Clear>(run(s)));
  s.ball_kickable = false;
  s.ball_pos = Vec2(-49.0, 0.8);
  s.self_intercept_cycles = 1;
  EXPECT_TRUE(std::holds_alternative<intent::InterceptBall>(run(s)));
  s.ball_last_touched_by_us = false;
  EXPECT_TRUE(std::holds_alternative<intent::Catch>(run(s)));
}

TEST_F(DecisionTest, GoalieCatchesThenClears) {
  Situation s = playOn(1, Vec2(-50.0, 0.0), Vec2(-49.5, 0.5));
  s.ball_catchable = true;
  s.ball_kickable = true;
  EXPECT_TRUE(std::holds_alternative<intent::Catch>(run(s)));
  // Holding the ball (our free kick in the area): waits a moment, then clears up a wing.
  s.mode = PlayMode::FreeKickLeft;
  s.ball_catchable = false;
  s.cycles_in_mode = 1;
  EXPECT_TRUE(std::holds_alternative<intent::FaceBall>(run(s)));
  s.cycles_in_mode = 6;
  const Intent i = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::Clear>(i));
  EXPECT_GT(std::get<intent::Clear>(i).target.x(), -10.0);
  EXPECT_GT(std::fabs(std::get<intent::Clear>(i).target.y()), 20.0);
}

TEST_F(DecisionTest, GoalieWithTheBallInPlayClears) {
  Situation s = playOn(1, Vec2(-45.0, 0.0), Vec2(-44.5, 0.5));
  s.ball_kickable = true;
  EXPECT_TRUE(std::holds_alternative<intent::Clear>(run(s)));
}

TEST_F(DecisionTest, LostBallIsSearched) {
  Situation s = playOn(9, Vec2(0.0, 0.0), Vec2(10.0, 0.0));
  s.ball_known = false;
  EXPECT_TRUE(std::holds_alternative<intent::SearchBall>(run(s)));
}

// The offside line comes from the second-last opponent in any order: the last one again when two
// share the largest x, none (0, then the ball) with fewer than two known opponents.
TEST_F(DecisionTest, TheOffsideLineIsTheSecondLastOpponentInAnyOrder) {
  Situation s = playOn(10, Vec2(0.0, 0.0), Vec2(-30.0, 0.0));
  s.opponents = {mate(3, Vec2(15.0, -5.0)), mate(2, Vec2(20.0, 5.0)), mate(1, Vec2(50.0, 0.0))};
  EXPECT_DOUBLE_EQ(offsideLineOf(s), 20.0);
  s.opponents = {mate(2, Vec2(20.0, 5.0)), mate(1, Vec2(50.0, 0.0)), mate(3, Vec2(15.0, -5.0))};
  EXPECT_DOUBLE_EQ(offsideLineOf(s), 20.0);
  s.opponents = {mate(2, Vec2(42.0, 5.0)), mate(3, Vec2(15.0, -5.0)), mate(1, Vec2(42.0, 0.0))};
  EXPECT_DOUBLE_EQ(offsideLineOf(s), 42.0);
  s.opponents = {mate(1, Vec2(50.0, 0.0))};
  EXPECT_DOUBLE_EQ(offsideLineOf(s), offsideLineX(0.0, -30.0));
  s.opponents.clear();
  EXPECT_DOUBLE_EQ(offsideLineOf(s), offsideLineX(0.0, -30.0));
}

TEST_F(DecisionTest, PositioningFollowsTheBallAndStaysOnside) {
  Situation s = playOn(10, Vec2(0.0, 0.0), Vec2(30.0, 0.0));
  s.teammates = {mate(9, Vec2(29.0, 0.0), 2)};
  // Opponents: last defender line at x = 20 (second last), goalie at 50.
  s.opponents = {mate(1, Vec2(50.0, 0.0)), mate(2, Vec2(20.0, 5.0)), mate(3, Vec2(15.0, -5.0))};
  EXPECT_DOUBLE_EQ(offsideLineOf(s), 30.0);  // the ball is further forward than the second last
  s.ball_pos = Vec2(10.0, 0.0);
  EXPECT_DOUBLE_EQ(offsideLineOf(s), 20.0);
  const Intent i = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::GoTo>(i));
  const Vec2 target = std::get<intent::GoTo>(i).pos;
  EXPECT_LE(target.x(), 20.0);
  EXPECT_EQ(target, strategicPositionOf(s, formations));
}

}  // namespace
}  // namespace pg
