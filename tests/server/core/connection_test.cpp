// Init, reconnect and bye with the real server's replies (spec 1.2, 1.5; session-v19.log).
#include <gtest/gtest.h>

#include "test_support.h"

namespace pg::server::test {
namespace {

Simulation makeSim() { return Simulation(ServerParam{}, fixturePlayerParams(false), 1, false); }

TEST(Connection, SidesAndUniformNumbersInConnectionOrder) {
  Simulation sim = makeSim();
  ConnectResult a = sim.handleInitDatagram("(init Alpha (version 19))");
  ASSERT_TRUE(a.ok());
  EXPECT_EQ(*a.player, (PlayerId{Side::Left, 1}));
  EXPECT_EQ(a.mode, PlayMode::BeforeKickOff);
  ConnectResult g = sim.handleInitDatagram("(init Alpha (version 19) (goalie))");
  ASSERT_TRUE(g.ok());
  EXPECT_EQ(g.player->unum, 2);
  EXPECT_TRUE(sim.state().player(*g.player).goalie);
  ConnectResult b = sim.handleInitDatagram("(init Beta (version 18))");
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(*b.player, (PlayerId{Side::Right, 1}));
  // Initial placement off the pitch at (-3 unum, -37) / (+3 unum, -37).
  EXPECT_EQ(sim.state().player({Side::Left, 2}).pos, Vec2(-6, -37));
  EXPECT_EQ(sim.state().player({Side::Right, 1}).pos, Vec2(3, -37));
  EXPECT_EQ(sim.state().player({Side::Right, 1}).body_committed, 180.0);
  sim.step();
  EXPECT_EQ(sim.state().player({Side::Right, 1}).body_committed, 0.0);  // both teams face 0 after a step
  EXPECT_EQ(sim.connectedCount(), 3);
  EXPECT_FALSE(sim.allPlayersConnected());
}

TEST(Connection, ErrorRepliesOfTheRealServer) {
  Simulation sim = makeSim();
  ASSERT_TRUE(sim.handleInitDatagram("(init Alpha (version 19))").ok());
  ASSERT_TRUE(sim.handleInitDatagram("(init Alpha (version 19) (goalie))").ok());
  EXPECT_EQ(sim.handleInitDatagram("(init Alpha (version 99))").error,
            "(error no_more_player_or_goalie_or_illegal_client_version)");
  EXPECT_EQ(sim.handleInitDatagram("(init Alpha (version 19) (goalie))").error,
            "(error no_more_player_or_goalie_or_illegal_client_version)");
  EXPECT_EQ(sim.handleInitDatagram("(init !bad (version 19))").error, "(error illegal_teamname)");
  EXPECT_EQ(sim.handleInitDatagram("(init ThisTeamNameIsTooLong (version 19))").error,
            "(error illegal_teamname_or_too_long_teamname)");
  EXPECT_EQ(sim.handleInitDatagram("(init bad!name (version 19))").error, "(error illegal_teamname_or_too_long_teamname)");
  EXPECT_EQ(sim.handleInitDatagram("(init Alpha (version abc))").error, "(error illegal_command_form)");
  EXPECT_EQ(sim.handleInitDatagram("(init Alpha (vers 19))").error, "(error illegal_command_form)");
  EXPECT_EQ(sim.handleInitDatagram("(hello)").error, "(error unknown_command)");
  EXPECT_EQ(sim.handleInitDatagram("(reconnect Alpha 12)").error, "(error no_such_team_or_player)");
  EXPECT_EQ(sim.handleInitDatagram("(reconnect Zeta 1)").error, "(error no_such_team_or_player)");
  // The number is read as sscanf's %d reads it. Found by server_command_fuzz (UBSan: a huge number
  // was read as a double and cast to int): huge numbers are nobody, a non-number is a form error.
  EXPECT_EQ(sim.handleInitDatagram("(reconnect Alpha 4444444444444444444444444444444444444444)").error,
            "(error no_such_team_or_player)");
  EXPECT_EQ(sim.handleInitDatagram("(reconnect Alpha -1e300)").error, "(error no_such_team_or_player)");
  EXPECT_EQ(sim.handleInitDatagram("(reconnect Alpha inf)").error, "(error illegal_command_form)");
  EXPECT_EQ(sim.handleInitDatagram("(reconnect Alpha nan)").error, "(error illegal_command_form)");
  // A failed init still claims the team name, so a third name is refused.
  EXPECT_EQ(sim.handleInitDatagram("(init Beta (version 0))").error,
            "(error no_more_player_or_goalie_or_illegal_client_version)");
  EXPECT_EQ(sim.handleInitDatagram("(init Gamma (version 19))").error, "(error no_more_team)");
  EXPECT_EQ(sim.state().game.team_names[1], "Beta");
}

TEST(Connection, ElevenPlayersPerTeamAtMost) {
  Simulation sim = makeSim();
  for (int i = 0; i < kTeamSize; ++i) ASSERT_TRUE(sim.connect("Alpha", false, 19).ok());
  EXPECT_EQ(sim.connect("Alpha", false, 19).error, "(error no_more_player_or_goalie_or_illegal_client_version)");
}

TEST(Connection, FixedTeamNameConflict) {
  ServerParam sp;
  sp.fixed_teamname_l = "Fixed";
  Simulation sim(sp, PlayerParam{}, 1);
  EXPECT_EQ(sim.connect("Fixed", false, 19).error, "(error conflict_with_fixed_teamname)");
}

TEST(Connection, ReconnectRulesAndBye) {
  Simulation sim = makeSim();
  ASSERT_TRUE(sim.connect("Alpha", false, 19).ok());
  sim.disconnect({Side::Left, 1});
  EXPECT_FALSE(sim.state().player({Side::Left, 1}).enabled);
  // The team is gone with its only player, so the slot cannot be found.
  EXPECT_EQ(sim.reconnect("Alpha", 1).error, "(error no_such_team_or_player)");
  ASSERT_TRUE(sim.connect("Alpha", false, 19).ok());  // unum 2: numbers are never reused
  EXPECT_EQ(sim.state().player({Side::Left, 2}).enabled, true);
  ConnectResult r = sim.handleInitDatagram("(reconnect Alpha 1)");
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(sim.state().player({Side::Left, 1}).enabled);
  sim.mutableState().game.play_mode = PlayMode::PlayOn;
  EXPECT_EQ(sim.handleInitDatagram("(reconnect Alpha 1)").error, "(error cannot_reconnect_while_playon)");
}

}  // namespace
}  // namespace pg::server::test
