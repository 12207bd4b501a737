// Trainer commands and their replies as the real server sends them (physics-noise-off-raw.log).
#include <gtest/gtest.h>

#include "test_support.h"

namespace pg::server::test {
namespace {

std::string only(const TrainerResult& r) { return r.replies.size() == 1 ? r.replies[0] : "<" + std::to_string(r.replies.size()) + " replies>"; }

TEST(Trainer, StartAndChangeMode) {
  Simulation sim(noiseOffParams(), fixturePlayerParams(), 1, false);
  sim.connect("Alpha", false, 19);
  EXPECT_EQ(only(sim.executeTrainerCommand("(start)")), "(ok start)");
  EXPECT_EQ(sim.state().game.play_mode, PlayMode::KickOffLeft);
  EXPECT_EQ(only(sim.executeTrainerCommand("(change_mode play_on)")), "(ok change_mode)");
  EXPECT_EQ(sim.state().game.play_mode, PlayMode::PlayOn);
  EXPECT_EQ(only(sim.executeTrainerCommand("(change_mode nonsense)")), "(error illegal_mode)");
  const SimEvents ev = sim.takeEvents();
  ASSERT_EQ(ev.referee.size(), 2u);
  EXPECT_EQ(ev.referee[1], "play_on");
}

TEST(Trainer, MoveBallAndPlayerWithTheRealArgumentForms) {
  auto sim = makeTrainerGame();
  EXPECT_EQ(only(sim->executeTrainerCommand("(move (ball) 1 2)")), "(ok move)");
  EXPECT_EQ(sim->state().ball.pos, Vec2(1, 2));
  EXPECT_EQ(only(sim->executeTrainerCommand("(move (ball) 3 4 0 0.5 -0.5)")), "(ok move)");
  EXPECT_EQ(sim->state().ball.vel, Vec2(0.5, -0.5));
  // Four numbers (no dummy angle) are refused, as on the real server.
  EXPECT_EQ(only(sim->executeTrainerCommand("(move (ball) 3 4 0.5 -0.5)")), "(error illegal_command_form)");
  EXPECT_EQ(only(sim->executeTrainerCommand("(move (player Alpha 1) -40 0 45 0.2 0)")), "(ok move)");
  const PlayerState& p = sim->state().player({Side::Left, 1});
  EXPECT_EQ(p.pos, Vec2(-40, 0));
  EXPECT_EQ(p.body_committed, 45.0);
  EXPECT_EQ(p.vel, Vec2(0.2, 0));
  EXPECT_EQ(only(sim->executeTrainerCommand("(move (player Alpha 12) 0 0)")), "(error illegal_object_form)");
  EXPECT_EQ(only(sim->executeTrainerCommand("(move (player Zeta 1) 0 0)")), "(ok move)");  // unknown team: no effect
}

TEST(Trainer, RecoverEarEyeTeamNamesCheckBallLook) {
  auto sim = makeTrainerGame();
  sim->mutableState().player({Side::Left, 1}).stamina = 100;
  EXPECT_EQ(only(sim->executeTrainerCommand("(recover)")), "(ok recover)\n");
  EXPECT_EQ(sim->state().player({Side::Left, 1}).stamina, 8000);
  TrainerResult ear = sim->executeTrainerCommand("(ear on)");
  EXPECT_EQ(only(ear), "(ok ear on)");
  EXPECT_EQ(ear.ear, true);
  TrainerResult eye = sim->executeTrainerCommand("(eye off)");
  EXPECT_EQ(only(eye), "(ok eye off)");
  EXPECT_EQ(eye.eye, false);
  EXPECT_EQ(only(sim->executeTrainerCommand("(eye maybe)")), "(error illegal_command_form)");
  EXPECT_EQ(only(sim->executeTrainerCommand("(team_names)")), "(ok team_names (team l Alpha))\n");
  sim->executeTrainerCommand("(move (ball) 0 0)");
  EXPECT_EQ(only(sim->executeTrainerCommand("(check_ball)")), "(ok check_ball " + std::to_string(sim->state().game.time) + " in_field)");
  EXPECT_EQ(only(sim->executeTrainerCommand("(look)")).rfind("(ok look ", 0), 0u);
  EXPECT_TRUE(sim->executeTrainerCommand("(done)").done);
  EXPECT_EQ(only(sim->executeTrainerCommand("(fly)")), "(error unknown_command)");
  EXPECT_EQ(only(sim->executeTrainerCommand("garbage")), "(error illegal_command_form)");
}

TEST(Trainer, ChangePlayerType) {
  auto sim = makeTrainerGame();
  EXPECT_EQ(only(sim->executeTrainerCommand("(change_player_type Alpha 1 3)")), "(ok change_player_type Alpha 1 3)");
  EXPECT_EQ(sim->state().player({Side::Left, 1}).type, 3);
  EXPECT_EQ(sim->takeEvents().type_changes.size(), 1u);
  EXPECT_EQ(only(sim->executeTrainerCommand("(change_player_type Alpha 1 18)")), "(error out_of_range_player_type)");
  EXPECT_EQ(only(sim->executeTrainerCommand("(change_player_type Zeta 1 2)")), "(warning no_team_found)");
  EXPECT_EQ(only(sim->executeTrainerCommand("(change_player_type Alpha 9 2)")), "(warning no_such_player)");
}

TEST(Trainer, SayIsQueuedForHearDelivery) {
  auto sim = makeTrainerGame();
  EXPECT_EQ(only(sim->executeTrainerCommand("(say \"go left\")")), "(ok say)");
  EXPECT_EQ(only(sim->executeTrainerCommand("(say)")), "(error illegal_command_form)");
  const SimEvents ev = sim->takeEvents();
  ASSERT_EQ(ev.trainer_says.size(), 1u);
  EXPECT_EQ(ev.trainer_says[0], "go left");
}

// rcssserver's Coach::parseMsg hands the whole datagram to one parse_command, which reads the first
// command only: "(change_mode play_on)(move (ball) 5 5)" changes the mode and ignores the move, and a
// trailing (done) is not seen. The command name is the run of [-0-9a-zA-Z.+*/?<>_] after '('.
TEST(Trainer, OneCommandPerDatagramAsTheRealServer) {
  auto sim = makeTrainerGame();
  const Vec2 ball = sim->state().ball.pos;
  const TrainerResult r = sim->executeTrainerCommand("(change_mode play_on)(move (ball) 5 5)(done)");
  EXPECT_EQ(only(r), "(ok change_mode)");
  EXPECT_FALSE(r.done);
  EXPECT_EQ(sim->state().game.play_mode, PlayMode::PlayOn);
  EXPECT_EQ(sim->state().ball.pos, ball);
  EXPECT_EQ(only(sim->executeTrainerCommand("(ear on)(eye on)")), "(ok ear on)");
  EXPECT_EQ(only(sim->executeTrainerCommand("(check_ball)(fly)")).rfind("(ok check_ball ", 0), 0u);
  EXPECT_EQ(only(sim->executeTrainerCommand("(done)(check_ball)")), "<0 replies>");
  EXPECT_EQ(only(sim->executeTrainerCommand("(recover!)")), "(ok recover)\n");  // name stops at '!'
  EXPECT_EQ(only(sim->executeTrainerCommand("(!recover)")), "(error illegal_command_form)");
}

}  // namespace
}  // namespace pg::server::test

namespace pg::server::test {
namespace {

// rcssserver's look lists the goals in field order (right first) and prints body and neck through an
// int after the radian round trip: a body of 30 degrees reads 29, -45.5 reads -45.
TEST(Trainer, LookPrintsGoalsRightFirstAndTruncatedIntegerAngles) {
  auto sim = makeTrainerGame();
  ASSERT_EQ(only(sim->executeTrainerCommand("(move (player Alpha 1) -40 5 30 0 0)")), "(ok move)");
  sim->mutableState().player({Side::Left, 1}).neck_committed = -45.5;
  const std::string look = only(sim->executeTrainerCommand("(look)"));
  EXPECT_NE(look.find(" ((g r) 52.5 0) ((g l) -52.5 0) ((b) "), std::string::npos) << look;
  EXPECT_NE(look.find("((p \"Alpha\" 1) -40 5 0 0 29 -45)"), std::string::npos) << look;
}

}  // namespace
}  // namespace pg::server::test
