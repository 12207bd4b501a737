// UvA Trilearn Base 2003's deMeer5 and deMeer5_goalie (base-team strategy = demeer5) on hand-built
// situations: who shoots where, who intercepts, who stays, where the goalkeeper stands, and the
// goalkeeper's catch and kick-out timing.
#include <gtest/gtest.h>

#include "agent/decision.h"
#include "agent/demeer5.h"
#include "decision_test_support.h"

namespace pg {
namespace {

using test::mate;
using test::playOn;

FormationSet uva433() {
  auto r = loadFormations(std::string(PASSGRAD_SOURCE_DIR) + "/conf/formations-uva2003-433.conf");
  if (const auto* e = std::get_if<FormationLoadError>(&r)) ADD_FAILURE() << e->message;
  return std::get<FormationSet>(std::move(r));
}

struct DeMeer5 : ::testing::Test {
  FormationSet formations = uva433();
  test::ScriptedPassSelector passes{PassDecision{false, 10, Vec2(20.0, 5.0)}};
  std::mt19937_64 rng{42};
  DecisionSettings settings = [] {
    DecisionSettings d;
    d.strategy = BaseStrategy::DeMeer5;
    d.uva_strategic_position = true;
    d.learners_pass = false;
    d.possession_shift = 5.0;
    d.max_x_to_ball_when_ours = true;
    d.goalie_catches_teammates_ball = true;
    return d;
  }();
  Intent run(const Situation& s) {
    DecisionContext c{formations, passes, rng, settings};
    return decide(s, c);
  }
};

TEST_F(DeMeer5, TheFormationIsFt433OffensiveWithLearnersSixToNine) {
  EXPECT_EQ(formations.play().home[8], Vec2(15.0, -0.5));  // 9: the central attacker
  EXPECT_EQ(formations.roleOf(9).kind, RoleKind::Forward);
  for (int u = 1; u <= 11; ++u) EXPECT_EQ(formations.isLearner(u), u >= 6 && u <= 9) << u;
  EXPECT_EQ(kickOffTaker(formations), 9);
  // The 4-4-2 file names no learners: its midfielders learn.
  auto r = loadFormations(std::string(PASSGRAD_SOURCE_DIR) + "/conf/formations-uva2003.conf");
  const FormationSet f442 = std::get<FormationSet>(std::move(r));
  for (int u = 1; u <= 11; ++u) EXPECT_EQ(f442.isLearner(u), u >= 6 && u <= 9) << u;
}

TEST_F(DeMeer5, EveryFieldPlayerWithTheBallShootsAtTheCornerOfTheCyclesParity) {
  for (int unum : {2, 4, 6, 7, 8, 9, 11}) {
    Situation s = playOn(unum, Vec2(10.0, 5.0), Vec2(10.4, 5.0));
    s.ball_kickable = true;
    s.cycle = 600;  // even: y = -0.4 * 14.02
    const Intent even = run(s);
    ASSERT_TRUE(std::holds_alternative<intent::Shoot>(even)) << unum << " " << intentName(even);
    EXPECT_NEAR(std::get<intent::Shoot>(even).target.x(), 52.5, 1e-12);
    EXPECT_NEAR(std::get<intent::Shoot>(even).target.y(), -5.608, 1e-9);
    s.cycle = 601;
    EXPECT_NEAR(std::get<intent::Shoot>(run(s)).target.y(), 5.608, 1e-9);
  }
  EXPECT_EQ(passes.calls, 0);  // no learner passes without pass-learners
  // With the paper's learners, 6-9 ask the pass selector; the rest still shoot.
  settings.learners_pass = true;
  Situation s = playOn(9, Vec2(10.0, 5.0), Vec2(10.4, 5.0));
  s.ball_kickable = true;
  EXPECT_TRUE(std::holds_alternative<intent::Pass>(run(s)));
  EXPECT_EQ(passes.calls, 1);
  s.self_unum = 10;
  EXPECT_TRUE(std::holds_alternative<intent::Shoot>(run(s)));
  // At a set play of ours the taker kicks at the corner too.
  s.mode = PlayMode::KickInLeft;
  EXPECT_TRUE(std::holds_alternative<intent::Shoot>(run(s)));
}

TEST_F(DeMeer5, TheFastestTeammateInterceptsTheGoalieCountingToo) {
  Situation s = playOn(4, Vec2(-30.0, 0.0), Vec2(-25.0, 0.0));
  s.self_intercept_cycles = 6;
  s.teammates = {mate(3, Vec2(-28.0, 5.0), 8)};
  EXPECT_TRUE(std::holds_alternative<intent::InterceptBall>(run(s)));
  // A faster goalie (even outside its area, as UvA's OBJECT_SET_TEAMMATES has it) keeps him back.
  s.teammates.push_back(mate(1, Vec2(-36.0, 0.0), 5, true));
  EXPECT_FALSE(std::holds_alternative<intent::InterceptBall>(run(s)));
  // Ties go to self.
  s.teammates.back().intercept_cycles = 6;
  EXPECT_TRUE(std::holds_alternative<intent::InterceptBall>(run(s)));
  // Their restart: nobody goes (isDeadBallThem), offences by us included.
  for (PlayMode m : {PlayMode::FreeKickRight, PlayMode::KickInRight, PlayMode::OffsideLeft, PlayMode::BackPassLeft}) {
    s.mode = m;
    EXPECT_FALSE(std::holds_alternative<intent::InterceptBall>(run(s))) << toString(m);
  }
  // Ours: the fastest goes to take it.
  s.mode = PlayMode::FreeKickLeft;
  EXPECT_TRUE(std::holds_alternative<intent::InterceptBall>(run(s)));
  // Tired: a slow chase at 30 * recovery.
  s.mode = PlayMode::PlayOn;
  s.stamina = 2500.0;
  s.recovery = 0.8;
  const Intent tired = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::InterceptBall>(tired));
  EXPECT_NEAR(std::get<intent::InterceptBall>(tired).max_power, 24.0, 1e-12);
}

TEST_F(DeMeer5, TheOthersGoToTheirStrategicPositionOnlyWhenFarOffAndFresh) {
  // Player 8 (home (-3, 0.5), attraction (0.65, 0.3)), ball at (20, 10) with an opponent fastest:
  // 8's spot is (-3 + 13, 0.5 + 3) = (10, 3.5).
  Situation s = playOn(8, Vec2(0.0, 0.0), Vec2(20.0, 10.0));
  s.self_intercept_cycles = 30;
  s.teammates = {mate(9, Vec2(18.0, 8.0), 4)};
  s.fastest_opponent_cycles = 2;
  s.opponents = {mate(3, Vec2(25.0, 0.0)), mate(2, Vec2(30.0, 0.0))};
  const Vec2 spot = uvaStrategicPosition(s, formations, settings);
  EXPECT_NEAR(spot.x(), 10.0, 1e-9);
  EXPECT_NEAR(spot.y(), 3.5, 1e-9);
  const Intent go = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::GoTo>(go)) << intentName(go);
  EXPECT_NEAR((std::get<intent::GoTo>(go).pos - spot).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(std::get<intent::GoTo>(go).turn_angle, 7.0);  // player_when_to_turn
  // Within 1.5 + |x - ball x| / 10 = 3.5 m: stay and watch the ball.
  s.self_pos = Vec2(8.5, 3.0);  // 1.58 m off, within 1.5 + 11.5 / 10
  EXPECT_TRUE(std::holds_alternative<intent::FaceBall>(run(s)));
  // Far off but tired (stamina <= 3200): watch the ball instead of running.
  s.self_pos = Vec2(0.0, 0.0);
  s.stamina = 3100.0;
  EXPECT_TRUE(std::holds_alternative<intent::FaceBall>(run(s)));
  // Ours (9 is the fastest of all): the ball counts 5 m further forward.
  s.fastest_opponent_cycles = 6;
  EXPECT_NEAR(uvaStrategicPosition(s, formations, settings).x(), 10.0 + 0.65 * 5.0, 1e-9);
}

TEST_F(DeMeer5, StrategicPositionsFollowUvasDeadBallRules) {
  Situation s = playOn(7, Vec2(0.0, 10.0), Vec2(-40.0, 10.0));  // 7: home (0, 11), attraction (0.7, 0.25)
  s.opponents = {mate(3, Vec2(10.0, 0.0)), mate(2, Vec2(20.0, 0.0))};
  s.fastest_opponent_cycles = 1;
  // Our goal kick: the ball counts at x = -21.25.
  s.mode = PlayMode::GoalKickLeft;
  EXPECT_NEAR(uvaStrategicPosition(s, formations, settings).x(), 0.7 * -21.25, 1e-9);
  // Their goal kick: at x = 26, and nobody beyond x = 35.
  s.mode = PlayMode::GoalKickRight;
  s.ball_pos = Vec2(47.0, 9.0);
  s.opponents = {mate(3, Vec2(45.0, 0.0)), mate(2, Vec2(48.0, 0.0))};
  EXPECT_NEAR(uvaStrategicPosition(s, formations, settings).x(), 0.7 * 26.0, 1e-9);
  EXPECT_LE(uvaStrategicPosition(s, formations, settings).x(), 35.0);
  // Their free kick in midfield: 5 m nearer our goal.
  s.mode = PlayMode::FreeKickRight;
  s.ball_pos = Vec2(10.0, 0.0);
  EXPECT_NEAR(uvaStrategicPosition(s, formations, settings).x(), 0.7 * 5.0, 1e-9);
  // |y| at most 0.8 * 34 = 27.2: wing attacker 10 (home (18, 19), attraction y 0.3) with the ball at y = 33.
  s.self_unum = 10;
  s.mode = PlayMode::KickInLeft;
  s.ball_pos = Vec2(10.0, 33.0);
  s.opponents = {mate(3, Vec2(20.0, 0.0)), mate(2, Vec2(40.0, 0.0))};  // the offside line at 20
  EXPECT_NEAR(uvaStrategicPosition(s, formations, settings).y(), 27.2, 1e-9);
  // Offside line 20 less 1.5 m: 18 + 0.5 * 10 = 23 -> 18.5.
  EXPECT_NEAR(uvaStrategicPosition(s, formations, settings).x(), 18.5, 1e-9);
}

TEST_F(DeMeer5, BeforeKickOffEveryoneGoesToFtInitialAndNineTakesOurKickOff) {
  Situation s = playOn(10, Vec2(-20.0, 20.0), Vec2(0.0, 0.0));
  s.mode = PlayMode::BeforeKickOff;
  const Intent t = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::Teleport>(t));
  EXPECT_EQ(std::get<intent::Teleport>(t).pos, Vec2(-2.0, 22.0));  // (-1, 22), x at most -2
  s.self_pos = Vec2(-2.0, 21.0);
  EXPECT_TRUE(std::holds_alternative<intent::TurnTo>(run(s)));
  // Our kick-off: 9 goes for the ball and kicks it at a corner, the others stay.
  s.mode = PlayMode::KickOffLeft;
  EXPECT_TRUE(std::holds_alternative<intent::TurnTo>(run(s)));
  s.self_unum = 9;
  s.self_pos = Vec2(-2.0, 0.0);
  EXPECT_TRUE(std::holds_alternative<intent::InterceptBall>(run(s)));
  s.ball_kickable = true;
  EXPECT_TRUE(std::holds_alternative<intent::Shoot>(run(s)));
  // Their kick-off: 9 stays.
  s.mode = PlayMode::KickOffRight;
  EXPECT_TRUE(std::holds_alternative<intent::TurnTo>(run(s)));
}

