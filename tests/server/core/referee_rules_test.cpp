// One test (or a few) per referee rule (spec section 9), on a refereed game with noise off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_support.h"

namespace pg::server::test {
namespace {

const PlayerId kL1{Side::Left, 1};   // goalie
const PlayerId kL2{Side::Left, 2};
const PlayerId kR1{Side::Right, 1};  // goalie
const PlayerId kR2{Side::Right, 2};

struct Game {
  std::unique_ptr<Simulation> sim;
  std::vector<std::string> said;  // every referee message so far
  explicit Game(int left = 2, int right = 2, ServerParam sp = ServerParam{}) : sim(makeRefereedGame(left, right, sp)) {
    // Park everybody far from the action.
    for (int i = 0; i < left; ++i) at({Side::Left, i + 1}, -40 + i, 30);
    for (int i = 0; i < right; ++i) at({Side::Right, i + 1}, 40 - i, 30);
  }
  PlayerState& p(PlayerId id) { return sim->mutableState().player(id); }
  void at(PlayerId id, double x, double y) {
    p(id).pos = Vec2(x, y);
    p(id).vel.setZero();
  }
  void ball(double x, double y, double vx = 0, double vy = 0) {
    sim->mutableState().ball = BallState{Vec2(x, y), Vec2(vx, vy), Vec2(0, 0)};
  }
  void collect() {
    for (auto& t : sim->takeEvents().referee) said.push_back(t);
  }
  void step(int n = 1) {
    for (int i = 0; i < n; ++i) {
      sim->step();
      collect();
    }
  }
  void cmd(PlayerId id, const char* text) {
    sim->executePlayerCommands(id, text);
    collect();
  }
  PlayMode mode() const { return sim->state().game.play_mode; }
  int time() const { return sim->state().game.time; }
  bool heard(const std::string& m) const { return std::find(said.begin(), said.end(), m) != said.end(); }
  void playOn() {
    sim->startKickOff();
    sim->mutableState().game.play_mode = PlayMode::PlayOn;
    collect();
  }
};

TEST(KickOffRule, StartPlacesTheBallAndTheFirstKickStartsPlay) {
  Game g;
  g.ball(10, 10);
  g.sim->startKickOff();
  g.collect();
  EXPECT_EQ(g.mode(), PlayMode::KickOffLeft);
  EXPECT_TRUE(g.heard("kick_off_l"));
  EXPECT_EQ(g.sim->state().ball.pos, Vec2(0, 0));
  g.at(kL2, -0.5, 0);
  g.cmd(kL2, "(kick 50 0)");
  EXPECT_EQ(g.mode(), PlayMode::PlayOn);
  EXPECT_TRUE(g.heard("play_on"));
}

TEST(KickOffPositionRule, WrongHalfAndCentreCircle) {
  Game g;
  g.sim->startKickOff();
  g.at(kL2, 5, 2);   // kicking side in the opponent half -> x = -size
  g.at(kR2, 3, 4);   // defending side inside the circle -> onto radius 9.15 + size
  g.step();
  EXPECT_NEAR(g.p(kL2).pos.x(), -0.3, 1e-9);
  EXPECT_NEAR(g.p(kL2).pos.y(), 2.0, 1e-9);
  EXPECT_NEAR(g.p(kR2).pos.norm(), 9.45, 1e-6);
}

TEST(GoalRule, GoalScoredAnnouncedAndKickOffAfterFiftyStoppageCycles) {
  Game g;
  g.playOn();
  g.ball(51.5, 1.0, 2.0, 0.0);
  g.step();
  EXPECT_EQ(g.mode(), PlayMode::GoalLeft);
  EXPECT_TRUE(g.heard("goal_l_1"));
  EXPECT_EQ(g.sim->state().game.score[0], 1);
  const int goal_time = g.time();
  int steps = 0;
  while (g.mode() == PlayMode::GoalLeft && steps < 100) {
    EXPECT_EQ(g.time(), goal_time);  // stoppage: the clock stands
    g.step();
    ++steps;
  }
  EXPECT_EQ(steps, 51);
  EXPECT_EQ(g.mode(), PlayMode::KickOffRight);
  EXPECT_EQ(g.time(), goal_time + 1);
  EXPECT_EQ(g.sim->state().ball.pos, Vec2(0, 0));
}

TEST(GoalRule, WideOfThePostIsNoGoalAndATeamWithoutPlayersScoresNothing) {
  Game wide;
  wide.playOn();
  wide.ball(51.5, 9.0, 2.0, 0.0);
  wide.step();
  EXPECT_EQ(wide.mode(), PlayMode::GoalKickRight);
  Game lonely(2, 0);
  lonely.playOn();
  lonely.ball(-51.5, 0.0, -2.0, 0.0);
  lonely.step();
  EXPECT_TRUE(lonely.heard("goal_r_0"));
  EXPECT_EQ(lonely.sim->state().game.score[1], 0);
}

TEST(OutOfBoundsRule, KickInForTheOtherTeamAtTheExitPoint) {
  Game g;
  g.playOn();
  g.at(kL2, 10, 33);
  g.ball(10.2, 33.2);
  g.cmd(kL2, "(kick 100 90)");
  for (int i = 0; i < 3 && g.mode() == PlayMode::PlayOn; ++i) g.step();
  EXPECT_EQ(g.mode(), PlayMode::KickInRight);
  EXPECT_NEAR(g.sim->state().ball.pos.y(), 34.0, 1e-9);
  // Left players near the ball are cleared to 9.15 m (+ size).
  EXPECT_GE((g.p(kL2).pos - g.sim->state().ball.pos).norm(), 9.45 - 1e-6);
}

TEST(OutOfBoundsRule, CornerOrGoalKickByLastToucher) {
  Game corner;
  corner.playOn();
  corner.at(kR2, 51, 20);
  corner.p(kR2).body = corner.p(kR2).body_committed = 0;
  corner.ball(51.2, 20.2);
  corner.cmd(kR2, "(kick 100 0)");  // the defender plays it over its own goal line
  corner.step(3);
  EXPECT_EQ(corner.mode(), PlayMode::CornerKickLeft);
  EXPECT_EQ(corner.sim->state().ball.pos, Vec2(51.5, 33));
  Game goal_kick;
  goal_kick.playOn();
  goal_kick.at(kL2, 51, -20);
  goal_kick.ball(51.2, -20);
  goal_kick.cmd(kL2, "(kick 100 0)");
  goal_kick.step(3);
  EXPECT_EQ(goal_kick.mode(), PlayMode::GoalKickRight);
  EXPECT_EQ(goal_kick.sim->state().ball.pos, Vec2(47, -9.16));
}

TEST(SetPlayRule, UntakenSetPlayBecomesADropBallAfterDropBallTime) {
  Game g;
  g.playOn();
  g.ball(0, 34.5);  // nobody touched it: a drop ball at once
  g.step();
  EXPECT_TRUE(g.heard("drop_ball"));
  EXPECT_EQ(g.mode(), PlayMode::PlayOn);
  g.at(kL2, 0, 20);
  g.ball(0.3, 20);
  g.cmd(kL2, "(kick 100 90)");
  while (g.mode() == PlayMode::PlayOn) g.step();
  ASSERT_EQ(g.mode(), PlayMode::KickInRight);
  const int start = g.time();
  g.said.clear();
  while (g.mode() == PlayMode::KickInRight) g.step();
  EXPECT_EQ(g.time() - start, 100);
  ASSERT_GE(g.said.size(), 2u);
  EXPECT_EQ(g.said[0], "drop_ball");
  EXPECT_EQ(g.said[1], "play_on");
}

TEST(SetPlayRule, GoalKickClearsThePenaltyAreaAndEndsWhenTheBallLeavesIt) {
  Game g;
  g.playOn();
  g.at(kR2, -40, 5);  // attacker inside the left penalty area
  g.at(kL2, -46, 8);
  g.ball(-53, 15);    // over the left goal line wide of the goal, nobody touched it -> goal kick left
  g.step();
  ASSERT_EQ(g.mode(), PlayMode::GoalKickLeft);
  g.step();
  const Vec2 r2 = g.p(kR2).pos;
  EXPECT_TRUE(r2.x() > -36 + 0.3 - 1e-6 || std::fabs(r2.y()) > 20.16 + 0.3 - 1e-6) << r2.transpose();
  g.at(kL2, -47.5, 9.16);
  g.cmd(kL2, "(kick 100 0)");
  EXPECT_EQ(g.mode(), PlayMode::GoalKickLeft);  // kicking is not enough ...
  for (int i = 0; i < 10 && g.mode() == PlayMode::GoalKickLeft; ++i) g.step();
  EXPECT_EQ(g.mode(), PlayMode::PlayOn);        // ... the ball must leave the area
}

TEST(FreeKickFaultRule, TakerPlaysTheBallAgainAfterDashing) {
  Game g;
  g.playOn();
  g.at(kL2, -10, 0);
  g.sim->mutableState().game.play_mode = PlayMode::FreeKickLeft;
  g.ball(-9.5, 0);
  g.cmd(kL2, "(kick 10 0)");
  EXPECT_EQ(g.mode(), PlayMode::PlayOn);
  g.step();
  g.cmd(kL2, "(dash 100)");
  g.step();
  g.at(kL2, g.sim->state().ball.pos.x() - 0.4, 0);
  g.cmd(kL2, "(kick 10 0)");
  EXPECT_EQ(g.mode(), PlayMode::FreeKickFaultLeft);
  const int t = g.time();
  int steps = 0;
  while (g.mode() == PlayMode::FreeKickFaultLeft) {
    g.step();
    ++steps;
  }
  EXPECT_EQ(steps, 31);
  EXPECT_EQ(g.mode(), PlayMode::FreeKickRight);
  EXPECT_EQ(g.time(), t + 1);
}

TEST(CatchRule, CatchOutsideThePenaltyAreaIsACatchFault) {
  Game g;
  g.playOn();
  g.at(kL1, -30, 0);
  g.ball(-29.5, 0);
  g.cmd(kL1, "(catch 0)");
  EXPECT_EQ(g.mode(), PlayMode::CatchFaultLeft);
  g.step(31);
  EXPECT_EQ(g.mode(), PlayMode::FreeKickRight);
}

TEST(BackPassRule, CatchingATeammatesPassIsABackPass) {
  Game g;
  g.playOn();
  g.at(kL2, -45, 0);
  g.ball(-45.4, 0);
  g.cmd(kL2, "(kick 10 180)");
  g.step();
  g.at(kL1, g.sim->state().ball.pos.x() - 0.6, 0);
  g.cmd(kL1, "(catch 0)");
  EXPECT_EQ(g.mode(), PlayMode::BackPassLeft);
  g.step(31);
  EXPECT_EQ(g.mode(), PlayMode::IndirectFreeKickRight);
  EXPECT_GT(std::fabs(g.sim->state().ball.pos.x()), 0.0);
  EXPECT_FALSE(g.sim->state().ball.pos.x() < -47.0 && std::fabs(g.sim->state().ball.pos.y()) < 9.16);
}

TEST(OffsideRule, MarkedAttackerTouchingTheBallIsOffside) {
  Game g(3, 3);
  g.playOn();
  g.at(kR1, 50, 0);
  g.at(kR2, 10, 5);               // second-last defender at x = 10
  g.at({Side::Right, 3}, 5, -5);
  g.at(kL2, 0, 0);                // kicker
  g.at({Side::Left, 3}, 20, 0);   // beyond the line
  g.ball(0.4, 0);
  g.cmd(kL2, "(kick 60 0)");
  for (int i = 0; i < 40 && g.mode() == PlayMode::PlayOn; ++i) {
    g.step();
    g.at({Side::Left, 3}, 20, 0);  // stays put and waits for the ball
  }
  EXPECT_EQ(g.mode(), PlayMode::OffsideLeft);
  EXPECT_TRUE(g.heard("offside_l"));
  EXPECT_NEAR(g.sim->state().ball.pos.x(), 10.0, 1e-6);  // on the offside line
  g.step(31);
  EXPECT_EQ(g.mode(), PlayMode::FreeKickRight);
}

TEST(FoulRule, TackleOnADashingOpponentWithTheBallIsAFoul) {
  Game g;
  g.playOn();
  // The opponent has the ball in front of the tackler, faces along the tackler-to-ball line and dashes.
  g.at(kR2, 0.8, 0);
  g.ball(1.2, 0);
  g.p(kR2).body = g.p(kR2).body_committed = 0;
  g.cmd(kR2, "(dash 10)");
  g.step();
  g.at(kR2, 0.8, 0);
  g.ball(1.2, 0);
  g.at(kL2, 0, 0);
  g.cmd(kL2, "(tackle 0)");
  EXPECT_EQ(g.mode(), PlayMode::FoulChargeLeft);
  g.step(31);
  EXPECT_EQ(g.mode(), PlayMode::FreeKickRight);
}

TEST(FoulRule, SecondYellowIsRedAndRemovesThePlayer) {
  Game g;
  g.playOn();
  for (int card = 0; card < 2; ++card) {
    g.sim->mutableState().game.play_mode = PlayMode::PlayOn;
    g.p(kL2).tackle_cycles = 0;
    g.p(kL2).slots = CommandSlots{};
    g.at(kR2, 0.8, 0);
    g.p(kR2).body = g.p(kR2).body_committed = 0;
    g.p(kR2).slots.dash_cycles = 0;  // dashed last cycle
    g.ball(1.2, 0);
    g.at(kL2, 0, 0);
    g.cmd(kL2, "(tackle 0 on)");
  }
  EXPECT_TRUE(g.heard("yellow_card_l_2"));
  EXPECT_TRUE(g.heard("red_card_l_2"));
  EXPECT_FALSE(g.p(kL2).enabled);
  EXPECT_EQ(g.p(kL2).card, Card::Red);
  EXPECT_EQ(g.sim->reconnect("Alpha", 2).error, "(error red_carded_player)");
}

TEST(BallStuckRule, BallThatDoesNotLeaveThreeMetresIsDropped) {
  Game g;
  g.playOn();
  g.ball(20, 10);
  g.step();  // the referee first notes where the ball is
  g.said.clear();
  int steps = 0;
  while (!g.heard("drop_ball") && steps < 200) {
    g.step();
    ++steps;
  }
  EXPECT_EQ(steps, 100);
  EXPECT_EQ(g.mode(), PlayMode::PlayOn);
}

TEST(TimeRule, HalfTimeThenTimeUpWithoutExtraTime) {
  ServerParam sp;
  sp.half_time = 3;  // 30 cycles per half
  sp.penalty_shoot_outs = false;  // a draw ends the game
  Game g(2, 2, sp);
  g.sim->startKickOff();
  g.at(kL2, 5, 5);  // in the wrong half at half time
  while (g.mode() != PlayMode::BeforeKickOff || g.time() == 0) g.step();
  EXPECT_EQ(g.time(), 30);
  EXPECT_TRUE(g.heard("half_time"));
  EXPECT_LE(g.p(kL2).pos.x(), 0.0);
  g.sim->startKickOff();
  g.collect();
  EXPECT_EQ(g.mode(), PlayMode::KickOffRight);
  while (g.mode() != PlayMode::TimeOver) g.step();
  EXPECT_EQ(g.time(), 60);
  EXPECT_TRUE(g.heard("time_up"));
  const Vec2 ball = g.sim->state().ball.pos;
  g.step(5);
  EXPECT_EQ(g.time(), 60);
  EXPECT_EQ(g.sim->state().ball.pos, ball);
  EXPECT_TRUE(g.sim->isGameOver());
}

TEST(TimeRule, DrawWithExtraHalvesIsExtended) {
  ServerParam sp;
  sp.half_time = 3;
  sp.extra_half_time = 2;  // 20 cycles
  sp.penalty_shoot_outs = false;
  auto sim = std::make_unique<Simulation>(sp, fixturePlayerParams(false), 7, false);
  sim->connect("Alpha", false, 19);
  sim->connect("Beta", false, 19);
  sim->startKickOff();
  std::vector<std::string> said;
  for (int i = 0; i < 200 && sim->state().game.play_mode != PlayMode::TimeOver; ++i) {
    if (sim->state().game.play_mode == PlayMode::BeforeKickOff && sim->state().game.time > 0) sim->startKickOff();
    sim->step();
    for (auto& t : sim->takeEvents().referee) said.push_back(t);
  }
  EXPECT_NE(std::find(said.begin(), said.end(), "time_extended"), said.end());
  EXPECT_EQ(sim->state().game.time, 60 + 2 * 20);
  EXPECT_EQ(said.back(), "time_over");
}

}  // namespace
}  // namespace pg::server::test
