// Penalty shoot-outs as rcssserver's PenaltyRef runs them. With noise off every coin toss gives
// "left", so the kicks go to the left goal and the right team kicks first.
#include <gtest/gtest.h>

#include <algorithm>

#include "test_support.h"

namespace pg::server::test {
namespace {

class ShootOut {
 public:
  explicit ShootOut(ServerParam sp = ServerParam{}) {
    sp.half_time = 1;  // 10 cycles per half
    sp.nr_extra_halfs = 0;
    sp.pen_dist_x = 20.0;  // the spot at x = -32.5, in reach of one full kick
    sim = std::make_unique<Simulation>(sp, fixturePlayerParams(false), 5, /*noise=*/false);
    for (int i = 0; i < 4; ++i) sim->connect("Alpha", i == 0, 19);
    for (int i = 0; i < 4; ++i) sim->connect("Beta", i == 0, 19);
    sim->startKickOff();
  }
  PlayMode mode() const { return sim->state().game.play_mode; }
  const GameState& game() const { return sim->state().game; }
  void step() {
    if (mode() == PlayMode::BeforeKickOff && game().time > 0) sim->startKickOff();
    sim->step();
    collect();
  }
  void collect() {
    for (auto& t : sim->takeEvents().referee) said.push_back(t);
  }
  // Steps until `pm` (at most `limit` steps); false if it never came.
  bool stepUntil(PlayMode pm, int limit = 2000) {
    for (int i = 0; i < limit && mode() != pm; ++i) step();
    return mode() == pm;
  }
  bool heard(const std::string& text) const { return std::find(said.begin(), said.end(), text) != said.end(); }
  void trainer(const std::string& command) {
    sim->executeTrainerCommand(command);
    collect();
  }
  // The defending keeper beside the post, clear of the shot along y = 0.
  void keeperAside(const std::string& team) { trainer("(move (player " + team + " 1) -52 6)"); }
  // In the kicker's ready mode: `unum` of `team` stands behind the ball facing the left goal and
  // shoots with full power.
  void shoot(const std::string& team, int unum) {
    const Vec2 ball = sim->state().ball.pos;
    trainer("(move (player " + team + " " + std::to_string(unum) + ") " + std::to_string(ball.x() + 0.4) + " 0 180)");
    const Side side = team == "Alpha" ? Side::Left : Side::Right;
    sim->executePlayerCommands({side, unum}, "(kick 100 0)");
    collect();
  }
  std::unique_ptr<Simulation> sim;
  std::vector<std::string> said;
};

TEST(PenaltyShootOut, StartsAfterADrawnNormalTime) {
  ShootOut s;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltySetupRight, 200));
  EXPECT_EQ(s.game().time, 20);
  EXPECT_TRUE(s.heard("penalty_onfield_l"));
  EXPECT_FALSE(s.heard("time_up"));
  EXPECT_EQ(s.said.back(), "penalty_setup_r");
  EXPECT_EQ(s.sim->state().ball.pos, Vec2(-32.5, 0.0));
  // The keeper of the team whose own goal is the far one is brought close to the penalty goal.
  EXPECT_EQ(s.sim->state().player({Side::Right, 1}).pos, Vec2(-42.5, 10.0));
}

TEST(PenaltyShootOut, NotWhenTheGameIsWonOrShootOutsAreOff) {
  ShootOut won;
  won.sim->mutableState().game.score = {1, 0};
  ASSERT_TRUE(won.stepUntil(PlayMode::TimeOver, 200));
  EXPECT_TRUE(won.heard("time_up"));
  EXPECT_FALSE(won.heard("penalty_onfield_l"));
  ServerParam off;
  off.penalty_shoot_outs = false;
  ShootOut drawn(off);
  ASSERT_TRUE(drawn.stepUntil(PlayMode::TimeOver, 200));
  EXPECT_TRUE(drawn.heard("time_up"));
  EXPECT_EQ(drawn.game().time, 20);
}