TEST(DeMeer5Goalie, TheRectangleMeetsTheLineFromTheBallToTheGoalCentre) {
  // Front: x = -52.5 + 0.7 * 16.5 = -40.95, |y| <= 10.08.
  EXPECT_NEAR((goalieRectanglePoint(Vec2(0.0, 0.0)) - Vec2(-40.95, 0.0)).norm(), 0.0, 1e-9);
  const Vec2 p = goalieRectanglePoint(Vec2(-10.0, 20.0));  // slope 20 / 42.5
  EXPECT_NEAR(p.x(), -40.95, 1e-9);
  EXPECT_NEAR(p.y(), 11.55 * 20.0 / 42.5, 1e-9);
  // Steeper than the corner: the side y = +-10.08, where the line crosses it.
  const Vec2 side = goalieRectanglePoint(Vec2(-40.0, 25.0));  // slope 25 / 12.5 = 2
  EXPECT_NEAR(side.y(), 10.08, 1e-9);
  EXPECT_NEAR(side.x(), -52.5 + 10.08 / 2.0, 1e-9);
  const Vec2 other = goalieRectanglePoint(Vec2(-40.0, -25.0));
  EXPECT_NEAR(other.y(), -10.08, 1e-9);
  // Never behind x = -49.
  EXPECT_NEAR(goalieRectanglePoint(Vec2(-51.0, 30.0)).x(), -49.0, 1e-9);
  // On the ball's line always: the point, the ball and the goal centre are collinear (or clamped).
  for (const Vec2& ball : {Vec2(-20.0, -15.0), Vec2(30.0, 30.0), Vec2(-45.0, 5.0)}) {
    const Vec2 q = goalieRectanglePoint(ball);
    EXPECT_NEAR(cross(q - Vec2(-52.5, 0.0), ball - Vec2(-52.5, 0.0)), 0.0, 1e-6) << ball.transpose();
  }
}

