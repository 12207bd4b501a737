// Online coaches over UDP, the rules rcssserver 19 applies to them beyond the dialects: the freeform
// windows in play_on and the freeform count (coach.cpp's canSendFreeform and its counters), and
// fixed team names (server::fixed_teamname_l/_r: what an online coach is told of the other team).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>

#include "server/net/udp_client.h"
#include "test_server.h"
#include "udp_receive.h"

namespace pg::server {
namespace {

using namespace std::chrono_literals;
using testing::TestServer;
using testing::receiveAll;
using testing::receiveUntil;

// The time of the sense_body among `msgs` (-1 without one).
int senseBodyTime(const std::vector<std::string>& msgs) {
  for (const auto& m : msgs)
    if (m.rfind("(sense_body ", 0) == 0) return std::atoi(m.c_str() + 12);
  return -1;
}

// One synch-mode cycle of a player: its messages up to (think); the caller answers (done).
std::vector<std::string> untilThink(UdpClient& player) { return receiveUntil(player, "(think)"); }

// The next datagram that answers a command: not a see_global, see, hear or clang declaration.
std::string nextReply(UdpClient& c) {
  const auto news = [](const std::string& m) {
    for (const char* head : {"(see_global ", "(see ", "(hear ", "(clang "})
      if (m.rfind(head, 0) == 0) return true;
    return false;
  };
  while (auto m = c.receive(2000ms))
    if (!news(*m)) return *m;
  return "<nothing>";
}

std::string say(UdpClient& coach, const std::string& text) {
  coach.send("(say (freeform \"" + text + "\"))");
  return nextReply(coach);
}

struct Game {
  TestServer server;
  UdpClient player, trainer, coach;
  explicit Game(std::vector<std::string> args, int coach_version = 19) : server(withSynch(std::move(args))) {
    player.sendTo("(init Alpha (version 19))", server.port());
    receiveUntil(player, "(ok synch_see)");
    trainer.sendTo("(init (version 19))", server.trainerPort());
    receiveAll(trainer);
    coach.sendTo("(init Alpha (version " + std::to_string(coach_version) + "))", server.onlineCoachPort());
    receiveAll(coach);
  }
  static std::vector<std::string> withSynch(std::vector<std::string> args) {
    args.push_back("server::synch_mode=true");
    args.push_back("server::coach_w_referee=true");
    return args;
  }
  std::string trainerCommand(const std::string& command) {
    trainer.send(command);
    return receiveUntil(trainer, "(ok").back();
  }
};

// With freeform_wait_period 4 and freeform_send_period 2, a coach may speak in play_on cycles 5, 8,
// 9, 12, 13, ... counted from the cycle play_on began; outside them it is told it cannot, and in them
// once its count is used up that it said too many. Outside play_on it may always speak.
TEST(CoachRules, FreeformInPlayOnOnlyInItsWindowsAndWithinItsCount) {
  Game g({"server::freeform_wait_period=4", "server::freeform_send_period=2", "server::say_coach_cnt_max=3",
          "server::clang_mess_delay=1"});
  untilThink(g.player);  // the first think phase may come before any sensors
  g.player.send("(clang (ver 7 8))(done)");
  const int t0 = senseBodyTime(untilThink(g.player));
  ASSERT_GE(t0, 0);
  EXPECT_EQ(say(g.coach, "before"), "(ok say)");  // not play_on: always, and it counts
  ASSERT_EQ(g.trainerCommand("(change_mode play_on)"), "(ok change_mode)");
  g.player.send("(done)");
  std::map<int, std::string> replies;  // cycles since play_on began -> the answer to a say then
  std::vector<std::string> heard;
  for (int since = 1; since <= 13; ++since) {
    const auto msgs = untilThink(g.player);
    for (const auto& m : msgs)
      if (m.find("online_coach_left") != std::string::npos) heard.push_back(m);
    ASSERT_EQ(senseBodyTime(msgs), t0 + since);
    replies[since] = say(g.coach, "w" + std::to_string(since));
    g.player.send("(done)");
  }
  for (int k = 0; k < 3; ++k) {
    for (const auto& m : untilThink(g.player))
      if (m.find("online_coach_left") != std::string::npos) heard.push_back(m);
    g.player.send("(done)");
  }
  for (const auto& [since, reply] : replies) {
    std::string expected = "(error cannot_say_freeform_while_playon)";
    if (since == 5 || since == 8) expected = "(ok say)";
    else if (since == 9 || since == 12 || since == 13) expected = "(error said_too_many_freeform_messages)";
    EXPECT_EQ(reply, expected) << "cycle " << since << " of play_on";
  }
  // Accepted in play_on, they are heard clang_mess_delay cycles later, in order.
  ASSERT_EQ(heard.size(), 3u) << ::testing::PrintToString(heard);
  EXPECT_NE(heard[0].find("(freeform \"before\")"), std::string::npos) << heard[0];
  EXPECT_EQ(heard[1], "(hear " + std::to_string(t0 + 6) + " online_coach_left (freeform \"w5\"))");
  EXPECT_EQ(heard[2], "(hear " + std::to_string(t0 + 9) + " online_coach_left (freeform \"w8\"))");
}

// A coach before v7 says a bare text, which rcssserver refuses in play_on whatever the windows.
TEST(CoachRules, ABareSayIsRefusedInPlayOnEvenInAFreeformWindow) {
  Game g({"server::freeform_wait_period=4", "server::freeform_send_period=2"}, 6);
  untilThink(g.player);
  ASSERT_EQ(g.trainerCommand("(change_mode play_on)"), "(ok change_mode)");
  g.player.send("(done)");
  for (int since = 1; since <= 5; ++since) {
    untilThink(g.player);
    if (since == 5) {
      g.coach.send("(say hello)");
      EXPECT_EQ(nextReply(g.coach), "(warning cannot_say_while_playon)");
    }
    g.player.send("(done)");
  }
}

// The count belongs to the team: a coach that leaves and comes back goes on with it.
TEST(CoachRules, TheFreeformCountOutlivesTheCoachsConnection) {
  Game g({"server::say_coach_cnt_max=1"});
  EXPECT_EQ(say(g.coach, "one"), "(ok say)");
  EXPECT_EQ(say(g.coach, "two"), "(error said_too_many_freeform_messages)");
  g.coach.send("(bye)");
  UdpClient again;
  again.sendTo("(init Alpha (version 19))", g.server.onlineCoachPort());
  ASSERT_EQ(receiveAll(again).front(), "(init l ok)");
  EXPECT_EQ(say(again, "three"), "(error said_too_many_freeform_messages)");
}

// After each normal game time (here one half of 10 cycles) the team may say say_coach_cnt_max more.
TEST(CoachRules, EachNormalGameTimeGivesTheCoachMoreFreeforms) {
  Game g({"server::say_coach_cnt_max=1", "server::nr_normal_halfs=1", "server::half_time=1",
          "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false"});
  untilThink(g.player);
  EXPECT_EQ(say(g.coach, "one"), "(ok say)");
  EXPECT_EQ(say(g.coach, "two"), "(error said_too_many_freeform_messages)");
  ASSERT_EQ(g.trainerCommand("(change_mode play_on)"), "(ok change_mode)");
  g.player.send("(done)");
  int time = 0;
  for (int k = 0; k < 30 && time < 10; ++k) {
    time = senseBodyTime(untilThink(g.player));
    if (time < 10) g.player.send("(done)");
  }
  ASSERT_GE(time, 10);  // time_over now, so the window does not matter
  EXPECT_EQ(say(g.coach, "three"), "(ok say)");
  EXPECT_EQ(say(g.coach, "four"), "(error said_too_many_freeform_messages)");
  g.player.send("(done)");
}

// With fixed team names an online coach is shown the other team under its fixed name, in its
// see_global, look, team_names and what it hears; its own team, the trainer and the players' own
// team keep the real names.
TEST(CoachRules, FixedTeamNamesHideTheOtherTeamFromEachCoach) {
  TestServer server({"server::synch_mode=true", "server::coach_w_referee=true", "server::fixed_teamname_l=Anon_L",
                     "server::fixed_teamname_r=Anon_R"});
  UdpClient alpha, beta, trainer, alpha_coach, beta_coach;
  alpha.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(alpha, "(ok synch_see)");
  beta.sendTo("(init Beta (version 19))", server.port());
  receiveUntil(beta, "(ok synch_see)");
  trainer.sendTo("(init (version 19))", server.trainerPort());
  receiveAll(trainer);
  alpha_coach.sendTo("(init Alpha (version 19))", server.onlineCoachPort());
  receiveAll(alpha_coach);
  beta_coach.sendTo("(init Beta (version 5))", server.onlineCoachPort());
  receiveAll(beta_coach);

  alpha_coach.send("(team_names)");
  EXPECT_EQ(nextReply(alpha_coach), "(ok team_names (team l Alpha) (team r Anon_R))\n");
  beta_coach.send("(team_names)");
  EXPECT_EQ(nextReply(beta_coach), "(ok team_names (team l Anon_L) (team r Beta))\n");
  trainer.send("(team_names)");
  EXPECT_EQ(receiveUntil(trainer, "(ok team_names").back(), "(ok team_names (team l Alpha) (team r Beta))\n");

  alpha_coach.send("(look)");
  const std::string look = nextReply(alpha_coach);
  EXPECT_NE(look.find("((p \"Alpha\" 1) "), std::string::npos) << look;
  EXPECT_NE(look.find("((p \"Anon_R\" 1) "), std::string::npos) << look;
  beta_coach.send("(look)");
  const std::string look_v5 = nextReply(beta_coach);
  EXPECT_NE(look_v5.find("((player Anon_L 1) "), std::string::npos) << look_v5;
  EXPECT_NE(look_v5.find("((player Beta 1) "), std::string::npos) << look_v5;

  // A say of Beta's player, heard by both coaches at once.
  receiveUntil(alpha, "(think)");
  receiveUntil(beta, "(think)");
  alpha.send("(done)");
  beta.send("(say hi)");
  beta.send("(done)");
  const auto heardBy = [](UdpClient& c) {
    for (auto m = c.receive(2000ms); m; m = c.receive(2000ms))
      if (m->rfind("(hear ", 0) == 0 && m->find("hi") != std::string::npos) return *m;
    return std::string("<nothing>");
  };
  const std::string alpha_heard = heardBy(alpha_coach), beta_heard = heardBy(beta_coach);
  EXPECT_NE(alpha_heard.find(" (p \"Anon_R\" 1) \"hi\")"), std::string::npos) << alpha_heard;
  EXPECT_NE(beta_heard.find(" (player Beta 1) hi)"), std::string::npos) << beta_heard;

  // The eye: each coach's see_global has its own names.
  alpha_coach.send("(eye on)");
  EXPECT_EQ(nextReply(alpha_coach), "(ok eye on)");
  beta_coach.send("(eye on)");
  EXPECT_EQ(nextReply(beta_coach), "(ok eye on)");
  trainer.send("(eye on)");
  receiveUntil(trainer, "(ok eye on)");
  receiveUntil(alpha, "(think)");
  receiveUntil(beta, "(think)");
  alpha.send("(done)");
  beta.send("(done)");
  const auto firstSee = [](UdpClient& c, const std::string& head) {
    for (auto m = c.receive(2000ms); m; m = c.receive(2000ms))
      if (m->rfind(head, 0) == 0) return *m;
    return std::string("<nothing>");
  };
  const std::string alpha_sees = firstSee(alpha_coach, "(see_global ");
  EXPECT_NE(alpha_sees.find("((p \"Anon_R\" 1) "), std::string::npos) << alpha_sees;
  EXPECT_NE(alpha_sees.find("((p \"Alpha\" 1) "), std::string::npos) << alpha_sees;
  const std::string beta_sees = firstSee(beta_coach, "(see ");
  EXPECT_NE(beta_sees.find("((player Anon_L 1) "), std::string::npos) << beta_sees;
  const std::string trainer_sees = firstSee(trainer, "(see_global ");
  EXPECT_NE(trainer_sees.find("((p \"Alpha\" 1) "), std::string::npos) << trainer_sees;
  EXPECT_NE(trainer_sees.find("((p \"Beta\" 1) "), std::string::npos) << trainer_sees;
}

TEST(CoachRules, BadFixedTeamNamesStopTheServerWithAClearError) {
  const auto error = [](std::vector<std::string> args) { return parseServerOptions(args).error; };
  EXPECT_NE(error({"server::fixed_teamname_l=two words"}).find("at most 15 of the characters"), std::string::npos);
  EXPECT_NE(error({"server::fixed_teamname_r=Sixteen_letters_"}).find("fixed_teamname_r"), std::string::npos);
  EXPECT_NE(error({"server::fixed_teamname_l=Same", "server::fixed_teamname_r=Same"}).find("both 'Same'"),
            std::string::npos);
  EXPECT_TRUE(error({"server::fixed_teamname_l=Anon-1", "server::fixed_teamname_r=Anon+2"}).empty());
}

}  // namespace
}  // namespace pg::server