TEST(PenaltyShootOut, SetupEndsAfterPenSetupWaitWithThePlayersPlaced) {
  ShootOut s;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltySetupRight, 200));
  const int start = s.game().time;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyReadyRight));
  // The first setup starts inside the referee pass that also counts its first cycle (rcssserver's
  // PenaltyRef::analyse starts the shoot-out and then analyses it), so it lasts pen_setup_wait.
  EXPECT_EQ(s.game().time - start, s.sim->serverParam().pen_setup_wait);
  const WorldState& w = s.sim->state();
  // The taker next to the ball, the other field players in the centre circle, the defending keeper
  // brought back to its goal line, the kicking keeper beside the goal off the pitch.
  int at_ball = 0;
  for (int unum = 2; unum <= 4; ++unum) {
    const Vec2 pos = w.player({Side::Right, unum}).pos;
    if ((pos - w.ball.pos).norm() <= 2.0 + 1e-9) ++at_ball;
    else EXPECT_LE(pos.norm(), 9.15) << unum;
    EXPECT_LE(w.player({Side::Left, unum}).pos.norm(), 9.15) << unum;
  }
  EXPECT_EQ(at_ball, 1);
  EXPECT_LE(w.player({Side::Left, 1}).pos.x(), -52.5 + s.sim->serverParam().pen_max_goalie_dist_x);
  EXPECT_GE(std::abs(w.player({Side::Right, 1}).pos.x()), 52.5);
}

TEST(PenaltyShootOut, NoKickWithinPenReadyWaitIsAMiss) {
  ShootOut s;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyReadyRight));
  const int start = s.game().time;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyMissRight));
  EXPECT_EQ(s.game().time - start, s.sim->serverParam().pen_ready_wait + 1);
  EXPECT_EQ(s.game().penalty_miss[1], 1);
  EXPECT_TRUE(s.heard("penalty_miss_r"));
  // pen_before_setup_wait later the other side sets up.
  const int miss = s.game().time;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltySetupLeft));
  EXPECT_EQ(s.game().time - miss, s.sim->serverParam().pen_before_setup_wait + 1);
}

TEST(PenaltyShootOut, AKickIntoTheGoalScores) {
  ShootOut s;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyReadyRight));
  s.keeperAside("Alpha");
  s.shoot("Beta", 2);
  EXPECT_EQ(s.mode(), PlayMode::PenaltyTakenRight);
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyScoreRight, 200));
  EXPECT_EQ(s.game().penalty_score[1], 1);
  EXPECT_EQ(s.game().score[1], 0) << "penalties do not count as goals";
  EXPECT_LT(s.sim->state().ball.pos.x(), -52.5);
}

TEST(PenaltyShootOut, KickingDuringTheSetupIsAFoulAndAMissForTheKicker) {
  ShootOut s;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltySetupRight, 200));
  s.shoot("Beta", 2);
  EXPECT_TRUE(s.heard("penalty_foul_r"));
  EXPECT_EQ(s.mode(), PlayMode::PenaltyMissRight);
  EXPECT_EQ(s.game().penalty_miss[1], 1);
  EXPECT_EQ(s.sim->state().ball.pos, Vec2(-32.5, 0.0)) << "a forbidden kick does not move the ball";
}

TEST(PenaltyShootOut, ADefendingFieldPlayerKickingIsAGoalForTheKicker) {
  ShootOut s;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyReadyRight));
  s.shoot("Alpha", 3);
  EXPECT_TRUE(s.heard("penalty_foul_l"));
  EXPECT_EQ(s.mode(), PlayMode::PenaltyScoreRight);
  EXPECT_EQ(s.game().penalty_score[1], 1);
}

TEST(PenaltyShootOut, ASecondPlayerOfTheKickingTeamTouchingTheBallIsAFoul) {
  ShootOut s;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyReadyRight));
  s.keeperAside("Alpha");
  s.shoot("Beta", 2);
  ASSERT_EQ(s.mode(), PlayMode::PenaltyTakenRight);
  s.step();
  s.shoot("Beta", 3);
  EXPECT_TRUE(s.heard("penalty_foul_r"));
  EXPECT_EQ(s.mode(), PlayMode::PenaltyMissRight);
}