TEST_F(DeMeer5, TheGoalieStandsOnItsRectangleAndInterceptsOnlyWhatItReachesFirstInItsArea) {
  Situation s = playOn(1, Vec2(-45.0, 0.0), Vec2(-10.0, 20.0));
  s.self_intercept_cycles = 40;
  s.self_intercept_pos = Vec2(-30.0, 10.0);
  const Intent go = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::GoTo>(go)) << intentName(go);
  EXPECT_NEAR((std::get<intent::GoTo>(go).pos - goalieRectanglePoint(s.ball_pos)).norm(), 0.0, 1e-9);
  // On the spot (within 0.5 m): face the ball.
  s.self_pos = goalieRectanglePoint(s.ball_pos) + Vec2(0.2, 0.2);
  EXPECT_TRUE(std::holds_alternative<intent::FaceBall>(run(s)));
  // A ball it reaches first inside its area: intercept, the close goalie intercept first.
  s.ball_pos = Vec2(-38.0, 5.0);
  s.self_intercept_cycles = 3;
  s.self_intercept_pos = Vec2(-39.0, 4.0);
  s.fastest_opponent_cycles = 5;
  const Intent in = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::InterceptBall>(in)) << intentName(in);
  EXPECT_TRUE(std::get<intent::InterceptBall>(in).goalie_close);
  // An opponent first, or a teammate first, or the point outside the area: back to the rectangle.
  s.fastest_opponent_cycles = 2;
  EXPECT_TRUE(std::holds_alternative<intent::GoTo>(run(s)));
  s.fastest_opponent_cycles = 5;
  s.teammates = {mate(4, Vec2(-37.0, 4.0), 2)};
  EXPECT_TRUE(std::holds_alternative<intent::GoTo>(run(s)));
  s.teammates.clear();
  s.self_intercept_pos = Vec2(-34.0, 4.0);
  EXPECT_TRUE(std::holds_alternative<intent::GoTo>(run(s)));
  // Catchable: catch, a teammate's ball too; kickable only: kick out towards (0, 2y) at end speed 2.
  s.ball_kickable = true;
  s.self_pos = Vec2(-44.0, 6.0);
  const Intent out = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::Clear>(out));
  EXPECT_EQ(std::get<intent::Clear>(out).target, Vec2(0.0, 12.0));
  EXPECT_DOUBLE_EQ(std::get<intent::Clear>(out).end_speed, 2.0);
  s.ball_catchable = true;
  s.ball_last_touched_by_us = true;
  EXPECT_TRUE(std::holds_alternative<intent::Catch>(run(s)));
}

