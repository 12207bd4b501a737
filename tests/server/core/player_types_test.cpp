// Heterogeneous types: with player::random_seed=42 our generator must announce exactly the types the
// real server sent in session-v19.log (same engine, same draw order, same acceptance rule).
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "common/params/param_io.h"
#include "server/core/player_types.h"
#include "test_support.h"

namespace pg::server::test {
namespace {

std::vector<std::string> recordedPlayerTypes() {
  std::ifstream in(dataPath("session-v19.log"));
  std::vector<std::string> types;
  std::string line;
  const std::string prefix = "recv 50263 (player_type ";
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) types.push_back(line.substr(std::string("recv 50263 ").size()));
  return types;
}

TEST(PlayerTypes, Seed42ReproducesTheRealServerTypesExactly) {
  const auto recorded = recordedPlayerTypes();
  ASSERT_EQ(recorded.size(), 18u);
  Simulation sim(ServerParam{}, fixturePlayerParams(false), 5);
  ASSERT_EQ(sim.playerTypes().size(), 18u);
  for (std::size_t i = 0; i < recorded.size(); ++i)
    EXPECT_EQ(serializePlayerType(sim.playerTypes()[i], 19), recorded[i]) << "type " << i;
}

TEST(PlayerTypes, TypeZeroIsTheServerParamValues) {
  ServerParam sp;
  sp.player_decay = 0.5;
  const auto types = generatePlayerTypes(sp, PlayerParam{}, 1);
  EXPECT_EQ(types[0].player_decay, 0.5);
  EXPECT_EQ(types[0].id, 0);
}

TEST(PlayerTypes, EveryDrawnTypeSatisfiesTheAcceptanceRule) {
  const ServerParam sp;
  const auto types = generatePlayerTypes(sp, PlayerParam{}, 12345);
  for (const PlayerType& t : types) {
    const double real_max = sp.maxpower * t.dash_power_rate * t.effort_max / (1.0 - t.player_decay);
    EXPECT_GE(real_max, sp.player_speed_max_min - 1e-9) << t.id;
    EXPECT_LE(real_max, t.player_speed_max + 1e-9) << t.id;
    EXPECT_NEAR(t.inertia_moment, 5.0 + 25.0 * (t.player_decay - 0.4), 1e-9);
    EXPECT_NEAR(t.kick_rand, 0.1 + (t.kickable_margin - 0.7), 1e-9);
  }
}

TEST(PlayerTypes, RandomSeedMinusOneIsResolvedFromTheSimulationSeed) {
  Simulation a(ServerParam{}, PlayerParam{}, 99), b(ServerParam{}, PlayerParam{}, 99), c(ServerParam{}, PlayerParam{}, 100);
  EXPECT_GE(a.playerParam().random_seed, 0);
  EXPECT_EQ(a.playerParam().random_seed, b.playerParam().random_seed);
  EXPECT_NE(a.playerParam().random_seed, c.playerParam().random_seed);
  EXPECT_EQ(serializePlayerType(a.playerTypes()[5], 19), serializePlayerType(b.playerTypes()[5], 19));
}

TEST(PlayerTypes, FirstKickOffAssignsGoalieFirstThenByUniformNumber) {
  Simulation sim(ServerParam{}, fixturePlayerParams(false), 3, false);
  sim.connect("Alpha", false, 19);  // unum 1
  sim.connect("Alpha", true, 19);   // unum 2, goalie
  sim.connect("Alpha", false, 19);  // unum 3
  sim.connect("Beta", false, 19);
  sim.takeEvents();
  sim.startKickOff();
  EXPECT_EQ(sim.state().player({Side::Left, 2}).type, 0);
  EXPECT_EQ(sim.state().player({Side::Left, 1}).type, 1);
  EXPECT_EQ(sim.state().player({Side::Left, 3}).type, 2);
  EXPECT_EQ(sim.state().player({Side::Right, 1}).type, 0);
  const SimEvents ev = sim.takeEvents();
  ASSERT_EQ(ev.type_changes.size(), 2u);
  EXPECT_EQ(ev.type_changes[0].player, (PlayerId{Side::Left, 1}));
  EXPECT_EQ(ev.type_changes[0].type, 1);
  // A substituted player starts with that type's effort.
  EXPECT_DOUBLE_EQ(sim.state().player({Side::Left, 1}).effort, sim.playerTypes()[1].effort_max);
}

TEST(PlayerTypes, AllowMultDefaultTypeKeepsEveryoneAtTypeZero) {
  Simulation sim(ServerParam{}, fixturePlayerParams(true), 3, false);
  sim.connect("Alpha", false, 19);
  sim.connect("Alpha", false, 19);
  sim.startKickOff();
  EXPECT_EQ(sim.state().player({Side::Left, 2}).type, 0);
  EXPECT_TRUE(sim.takeEvents().type_changes.empty());
}

}  // namespace
}  // namespace pg::server::test

namespace pg::server::test {
namespace {

TEST(OnlineCoachSubstitution, LimitsOfTheRealServer) {
  Simulation sim(ServerParam{}, fixturePlayerParams(false), 3, false);
  for (int i = 0; i < 5; ++i) sim.connect("Alpha", i == 0, 19);
  sim.connect("Beta", false, 19);
  // Before the first kick-off substitutions are free.
  EXPECT_EQ(sim.onlineCoachChangePlayerType(Side::Left, 2, 7), "(ok change_player_type 2 7)");
  EXPECT_EQ(sim.onlineCoachChangePlayerType(Side::Left, 3, 7), "(warning max_of_that_type_on_field)");
  EXPECT_EQ(sim.onlineCoachChangePlayerType(Side::Left, 3, 18), "(error out_of_range_player_type)");
  EXPECT_EQ(sim.onlineCoachChangePlayerType(Side::Left, 9, 4), "(warning no_such_player)");
  sim.startKickOff();
  EXPECT_EQ(sim.state().player({Side::Left, 2}).type, 7);  // a coach's choice survives the assignment
  sim.mutableState().game.play_mode = PlayMode::PlayOn;
  sim.step();
  EXPECT_EQ(sim.onlineCoachChangePlayerType(Side::Left, 3, 12), "(warning cannot_sub_while_playon)");
  sim.mutableState().game.play_mode = PlayMode::KickInLeft;
  EXPECT_EQ(sim.onlineCoachChangePlayerType(Side::Left, 3, 12), "(ok change_player_type 3 12)");
  EXPECT_EQ(sim.onlineCoachChangePlayerType(Side::Left, 4, 12), "(warning no_left_of_that_type)");
  EXPECT_EQ(sim.onlineCoachChangePlayerType(Side::Left, 4, 13), "(ok change_player_type 4 13)");
  EXPECT_EQ(sim.onlineCoachChangePlayerType(Side::Left, 5, 14), "(ok change_player_type 5 14)");
  EXPECT_EQ(sim.onlineCoachChangePlayerType(Side::Left, 1, 15), "(warning no_subs_left)");  // subs_max = 3
}

}  // namespace
}  // namespace pg::server::test