TEST(PenaltyShootOut, AKeeperCatchInsideTheAreaIsAMiss) {
  ShootOut s;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyReadyRight));
  s.trainer("(move (player Alpha 1) -45 0 0)");
  s.shoot("Beta", 2);
  for (int i = 0; i < 30 && s.mode() == PlayMode::PenaltyTakenRight; ++i) {
    const Vec2 ball = s.sim->state().ball.pos;
    const Vec2 keeper = s.sim->state().player({Side::Left, 1}).pos;
    if ((ball - keeper).norm() < 1.5) s.sim->executePlayerCommands({Side::Left, 1}, "(catch 0)");
    s.step();
  }
  EXPECT_EQ(s.mode(), PlayMode::PenaltyMissRight);
  EXPECT_FALSE(s.heard("penalty_foul_l"));
  EXPECT_FALSE(s.heard("goalie_catch_ball_l")) << "no catch announcement during penalties";
}

// A whole shoot-out: the right team scores three, the left misses three; after six kicks the left
// can no longer draw level (2 kicks left, 3 behind), so the right wins at once.
TEST(PenaltyShootOut, FullShootOutEndsWhenOneSideCannotCatchUp) {
  ShootOut s;
  for (int round = 0; round < 3; ++round) {
    ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyReadyRight)) << round;
    s.keeperAside("Alpha");
    s.shoot("Beta", 2 + round);
    ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyScoreRight, 200)) << round;
    ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyReadyLeft)) << round;
    if (round < 2) {
      ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyMissLeft)) << round;  // no kick: a miss
    }
  }
  ASSERT_TRUE(s.stepUntil(PlayMode::TimeOver, 200));
  EXPECT_TRUE(s.heard("penalty_winner_r"));
  EXPECT_EQ(s.game().penalty_score, (std::array<int, 2>{0, 3}));
  EXPECT_EQ(s.game().penalty_miss, (std::array<int, 2>{3, 0}));
  EXPECT_TRUE(s.sim->isGameOver());
}

// Level after pen_nr_kicks each: sudden death, decided after the first pair that differs.
TEST(PenaltyShootOut, SuddenDeathAfterTheRegularKicks) {
  ShootOut s;
  for (int kick = 0; kick < 10; ++kick) ASSERT_TRUE(s.stepUntil(kick % 2 == 0 ? PlayMode::PenaltyMissRight : PlayMode::PenaltyMissLeft)) << kick;
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyReadyRight));
  s.keeperAside("Alpha");
  s.shoot("Beta", 2);
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyScoreRight, 200));
  EXPECT_FALSE(s.heard("penalty_winner_r")) << "the left team still has its kick of this round";
  ASSERT_TRUE(s.stepUntil(PlayMode::PenaltyMissLeft));
  ASSERT_TRUE(s.stepUntil(PlayMode::TimeOver, 50));
  EXPECT_TRUE(s.heard("penalty_winner_r"));
}

TEST(PenaltyShootOut, NoWinnerAfterTheExtraKicksIsADrawOrACoinToss) {
  ShootOut s;
  ASSERT_TRUE(s.stepUntil(PlayMode::TimeOver, 5000));
  EXPECT_TRUE(s.heard("penalty_draw"));
  // rcssserver stops only when MORE than 2 * (pen_nr_kicks + pen_max_extra_kicks) kicks were taken,
  // so the right team (first to kick) has taken one more.
  EXPECT_EQ(s.game().penalty_miss, (std::array<int, 2>{10, 11}));
  EXPECT_FALSE(s.game().penalty_winner);
  ServerParam toss;
  toss.pen_random_winner = true;
  ShootOut t(toss);
  ASSERT_TRUE(t.stepUntil(PlayMode::TimeOver, 5000));
  EXPECT_TRUE(t.heard("penalty_winner_l"));
  EXPECT_EQ(t.game().penalty_winner, Side::Left);
}

}  // namespace
}  // namespace pg::server::test