TEST_F(DeMeer5, AfterACatchTheGoalieTurnsMovesAtTwentyFiveAndKicksOutAfterTwentyEight) {
  Situation s = playOn(1, Vec2(-48.0, 3.0), Vec2(-47.6, 3.0));
  s.mode = PlayMode::FreeKickLeft;
  s.ball_kickable = true;
  s.opponents = {mate(9, Vec2(-38.0, -8.0)), mate(10, Vec2(-35.0, -12.0)), mate(11, Vec2(-36.0, 12.0))};
  s.cycles_in_mode = 3;
  const Intent turn = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::TurnTo>(turn)) << intentName(turn);
  EXPECT_EQ(std::get<intent::TurnTo>(turn).point, Vec2(0.0, 3.0));
  s.cycles_in_mode = 25;
  const Intent move = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::Teleport>(move)) << intentName(move);
  EXPECT_EQ(std::get<intent::Teleport>(move).pos, Vec2(-52.5 + 0.7 * 16.5, 10.08));  // one opponent there, two at -y
  for (int c : {26, 27, 28}) {
    s.cycles_in_mode = c;
    EXPECT_TRUE(std::holds_alternative<intent::FaceBall>(run(s))) << c;
  }
  s.cycles_in_mode = 29;
  s.self_pos = Vec2(-40.95, 10.08);
  const Intent kick = run(s);
  ASSERT_TRUE(std::holds_alternative<intent::Clear>(kick));
  EXPECT_EQ(std::get<intent::Clear>(kick).target, Vec2(0.0, 20.16));
  // Our goal kick: no move at 25, the kick after 28 as well.
  s.mode = PlayMode::GoalKickLeft;
  s.cycles_in_mode = 25;
  EXPECT_FALSE(std::holds_alternative<intent::Teleport>(run(s)));
  s.cycles_in_mode = 29;
  EXPECT_TRUE(std::holds_alternative<intent::Clear>(run(s)));
  // Goal kick, ball not at its feet: go and get it.
  s.ball_kickable = false;
  EXPECT_TRUE(std::holds_alternative<intent::InterceptBall>(run(s)));
}

}  // namespace
}  // namespace pg
