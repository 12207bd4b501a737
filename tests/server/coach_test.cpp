// The trainer and the online coaches over UDP, as rcssserver 19 treats them: the trainer hears the
// referee only with (ear on); online coaches connect on olcoach_port and see the whole field.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>

#include "server/net/udp_client.h"
#include "test_server.h"
#include "udp_receive.h"

namespace pg::server {
namespace {

using namespace std::chrono_literals;
using testing::TestServer;
using testing::receiveAll;
using testing::receiveUntil;

bool contains(const std::vector<std::string>& v, const std::string& text) {
  return std::find(v.begin(), v.end(), text) != v.end();
}

bool anyStartsWith(const std::vector<std::string>& v, const std::string& prefix) {
  return std::any_of(v.begin(), v.end(), [&](const std::string& m) { return m.rfind(prefix, 0) == 0; });
}

// One synch-mode cycle for a single player: wait for its (think) and answer (done).
std::vector<std::string> playerCycle(UdpClient& player, const std::string& commands = "") {
  auto got = receiveUntil(player, "(think)");
  player.send(commands + "(done)");
  return got;
}

// A player of team Alpha, then a trainer; the trainer's welcome (init ok and parameters) is read.
void connectPlayerAndTrainer(TestServer& server, UdpClient& player, UdpClient& trainer) {
  player.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(player, "(ok synch_see)");
  trainer.sendTo("(init (version 19))", server.trainerPort());
  receiveAll(trainer);
}

TEST(Trainer, HearsTheRefereeOnlyWithItsEarOn) {
  TestServer server({"server::synch_mode=true", "server::coach_w_referee=true"});
  UdpClient player, trainer;
  connectPlayerAndTrainer(server, player, trainer);
  trainer.send("(start)");
  for (int k = 0; k < 3; ++k) playerCycle(player);
  const auto ear_off = receiveAll(trainer);
  EXPECT_TRUE(contains(ear_off, "(ok start)"));
  EXPECT_FALSE(anyStartsWith(ear_off, "(hear ")) << "the real trainer's ear is off by default";

  trainer.send("(ear on)");
  for (int k = 0; k < 2; ++k) playerCycle(player);
  trainer.send("(change_mode play_on)");
  for (int k = 0; k < 3; ++k) playerCycle(player);
  const auto ear_on = receiveAll(trainer);
  EXPECT_TRUE(contains(ear_on, "(ok ear on)"));
  // The trainer's form is (hear referee TIME MSG) (rcssserver's SerializerCoachStdv1), unlike a player's.
  EXPECT_TRUE(std::any_of(ear_on.begin(), ear_on.end(), [](const std::string& m) {
    return m.rfind("(hear referee ", 0) == 0 && m.ends_with(" play_on)");
  }));
  trainer.send("(ear off)");
  for (int k = 0; k < 2; ++k) playerCycle(player);
  trainer.send("(change_mode free_kick_l)");
  for (int k = 0; k < 3; ++k) playerCycle(player);
  EXPECT_FALSE(anyStartsWith(receiveAll(trainer), "(hear "));
}

// rcssserver parses a trainer's datagram as soon as it reads it, also inside a synch think phase: a
// trainer that waits for its answer before the players finish must get it at once, not after the
// think phase (or the 1250 ms cap). Its (move) acts before the players' commands of that phase.
TEST(Trainer, IsAnsweredOnArrivalDuringASynchThinkPhase) {
  TestServer server({"server::synch_mode=true", "server::coach_w_referee=true"});
  UdpClient player, trainer;
  connectPlayerAndTrainer(server, player, trainer);
  for (int k = 0; k < 2; ++k) playerCycle(player);
  // The player now thinks (it has its (think) and has not sent (done)).
  receiveUntil(player, "(think)");
  const auto asked = std::chrono::steady_clock::now();
  trainer.send("(move (ball) 12.5 -7)");
  const auto moved = trainer.receive(1000ms);
  trainer.send("(look)");
  const auto look = trainer.receive(1000ms);
  const auto waited = std::chrono::steady_clock::now() - asked;
  ASSERT_TRUE(moved.has_value()) << "no reply to (move) while a player thinks";
  EXPECT_EQ(*moved, "(ok move)");
  ASSERT_TRUE(look.has_value()) << "no reply to (look) while a player thinks";
  EXPECT_TRUE(look->rfind("(ok look 0 ", 0) == 0) << *look;
  EXPECT_NE(look->find("((b) 12.5 -7 0 0)"), std::string::npos) << *look;
  EXPECT_LT(waited, 500ms) << "the replies waited for the think phase";
  // Nothing was stepped meanwhile: the server still waits for the player's (done).
  EXPECT_FALSE(player.receive(50ms).has_value());
  player.send("(done)");
  const auto next = receiveUntil(player, "(think)");
  EXPECT_TRUE(anyStartsWith(next, "(sense_body 0 "));
}

// Seen against rcssserver 19 (scripts/server_probe.py): a change_mode is announced while the command
// runs, so the trainer's (hear referee ...) comes before its (ok change_mode).
TEST(Trainer, HearsTheModeChangeBeforeTheAnswer) {
  TestServer server({"server::synch_mode=true", "server::coach_w_referee=true"});
  UdpClient player, trainer;
  connectPlayerAndTrainer(server, player, trainer);
  trainer.send("(ear on)");
  EXPECT_EQ(trainer.receive(1000ms).value_or("<nothing>"), "(ok ear on)");
  playerCycle(player);
  receiveUntil(player, "(think)");
  trainer.send("(change_mode play_on)");
  const auto first = trainer.receive(1000ms);
  const auto second = trainer.receive(1000ms);
  ASSERT_TRUE(first && second);
  EXPECT_TRUE(first->rfind("(hear referee ", 0) == 0 && first->ends_with(" play_on)")) << *first;
  EXPECT_EQ(*second, "(ok change_mode)");
  player.send("(done)");
}

// rcssserver sends every player's say at once to the trainer (ear on) and to the online coaches,
// whatever the distance: (hear TIME (p "TEAM" UNUM[ goalie]) "MSG") with the time it was said.
// (Quoted says: an unquoted say runs to the last parenthesis of its datagram, as rcssserver lexes it.)
TEST(Trainer, AndTheOnlineCoachesHearThePlayersSay) {
  TestServer server({"server::synch_mode=true", "server::coach_w_referee=true"});
  UdpClient keeper, player, trainer, coach;
  keeper.sendTo("(init Alpha (version 19) (goalie))", server.port());
  receiveUntil(keeper, "(ok synch_see)");
  player.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(player, "(ok synch_see)");
  trainer.sendTo("(init (version 19))", server.trainerPort());
  receiveAll(trainer);
  coach.sendTo("(init Alpha (version 19))", server.onlineCoachPort());
  receiveAll(coach);
  const auto cycle = [&](const std::string& keeper_cmd, const std::string& player_cmd) {
    receiveUntil(keeper, "(think)");
    keeper.send(keeper_cmd + "(done)");
    return playerCycle(player, player_cmd);
  };
  cycle("", "(say \"hello\")");
  cycle("", "");
  EXPECT_FALSE(anyStartsWith(receiveAll(trainer), "(hear ")) << "the trainer's ear is off";
  const auto to_coach = receiveAll(coach);
  EXPECT_TRUE(contains(to_coach, "(hear 0 (p \"Alpha\" 2) \"hello\")")) << "online coaches always hear";

  trainer.send("(ear on)");
  receiveAll(trainer);
  cycle("(say \"keep\")", "(say \"go\")");
  cycle("", "");
  const auto heard = receiveAll(trainer);
  EXPECT_TRUE(contains(heard, "(hear 0 (p \"Alpha\" 1 goalie) \"keep\")"));
  EXPECT_TRUE(contains(heard, "(hear 0 (p \"Alpha\" 2) \"go\")"));
}

// rcssserver's Stadium::parseOnlineCoachInit / initOnlineCoach replies.
TEST(OnlineCoach, InitRepliesAsTheRealServer) {
  TestServer server({"server::synch_mode=true"});
  UdpClient player;
  player.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(player, "(ok synch_see)");
  const auto first = [&](const std::string& init) {
    UdpClient c;
    c.sendTo(init, server.onlineCoachPort());
    const auto r = c.receive(2000ms);
    return r ? *r : std::string("<nothing>");
  };
  EXPECT_EQ(first("(init Beta (version 19))"), "(error no_such_team)");
  EXPECT_EQ(first("(hello)"), "(error illegal_command_form)");
  EXPECT_EQ(first("(init Alpha (version 4))"), "(error illegal_client_version)");
  EXPECT_EQ(first("(init Alpha (version 19)x)"), "(error illegal_client_version)");
  EXPECT_EQ(first("(init Alpha bad!name (version 19))"), "(error illegal_coachname_or_too_long_coachname)");

  UdpClient coach;
  coach.sendTo("(init Alpha Coach (version 19))", server.onlineCoachPort());
  const auto welcome = receiveAll(coach);
  ASSERT_EQ(welcome.size(), 1u + 1 + 1 + 18);
  EXPECT_EQ(welcome[0], "(init l ok)");
  EXPECT_EQ(welcome[1].rfind("(server_param ", 0), 0u);
  EXPECT_NE(welcome[1].find("(penalty_shoot_outs "), std::string::npos);
  EXPECT_EQ(welcome[2].rfind("(player_param ", 0), 0u);
  EXPECT_EQ(welcome[3].rfind("(player_type (id 0)", 0), 0u);
  EXPECT_NE(coach.lastSourcePort(), server.onlineCoachPort()) << "the coach gets its own socket";
  EXPECT_EQ(first("(init Alpha (version 19))"), "(error already_have_coach)");
}

// The next datagram that is not a see_global or hear.
std::string nextReply(UdpClient& c) {
  while (auto m = c.receive(2000ms))
    if (m->rfind("(see_global ", 0) != 0 && m->rfind("(hear ", 0) != 0) return *m;
  return "<nothing>";
}

TEST(OnlineCoach, SeesTheFieldEachCycleWithItsEyeOnAndChangesPlayerTypes) {
  TestServer server({"server::synch_mode=true"});
  UdpClient player;
  player.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(player, "(ok synch_see)");
  UdpClient coach;
  coach.sendTo("(init Alpha (version 19))", server.onlineCoachPort());
  receiveAll(coach);
  for (int k = 0; k < 2; ++k) playerCycle(player);
  EXPECT_FALSE(anyStartsWith(receiveAll(coach, 100ms), "(see_global ")) << "eye off by default";

  coach.send("(change_player_type 1 3)");
  // rcssserver tells the coaches of a substitution before it answers the one that asked.
  EXPECT_EQ(nextReply(coach), "(change_player_type 1 3)");
  EXPECT_EQ(nextReply(coach), "(ok change_player_type 1 3)");
  auto to_player = playerCycle(player);  // the sensors queued before the change, then the change
  for (const auto& m : playerCycle(player)) to_player.push_back(m);
  EXPECT_TRUE(contains(to_player, "(change_player_type 1 3)"));
  coach.send("(change_player_type 1 99)");
  EXPECT_EQ(nextReply(coach), "(error out_of_range_player_type)");
  coach.send("(change_player_type 7 2)");
  EXPECT_EQ(nextReply(coach), "(warning no_such_player)");
  coach.send("(change_player_type one)");
  EXPECT_EQ(nextReply(coach), "(error illegal_command_form)");
  // A coach-language message goes out with the next step; a player that has not declared the
  // versions it understands hears it as unsupported.
  coach.send("(say (freeform \"pass more\"))");
  EXPECT_EQ(nextReply(coach), "(ok say)");
  auto heard = playerCycle(player);
  for (const auto& m : playerCycle(player)) heard.push_back(m);
  EXPECT_TRUE(contains(heard, "(hear 0 online_coach_left (unsupported_clang))")) << ::testing::PrintToString(heard);
  // The player declares the versions (executed with the next step); its coach is told them.
  playerCycle(player, "(clang (ver 7 8))");
  EXPECT_TRUE(contains(playerCycle(player), "(ok clang (ver 7 8))"));
  EXPECT_EQ(nextReply(coach), "(clang (ver (p \"Alpha\" 1) 7 8))");
  coach.send("(say (freeform \"pass less\"))");
  EXPECT_EQ(nextReply(coach), "(ok say)");
  heard = playerCycle(player);
  for (const auto& m : playerCycle(player)) heard.push_back(m);
  EXPECT_TRUE(contains(heard, "(hear 0 online_coach_left (freeform \"pass less\"))")) << ::testing::PrintToString(heard);
  coach.send("(fly)");
  EXPECT_EQ(nextReply(coach), "(error unknown_command)");

  coach.send("(eye on)");
  EXPECT_EQ(nextReply(coach), "(ok eye on)");
  // With its eye on the coach is sent (think) and waited for, as rcssserver does in synch mode.
  std::vector<std::string> seen;
  int thinks = 0;
  for (int k = 0; k < 4; ++k) {
    playerCycle(player);
    for (auto m = coach.receive(1000ms); m; m = coach.receive(1000ms)) {
      seen.push_back(*m);
      if (*m == "(think)") {
        ++thinks;
        coach.send("(done)");
        break;
      }
    }
  }
  EXPECT_GE(thinks, 3);
  const auto sees = std::count_if(seen.begin(), seen.end(), [](const std::string& m) { return m.rfind("(see_global ", 0) == 0; });
  EXPECT_GE(sees, 3);
  EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [](const std::string& m) {
    // rcssserver's form: goals right first, the short name without the type, integer body and neck.
    static const std::regex alpha_1(R"(\(\(p "Alpha" 1\)( -?[0-9.e+-]+){4} -?[0-9]+ -?[0-9]+\))");
    return m.rfind("(see_global ", 0) == 0 && m.find(" ((g r) 52.5 0) ((g l) -52.5 0) ((b) ") != std::string::npos &&
           std::regex_search(m, alpha_1);
  }));
  coach.send("(eye off)");
  std::string reply = nextReply(coach);
  while (reply == "(think)") {
    coach.send("(done)");
    reply = nextReply(coach);
  }
  EXPECT_EQ(reply, "(ok eye off)");
}

}  // namespace
}  // namespace pg::server
