// Effects of player commands on the world (spec 3): the exclusive body slot, mode restrictions,
// clamps, replies, and the catch/tackle/pointto/attentionto/ear/say details.
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"

namespace pg::server::test {
namespace {

const PlayerId kP1{Side::Left, 1};
const PlayerId kP2{Side::Left, 2};

PlayerState& player(Simulation& sim, PlayerId id) { return sim.mutableState().player(id); }

TEST(BodySlot, FirstBodyCommandWinsLaterOnesAreIgnored) {
  auto sim = makeTrainerGame();
  player(*sim, kP1).pos = Vec2(-10, 0);
  sim->executePlayerCommands(kP1, "(dash 100)(turn 30)(dash 50 90)");
  sim->step();
  const PlayerState& p = sim->state().player(kP1);
  EXPECT_EQ(p.counters.dash, 1);
  EXPECT_EQ(p.counters.turn, 0);
  EXPECT_NEAR(p.pos.x(), -9.4, 1e-9);  // one full-power dash straight ahead
  // The slot is free again in the next cycle.
  sim->executePlayerCommands(kP1, "(turn 30)");
  EXPECT_EQ(sim->state().player(kP1).counters.turn, 1);
}

TEST(BodySlot, FailedKickUsesTheSlot) {
  auto sim = makeTrainerGame();
  player(*sim, kP1).pos = Vec2(0, 0);
  sim->mutableState().ball.pos = Vec2(5, 0);
  sim->executePlayerCommands(kP1, "(kick 100 0)(dash 100)");
  sim->step();
  const PlayerState& p = sim->state().player(kP1);
  EXPECT_EQ(p.counters.kick, 0);
  EXPECT_EQ(p.counters.dash, 0);
  EXPECT_TRUE(p.kickedLastCycle());
  EXPECT_TRUE(p.shown_flags.kick_fault);
}

TEST(BodySlot, SplitDashChecksOnlyTheLegSlots) {
  auto sim = makeTrainerGame();
  player(*sim, kP1).pos = Vec2(0, 10);
  sim->mutableState().ball.pos = Vec2(0.5, 10);
  sim->executePlayerCommands(kP1, "(kick 10 0)(dash (l 100 0) (r 100 0))");
  sim->step();
  EXPECT_EQ(sim->state().player(kP1).counters.kick, 1);
  EXPECT_EQ(sim->state().player(kP1).counters.dash, 1);  // the real server's quirk
}

TEST(Move, OnlyBeforeKickOffOrAfterGoalMirroredForTheRightTeam) {
  auto sim = makeRefereedGame(1, 1);
  CommandResult r = sim->executePlayerCommands(kP1, "(move -20 -10)");
  EXPECT_TRUE(r.replies.empty());
  EXPECT_EQ(sim->state().player(kP1).pos, Vec2(-20, -10));
  sim->executePlayerCommands({Side::Right, 1}, "(move -20 -10)");
  EXPECT_EQ(sim->state().player({Side::Right, 1}).pos, Vec2(20, 10));
  sim->step();
  r = sim->executePlayerCommands(kP1, "(move 5 0)");
  ASSERT_EQ(r.replies.size(), 1u);
  EXPECT_EQ(r.replies[0], "(warning moving_to_opponent_field)");
  sim->step();  // before kick-off a player in the wrong half goes to a random spot of its own half
  EXPECT_LE(sim->state().player(kP1).pos.x(), 0.0);
  // During kick_off_l it is pushed back to x = -player_size instead.
  sim->startKickOff();
  player(*sim, kP1).pos = Vec2(3, 4);
  sim->step();
  EXPECT_NEAR(sim->state().player(kP1).pos.x(), -0.3, 1e-9);
  EXPECT_NEAR(sim->state().player(kP1).pos.y(), 4.0, 1e-9);
  sim->mutableState().game.play_mode = PlayMode::BeforeKickOff;
  sim->startKickOff();
  sim->executePlayerCommands(kP1, "(kick 100 0)");  // not kickable: stays kick_off_l
  sim->mutableState().game.play_mode = PlayMode::PlayOn;
  sim->step();
  const Vec2 before = sim->state().player(kP1).pos;
  sim->executePlayerCommands(kP1, "(move -30 0)(turn 40)");
  EXPECT_EQ(sim->state().player(kP1).pos, before);           // refused in play_on ...
  EXPECT_EQ(sim->state().player(kP1).counters.turn, 1);      // ... without using the slot
}

TEST(TurnNeck, ClampsAndOncePerCycle) {
  auto sim = makeTrainerGame();
  sim->executePlayerCommands(kP1, "(turn_neck 120)(turn_neck -50)");
  EXPECT_DOUBLE_EQ(sim->state().player(kP1).neck, 90.0);
  EXPECT_EQ(sim->state().player(kP1).counters.turn_neck, 1);
  sim->step();
  sim->executePlayerCommands(kP1, "(turn_neck -500)");
  EXPECT_DOUBLE_EQ(sim->state().player(kP1).neck, -90.0);  // moment clamped to -180, then angle to -90
}

TEST(Turn, InertiaDividesTheMoment) {
  auto sim = makeTrainerGame();
  player(*sim, kP1).vel = Vec2(0.5, 0);
  sim->executePlayerCommands(kP1, "(turn 180)");
  EXPECT_NEAR(sim->state().player(kP1).body, 180.0 / 3.5, 1e-9);
}

TEST(ChangeView, SynchSeeIgnoresLowQualityAndCountsTheRest) {
  auto sim = makeTrainerGame();
  ASSERT_TRUE(sim->state().player(kP1).synch_see);  // forced for v18+
  sim->executePlayerCommands(kP1, "(change_view wide low)");
  EXPECT_EQ(sim->state().player(kP1).view_width, ViewWidth::Normal);
  EXPECT_EQ(sim->state().player(kP1).counters.change_view, 0);
  sim->executePlayerCommands(kP1, "(change_view narrow)(change_view wide high)");
  EXPECT_EQ(sim->state().player(kP1).view_width, ViewWidth::Wide);
  EXPECT_EQ(sim->state().player(kP1).counters.change_view, 2);
}

TEST(ChangeFocus, ClampsDistanceAndDirectionToHalfTheViewAngle) {
  auto sim = makeTrainerGame();
  sim->executePlayerCommands(kP1, "(change_focus 50 100)");
  EXPECT_DOUBLE_EQ(sim->state().player(kP1).focus_dist, 40.0);
  EXPECT_DOUBLE_EQ(sim->state().player(kP1).focus_dir, 60.0);  // synch normal view = 120 deg
  sim->executePlayerCommands(kP1, "(change_focus -100 -10)");
  EXPECT_DOUBLE_EQ(sim->state().player(kP1).focus_dist, 0.0);
  EXPECT_DOUBLE_EQ(sim->state().player(kP1).focus_dir, 50.0);
  EXPECT_EQ(sim->state().player(kP1).counters.change_focus, 2);
}

TEST(Replies, ScoreSynchSeeGaussianClangCompression) {
  auto sim = makeTrainerGame();
  sim->mutableState().game.score = {2, 1};
  const CommandResult r =
      sim->executePlayerCommands(kP1, "(score)(synch_see)(gaussian_see)(clang (ver 7 8))(compression 3)(compression 12)(sense_body)(done)");
  ASSERT_EQ(r.replies.size(), 5u);
  EXPECT_EQ(r.replies[0], "(score " + std::to_string(sim->state().game.time) + " 2 1)");
  EXPECT_EQ(r.replies[1], "(ok synch_see)");
  EXPECT_EQ(r.replies[2], "(ok gaussian_see)");
  EXPECT_EQ(r.replies[3], "(ok clang (ver 7 8))");
  EXPECT_EQ(r.replies[4], "(ok compression 3)");
  EXPECT_EQ(r.compression, 3);
  EXPECT_TRUE(r.sense_body_requested);
  EXPECT_TRUE(r.done);
  EXPECT_EQ(sim->executePlayerCommands(kP1, "(foo)").replies.at(0), "(error illegal_command_form)");
}

TEST(Say, QueuedWithSpeakerAndDroppedWhenTooLong) {
  auto sim = makeTrainerGame();
  sim->executePlayerCommands(kP1, "(say \"hello\")");
  sim->executePlayerCommands(kP1, "(say \"toolongmessage\")");
  const SimEvents ev = sim->takeEvents();
  ASSERT_EQ(ev.says.size(), 1u);
  EXPECT_EQ(ev.says[0].text, "hello");
  EXPECT_EQ(ev.says[0].speaker, kP1);
  EXPECT_EQ(sim->state().player(kP1).counters.say, 1);
}

TEST(PointTo, BanAndDuration) {
  auto sim = makeTrainerGame();
  const ServerParam& sp = sim->serverParam();
  player(*sim, kP1).pos = Vec2(0, 0);
  sim->executePlayerCommands(kP1, "(pointto 10 90)");
  const PlayerState& p = sim->state().player(kP1);
  EXPECT_TRUE(p.arm.pointing(sp.point_to_duration));
  EXPECT_NEAR(p.arm.target.y(), 10.0, 1e-9);
  EXPECT_EQ(p.counters.pointto, 1);
  sim->executePlayerCommands(kP1, "(pointto off)");  // not movable yet: ignored
  EXPECT_EQ(p.counters.pointto, 1);
  for (int i = 0; i < sp.point_to_ban; ++i) sim->step();
  EXPECT_TRUE(p.arm.movable(sp.point_to_ban));
  for (int i = sp.point_to_ban; i < sp.point_to_duration; ++i) sim->step();
  EXPECT_FALSE(p.arm.pointing(sp.point_to_duration));
}

TEST(AttentionTo, TargetsTeammatesButNotSelf) {
  auto sim = makeTrainerGame();
  sim->executePlayerCommands(kP1, "(attentionto our 1)");
  EXPECT_FALSE(sim->state().player(kP1).attention.has_value());
  sim->executePlayerCommands(kP1, "(attentionto Alpha 2)");
  EXPECT_EQ(sim->state().player(kP1).attention, kP2);
  sim->executePlayerCommands(kP1, "(attentionto off)");
  EXPECT_FALSE(sim->state().player(kP1).attention.has_value());
  EXPECT_EQ(sim->state().player(kP1).counters.attentionto, 2);
}

TEST(Ear, SwitchesFormsPerTeam) {
  auto sim = makeTrainerGame();
  sim->executePlayerCommands(kP1, "(ear (off opp))");
  EXPECT_TRUE(sim->state().player(kP1).ear.complete[0]);
  EXPECT_FALSE(sim->state().player(kP1).ear.complete[1]);
  sim->executePlayerCommands(kP1, "(ear (on our partial))");
  EXPECT_TRUE(sim->state().player(kP1).ear.partial[0]);
  EXPECT_EQ(sim->executePlayerCommands(kP1, "(ear (on Zeta))").replies.at(0), "(error no team with name Zeta)");
}

TEST(Bye, DisablesAndBenchesThePlayer) {
  auto sim = makeTrainerGame();
  const CommandResult r = sim->executePlayerCommands(kP2, "(bye)(dash 100)");
  EXPECT_TRUE(r.bye);
  EXPECT_FALSE(sim->state().player(kP2).enabled);
  EXPECT_DOUBLE_EQ(sim->state().player(kP2).pos.y(), -37.0);
  EXPECT_TRUE(sim->executePlayerCommands(kP2, "(dash 100)").replies.empty());
}

TEST(Tackle, PushesTheBallAndFreezesTheBody) {
  auto sim = makeTrainerGame();
  player(*sim, kP1).pos = Vec2(0, 0);
  sim->mutableState().ball.pos = Vec2(1.0, 0);
  sim->executePlayerCommands(kP1, "(tackle 0)");
  // fail = (1/2)^6 < 1: success (noise off), accel = 2.7 * (1 - 0) * (1 - 0)
  EXPECT_NEAR(sim->state().ball.accel.x(), 2.7, 1e-9);
  EXPECT_EQ(sim->state().player(kP1).counters.tackle, 1);
  for (int i = 0; i < 9; ++i) {
    sim->step();
    sim->executePlayerCommands(kP1, "(turn 10)");
    EXPECT_EQ(sim->state().player(kP1).counters.turn, 0) << "cycle " << i;
  }
  sim->step();
  sim->executePlayerCommands(kP1, "(turn 10)");
  EXPECT_EQ(sim->state().player(kP1).counters.turn, 1);
}

TEST(Tackle, BackwardsIsAlwaysAFault) {
  auto sim = makeTrainerGame();
  player(*sim, kP1).pos = Vec2(0, 0);
  sim->mutableState().ball.pos = Vec2(-0.5, 0);
  sim->executePlayerCommands(kP1, "(tackle 180)");
  EXPECT_EQ(sim->state().ball.accel, Vec2(0, 0));
  EXPECT_TRUE(sim->state().player(kP1).flags.tackle_fault);
}

TEST(Catch, GoalieCatchesInsideTheAreaAndGetsAFreeKick) {
  auto sim = makeRefereedGame(1, 1);
  sim->startKickOff();
  sim->mutableState().game.play_mode = PlayMode::PlayOn;
  PlayerState& g = player(*sim, kP1);
  ASSERT_TRUE(g.goalie);
  g.pos = Vec2(-50, 0);
  sim->mutableState().ball.pos = Vec2(-49.5, 0.2);
  sim->takeEvents();
  sim->executePlayerCommands(kP1, "(catch 0)");
  const SimEvents ev = sim->takeEvents();
  ASSERT_GE(ev.referee.size(), 2u);
  EXPECT_EQ(ev.referee[0], "goalie_catch_ball_l");
  EXPECT_EQ(ev.referee[1], "free_kick_l");
  EXPECT_EQ(sim->state().game.play_mode, PlayMode::FreeKickLeft);
  EXPECT_EQ(sim->state().ball_holder, kP1);
  EXPECT_NEAR((sim->state().ball.pos - g.pos).norm(), 0.385, 1e-6);  // goalie stepped to touch the ball
  EXPECT_EQ(g.catch_ban, 5);
  // While holding the ball the goalie may move twice.
  sim->step();
  EXPECT_TRUE(sim->executePlayerCommands(kP1, "(move -45 5)").replies.empty());
  sim->step();
  EXPECT_TRUE(sim->executePlayerCommands(kP1, "(move -46 5)").replies.empty());
  sim->step();
  EXPECT_EQ(sim->executePlayerCommands(kP1, "(move -47 5)").replies.at(0), "(error too_many_moves)");
}

TEST(Catch, FaultsForFieldPlayersBanAndOutsideTheArea) {
  auto sim = makeRefereedGame(2, 1);
  sim->startKickOff();
  sim->mutableState().game.play_mode = PlayMode::PlayOn;
  player(*sim, kP2).pos = Vec2(-50, 0);
  sim->mutableState().ball.pos = Vec2(-49.5, 0);
  sim->executePlayerCommands(kP2, "(catch 0)");  // not a goalie
  EXPECT_TRUE(sim->state().player(kP2).flags.catch_fault);
  EXPECT_EQ(sim->state().player(kP2).counters.catch_, 0);
  player(*sim, kP1).pos = Vec2(-50, 5);
  sim->executePlayerCommands(kP1, "(catch 90)");  // ball behind: outside the catch rectangle
  EXPECT_TRUE(sim->state().player(kP1).flags.catch_fault);
  EXPECT_EQ(sim->state().player(kP1).catch_ban, 5);
  EXPECT_FALSE(sim->state().ball_holder.has_value());
}

// rcssserver 19.0.0 (player.cpp, goalieCatch) sets the catch ban before it tests the ball against the
// catchable area, so a catch that misses the area still bans the next catch_ban_cycle cycles; 13.2.2
// sets it only after the ball was in the area and the catch_probability draw passed.
TEST(Catch, OnlyThirteenTwoTwoLetsTheKeeperRetryRightAfterACatchThatMissedTheArea) {
  for (const CatchRules rules : {CatchRules::Rcssserver19, CatchRules::Rcssserver13}) {
    SCOPED_TRACE(rules == CatchRules::Rcssserver19 ? "rcssserver 19" : "rcssserver 13.2.2");
    auto sim = makeRefereedGame(1, 1);
    sim->setCatchRules(rules);
    sim->startKickOff();
    sim->mutableState().game.play_mode = PlayMode::PlayOn;
    PlayerState& g = player(*sim, kP1);
    ASSERT_TRUE(g.goalie);
    g.pos = Vec2(-50, 0);
    g.body = g.body_committed = 0.0;
    sim->mutableState().ball.pos = Vec2(-48, 0);  // 2 m straight ahead: beyond every type's area
    sim->executePlayerCommands(kP1, "(catch 0)");
    EXPECT_TRUE(g.flags.catch_fault);
    EXPECT_EQ(g.catch_ban, rules == CatchRules::Rcssserver19 ? 5 : 0);
    sim->step();
    sim->mutableState().ball.pos = g.pos + Vec2(0.8, 0);  // the next cycle the ball is in the area
    sim->mutableState().ball.vel = Vec2(0, 0);
    sim->executePlayerCommands(kP1, "(catch 0)");
    if (rules == CatchRules::Rcssserver19) {
      EXPECT_TRUE(g.flags.catch_fault);
      EXPECT_EQ(sim->state().game.play_mode, PlayMode::PlayOn);
    } else {
      EXPECT_FALSE(g.flags.catch_fault);
      EXPECT_EQ(sim->state().game.play_mode, PlayMode::FreeKickLeft);
      EXPECT_EQ(g.catch_ban, 5);
    }
  }
}

// A failed catch_probability draw in the area: rcssserver 19 punches the ball back along the catch
// direction and bans; 13.2.2 leaves the ball as it was and sets no ban.
TEST(Catch, AFailedDrawPunchesTheBallOnlyUnderNineteensRules) {
  for (const CatchRules rules : {CatchRules::Rcssserver19, CatchRules::Rcssserver13}) {
    SCOPED_TRACE(rules == CatchRules::Rcssserver19 ? "rcssserver 19" : "rcssserver 13.2.2");
    ServerParam sp;
    sp.catch_probability = 0.2;  // noise off: a draw with p < 0.5 fails
    auto sim = makeRefereedGame(1, 1, sp);
    sim->setCatchRules(rules);
    sim->startKickOff();
    sim->mutableState().game.play_mode = PlayMode::PlayOn;
    PlayerState& g = player(*sim, kP1);
    g.pos = Vec2(-50, 0);
    g.body = g.body_committed = 0.0;
    sim->mutableState().ball.pos = Vec2(-49.4, 0);
    sim->mutableState().ball.vel = Vec2(-1.0, 0.2);
    sim->executePlayerCommands(kP1, "(catch 0)");
    EXPECT_TRUE(g.flags.catch_fault);
    EXPECT_EQ(sim->state().game.play_mode, PlayMode::PlayOn);
    if (rules == CatchRules::Rcssserver19) {
      EXPECT_NEAR(sim->state().ball.accel.x(), 2.0, 1e-9);  // (-1, 0.2) becomes (1, 0.2)
      EXPECT_NEAR(sim->state().ball.accel.y(), 0.0, 1e-9);
      EXPECT_EQ(g.catch_ban, 5);
    } else {
      EXPECT_EQ(sim->state().ball.accel, Vec2(0, 0));
      EXPECT_EQ(g.catch_ban, 0);
    }
  }
}

}  // namespace
}  // namespace pg::server::test

namespace pg::server::test {
namespace {

TEST(CycleFlags, VisibleRightAfterTheStepAndFreshForTheNextCycle) {
  auto sim = makeTrainerGame();
  sim->mutableState().player(kP1).pos = Vec2(0, 0);
  sim->mutableState().ball.pos = Vec2(0.3, 0);
  sim->executePlayerCommands(kP1, "(kick 10 180)");  // pulled onto the player: a collision in the step
  sim->step();
  EXPECT_TRUE(sim->state().player(kP1).flags.ball_collision);
  EXPECT_TRUE(sim->state().player(kP1).flags.kick);
  EXPECT_TRUE(sim->state().player(kP1).shown_flags.kick);
  sim->mutableState().ball.pos = Vec2(10, 0);
  sim->executePlayerCommands(kP1, "(turn 10)");
  EXPECT_FALSE(sim->state().player(kP1).flags.ball_collision);
  EXPECT_FALSE(sim->state().player(kP1).flags.kick);
}

}  // namespace
}  // namespace pg::server::test
