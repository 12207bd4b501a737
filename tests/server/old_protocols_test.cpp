// Clients of protocol versions 7 to 17 over UDP (issue 22), as rcssserver 19 hosts them: the range
// accepted, each version's welcome, see messages on the visual ticks for a client without synch see,
// the same error replies as a v19 client gets, the online coach's dialect, and a coach that leaves
// at time_over while the players go on saying (rcssserver 19 crashes there).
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

bool startsWith(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

std::string init(const std::string& team, const std::string& version) {
  return "(init " + team + " (version " + version + "))";
}

TEST(OldProtocols, PlayersFrom7To19AreAcceptedOthersRefused) {
  TestServer server({"server::synch_mode=true"});
  for (const char* bad : {"6", "6.99", "20", "21"}) {
    UdpClient c;
    c.sendTo(init("Alpha", bad), server.port());
    const auto r = c.receive(2000ms);
    ASSERT_TRUE(r) << bad;
    EXPECT_EQ(*r, "(error no_more_player_or_goalie_or_illegal_client_version)") << bad;
  }
  int unum = 0;
  for (const char* good : {"7", "9.3", "13", "17.5", "19"}) {
    UdpClient c;
    c.sendTo(init("Alpha", good), server.port());
    const auto welcome = receiveAll(c);
    ASSERT_GE(welcome.size(), 3u + 18u) << good;
    EXPECT_EQ(welcome[0], "(init l " + std::to_string(++unum) + " before_kick_off)") << good;
    const bool synch_see = std::find(welcome.begin(), welcome.end(), "(ok synch_see)") != welcome.end();
    EXPECT_EQ(synch_see, std::string(good) == "19") << good;
  }
}

TEST(OldProtocols, EachVersionGetsItsParameterForm) {
  TestServer server({"server::synch_mode=true"});
  const auto welcome = [&](const std::string& version) {
    UdpClient c;
    c.sendTo(init("Alpha", version), server.port());
    return receiveAll(c);
  };
  const auto v7 = welcome("7");
  ASSERT_GE(v7.size(), 21u);
  EXPECT_TRUE(startsWith(v7[1], "(server_param 14.02 ")) << v7[1];
  EXPECT_TRUE(startsWith(v7[2], "(player_param 18 ")) << v7[2];
  EXPECT_TRUE(std::regex_match(v7[3], std::regex(R"(\(player_type 0( [-0-9.e]+){11}\))"))) << v7[3];
  const auto v9 = welcome("9.3");
  ASSERT_GE(v9.size(), 21u);
  EXPECT_TRUE(startsWith(v9[1], "(server_param (")) << v9[1];
  EXPECT_EQ(v9[1].find("(synch_see_offset "), std::string::npos);  // a v12 parameter
  EXPECT_TRUE(startsWith(v9[3], "(player_type (id 0)(player_speed_max ")) << v9[3];
  EXPECT_EQ(v9[3].find("kick_power_rate"), std::string::npos);  // a v14 parameter
  const auto v13 = welcome("13");
  ASSERT_GE(v13.size(), 21u);
  EXPECT_NE(v13[1].find("(synch_see_offset "), std::string::npos);
}

// What a player receives in one synch think phase, up to its (think); then it sends `commands` and
// (done), in two datagrams (an unquoted say runs to the datagram's last ')', in rcssserver's grammar).
std::vector<std::string> phase(UdpClient& c, const std::string& commands = "") {
  auto got = receiveUntil(c, "(think)");
  if (!commands.empty()) c.send(commands);
  c.send("(done)");
  return got;
}

// "P" for a see before the phase's sense_body, "S" after it, "-" for none (as scripts/server_probe.py).
std::string seePattern(const std::vector<std::string>& messages) {
  std::string out;
  bool body = false;
  for (const auto& m : messages) {
    if (startsWith(m, "(sense_body ")) body = true;
    if (startsWith(m, "(see ")) out += body ? "S" : "P";
  }
  return out.empty() ? "-" : out;
}

TEST(OldProtocols, WithoutSynchSeeSeesComeOnRcssserversVisualTicks) {
  TestServer server({"server::synch_mode=true"});
  UdpClient c;
  c.sendTo(init("Alpha", "9.3"), server.port());
  // The welcome and the first (partial) phase: the window starts with this first player, in place 0.
  std::vector<std::string> patterns;
  std::vector<std::string> first = receiveUntil(c, "(think)");
  c.send("(done)");
  patterns.push_back(seePattern(first));
  for (int k = 0; k < 8; ++k) patterns.push_back(seePattern(phase(c)));
  // Normal view: a see on every 4th of the 8 ticks of three phases (1+2, 1+1, 1+2 ticks).
  EXPECT_EQ(patterns, (std::vector<std::string>{"-", "P", "S", "-", "P", "S", "-", "P", "S"}));
  // Narrow: every 2nd tick, so two sees in a phase with three ticks.
  phase(c, "(change_view narrow high)");
  std::string narrow;
  for (int k = 0; k < 3; ++k) narrow += seePattern(phase(c)) + " ";
  EXPECT_NE(narrow.find("PS"), std::string::npos) << narrow;
  // A v13 client that asks for synch see gets it, and then one see right after each sense_body.
  UdpClient s;
  s.sendTo(init("Alpha", "13"), server.port());
  receiveAll(s, 100ms);
  s.send("(synch_see)");
  std::vector<std::string> got;
  for (int k = 0; k < 6; ++k) {
    phase(c);
    for (const auto& m : receiveUntil(s, "(think)")) got.push_back(m);
    s.send("(done)");
  }
  EXPECT_NE(std::find(got.begin(), got.end(), "(ok synch_see)"), got.end());
  EXPECT_GE(std::count_if(got.begin(), got.end(), [](const std::string& m) { return startsWith(m, "(see "); }), 2);
}

TEST(OldProtocols, Version9SensorsHaveTheirGrammar) {
  TestServer server({"server::synch_mode=true"});
  UdpClient c;
  c.sendTo(init("Alpha", "9.3"), server.port());
  receiveAll(c, 100ms);
  std::vector<std::string> got;
  for (int k = 0; k < 4; ++k)
    for (const auto& m : phase(c, k == 0 ? "(say hello)" : "")) got.push_back(m);
  const auto body = std::find_if(got.begin(), got.end(), [](const std::string& m) { return startsWith(m, "(sense_body "); });
  ASSERT_NE(body, got.end());
  EXPECT_TRUE(std::regex_match(*body, std::regex(R"(\(sense_body \d+ \(view_mode high normal\) \(stamina [0-9.e+]+ [0-9.]+\) )"
                                                 R"(\(speed [0-9.]+ -?\d+\) \(head_angle -?\d+\) \(kick 0\) \(dash 0\) \(turn 0\) )"
                                                 R"(\(say \d\) \(turn_neck 0\) \(catch 0\) \(move 0\) \(change_view 0\) )"
                                                 R"(\(arm \(movable 0\) \(expires 0\) \(target 0 0\) \(count 0\)\) )"
                                                 R"(\(focus \(target none\) \(count 0\)\) \(tackle \(expires 0\) \(count 0\)\)\))")))
      << *body;
  EXPECT_NE(std::find(got.begin(), got.end(), "(hear 0 self \"hello\")"), got.end()) << ::testing::PrintToString(got);
  const auto see = std::find_if(got.begin(), got.end(), [](const std::string& m) { return startsWith(m, "(see "); });
  ASSERT_NE(see, got.end());
  EXPECT_TRUE(std::regex_search(*see, std::regex(R"(\(\(f [a-z0-9 ]+\) [0-9.]+ -?\d+)"))) << *see;
}

// Malformed and truncated commands, and what rcssserver answers a v19 client; an old client gets the same.
TEST(OldProtocols, MalformedCommandsGetTheSameErrorsAsFromAVersion19Client) {
  const std::vector<std::string> bad = {"(dash)",          "(dash 100",        "(turn abc)", "(kick 10)",
                                        "(move 1 2 3 4)",  "(catch)",          "(say)",      "(change_view wide x)",
                                        "(tackle",         "dash 100)",        "((dash 10))", "(fly 3)",
                                        "(turn_neck 10 20)", "(pointto 10)",   "(attentionto our)", "(ear (on))",
                                        "(change_view",    "(synch_see 1)",   "(init Alpha (version 9))"};
  std::map<std::string, std::vector<std::string>> replies;
  for (const char* version : {"19", "9.3", "13"}) {
    TestServer server({"server::synch_mode=true"});
    UdpClient c;
    c.sendTo(init("Alpha", version), server.port());
    receiveAll(c, 100ms);
    std::vector<std::string>& mine = replies[version];
    for (const std::string& b : bad) {
      for (const auto& m : phase(c, b))
        if (startsWith(m, "(error") || startsWith(m, "(warning") || startsWith(m, "(ok")) mine.push_back(m);
    }
    for (const auto& m : receiveUntil(c, "(think)"))
      if (startsWith(m, "(error") || startsWith(m, "(warning") || startsWith(m, "(ok")) mine.push_back(m);
  }
  EXPECT_GE(replies["19"].size(), 15u);
  EXPECT_EQ(replies["9.3"], replies["19"]);
  EXPECT_EQ(replies["13"], replies["19"]);
}

TEST(OldProtocols, OnlyVersion8AndLaterAreWarnedOfAMissingTerminator) {
  for (const auto& [version, warned] : {std::pair<std::string, bool>{"7", false}, {"8", true}, {"9.3", true}}) {
    TestServer server({"server::synch_mode=true"});
    UdpClient c;
    c.sendTo(init("Alpha", version), server.port());
    receiveAll(c, 100ms);
    receiveUntil(c, "(think)");
    c.send("(turn 10)", false);  // no NUL
    c.send("(done)");
    const auto got = receiveUntil(c, "(think)");
    const bool warning = std::find(got.begin(), got.end(), "(warning message_not_null_terminated)") != got.end();
    EXPECT_EQ(warning, warned) << version;
  }
}

TEST(OldProtocols, Version9OnlineCoachGetsItsDialect) {
  TestServer server({"server::synch_mode=true"});
  UdpClient player;
  player.sendTo(init("Alpha", "9.3"), server.port());
  receiveAll(player, 100ms);
  UdpClient coach;
  coach.sendTo("(init Alpha (version 9.3))", server.onlineCoachPort());
  const auto welcome = receiveAll(coach);
  ASSERT_GE(welcome.size(), 21u);
  EXPECT_EQ(welcome[0], "(init l ok)");
  EXPECT_EQ(welcome[1].find("(synch_see_offset "), std::string::npos);
  coach.send("(eye on)");
  std::vector<std::string> seen;
  for (int k = 0; k < 3; ++k) {
    phase(player, k == 0 ? "(pointto 10 0)" : "");
    for (auto m = coach.receive(1000ms); m; m = coach.receive(1000ms)) {
      seen.push_back(*m);
      if (*m == "(think)") {
        coach.send("(done)");
        break;
      }
    }
  }
  EXPECT_NE(std::find(seen.begin(), seen.end(), "(ok eye on)"), seen.end());
  // Version 8-12 coaches see the pointing direction (and no kick flag).
  EXPECT_TRUE(std::any_of(seen.begin(), seen.end(), [](const std::string& m) {
    return startsWith(m, "(see_global ") &&
           std::regex_search(m, std::regex(R"(\(\(p "Alpha" 1\)( -?[0-9.e+-]+){4} -?\d+ -?\d+ -?\d+\))"));
  })) << ::testing::PrintToString(seen);
  coach.send("(change_player_type 1 3)");
  std::vector<std::string> replies;
  for (auto m = coach.receive(1000ms); m && replies.size() < 2; m = coach.receive(1000ms))
    if (!startsWith(*m, "(see_global ") && *m != "(think)") replies.push_back(*m);
  // rcssserver announces the substitution to the coaches (v7+) before it answers.
  EXPECT_EQ(replies, (std::vector<std::string>{"(change_player_type 1 3)", "(ok change_player_type 1 3)"}));
}

// rcssserver 19 takes an online coach of every version from 5 (also when the init names none, e.g.
// `(init TEAM NAME)`) to 19; versions 5 and 6 get no parameter messages, 5 is not even told its side. Below 5 the init is
// refused at once, from 20 on after the team checks.
TEST(OldProtocols, OnlineCoachesFrom5To19AreAcceptedOthersRefused) {
  TestServer server({"server::synch_mode=true"});
  UdpClient player;
  player.sendTo(init("Alpha", "19"), server.port());
  receiveAll(player, 100ms);
  const auto welcome = [&](const std::string& init_text) {
    UdpClient c;
    c.sendTo(init_text, server.onlineCoachPort());
    const auto got = receiveAll(c);
    if (!got.empty() && !startsWith(got[0], "(error")) c.send("(bye)");
    receiveAll(c, 50ms);
    return got;
  };
  using Messages = std::vector<std::string>;
  EXPECT_EQ(welcome("(init Alpha (version 4.9))"), Messages{"(error illegal_client_version)"});
  EXPECT_EQ(welcome("(init Beta (version 4))"), Messages{"(error illegal_client_version)"});
  EXPECT_EQ(welcome("(init Alpha (version 20))"), Messages{"(error illegal_client_version)"});
  EXPECT_EQ(welcome("(init Beta (version 20))"), Messages{"(error no_such_team)"});
  // rcssserver's init scan wants a coach name or a version after the team name.
  EXPECT_EQ(welcome("(init Alpha)"), Messages{"(error illegal_command_form)"});
  EXPECT_EQ(welcome("(init Alpha Coach)"), Messages{"(init ok)"});
  EXPECT_EQ(welcome("(init Alpha (version 5.9))"), Messages{"(init ok)"});
  EXPECT_EQ(welcome("(init Alpha Coach (version 6))"), Messages{"(init l ok)"});
  const auto v7 = welcome("(init Alpha (version 7))");
  ASSERT_EQ(v7.size(), 1u + 1 + 1 + 18);
  EXPECT_EQ(v7[0], "(init l ok)");
  EXPECT_TRUE(std::regex_match(v7[1], std::regex(R"(\(server_param [-0-9. ]+\))"))) << v7[1];
  EXPECT_EQ(welcome("(init Alpha (version 19.9))").size(), 1u + 1 + 1 + 18);
}

// A version 5 coach's dialect: (see TIME ...) with long names and body and neck before the velocity,
// a player's say heard as (hear TIME (player TEAM UNUM) MSG), a bare-text say that the players hear
// quoted, no warning for a datagram without NUL, and no word of substitutions.
TEST(OldProtocols, Version5OnlineCoachGetsItsDialect) {
  TestServer server({"server::synch_mode=true"});
  UdpClient player;
  player.sendTo(init("Alpha", "19"), server.port());
  receiveAll(player, 100ms);
  UdpClient coach;
  coach.sendTo("(init Alpha (version 5))", server.onlineCoachPort());
  EXPECT_EQ(receiveAll(coach), std::vector<std::string>{"(init ok)"});
  coach.send("(say hello (mates))");
  EXPECT_EQ(coach.receive(2000ms).value_or("<nothing>"), "(ok say)");
  coach.send("(change_player_type 1 2)");
  EXPECT_EQ(coach.receive(2000ms).value_or("<nothing>"), "(ok change_player_type 1 2)");
  coach.send("(look)", false);  // no NUL: no warning below 8
  const std::string look = coach.receive(2000ms).value_or("<nothing>");
  EXPECT_TRUE(std::regex_match(look, std::regex(R"(\(ok look 0 \(\(goal r\) 52\.5 0\) \(\(goal l\) -52\.5 0\) )"
                                                R"(\(\(ball\) 0 0 0 0\) \(\(player Alpha 1\) -?[0-9.]+ -?[0-9.]+ -?\d+ 0 0 0\)\))")))
      << look;
  coach.send("(eye on)");
  EXPECT_EQ(coach.receive(2000ms).value_or("<nothing>"), "(ok eye on)");
  const auto heard = phase(player, "(say ready)");
  // The text runs to the command's last ')', which is cut off.
  EXPECT_NE(std::find(heard.begin(), heard.end(), "(hear 0 online_coach_left \"hello (mates)\")"), heard.end())
      << ::testing::PrintToString(heard);
  EXPECT_NE(std::find(heard.begin(), heard.end(), "(change_player_type 1 2)"), heard.end());
  // The player's say is executed with the next step, after the coach's first see and think.
  std::vector<std::string> to_coach;
  int thinks = 0;
  for (auto m = coach.receive(2000ms); m && thinks < 2; m = thinks < 2 ? coach.receive(2000ms) : std::nullopt) {
    to_coach.push_back(*m);
    if (*m == "(think)") {
      ++thinks;
      coach.send("(done)");
    }
  }
  EXPECT_NE(std::find(to_coach.begin(), to_coach.end(), "(hear 0 (player Alpha 1) ready)"), to_coach.end())
      << ::testing::PrintToString(to_coach);
  EXPECT_TRUE(std::any_of(to_coach.begin(), to_coach.end(), [](const std::string& m) { return startsWith(m, "(see 0 ((goal r) 52.5 0) "); }));
  EXPECT_FALSE(std::any_of(to_coach.begin(), to_coach.end(), [](const std::string& m) { return startsWith(m, "(change_player_type"); }));
}

// rcssserver 19 segfaults here: the online coach has gone at time_over and the players keep saying.
TEST(OldProtocols, ACoachThatLeftAtTimeOverWhilePlayersSayDoesNotStopTheServer) {
  TestServer server({"server::synch_mode=true", "server::auto_mode=true", "server::half_time=2",
                     "server::nr_extra_halfs=0", "server::penalty_shoot_outs=false", "server::kick_off_wait=2",
                     "server::connect_wait=10", "server::game_over_wait=30"});
  UdpClient a, b;
  a.sendTo(init("Alpha", "9.3"), server.port());
  b.sendTo(init("Beta", "9.3"), server.port());
  receiveAll(a, 100ms);
  receiveAll(b, 100ms);
  auto coach = std::make_unique<UdpClient>();
  coach->sendTo("(init Alpha (version 9.3))", server.onlineCoachPort());
  receiveAll(*coach, 100ms);
  coach->send("(eye on)");
  bool time_over = false, coach_gone = false;
  std::chrono::steady_clock::time_point gone_at{};
  int said_after = 0, phases = 0;
  for (; phases < 200; ++phases) {
    auto ga = receiveUntil(a, "(think)", 2000ms);
    auto gb = receiveUntil(b, "(think)", 2000ms);
    if (ga.empty() || ga.back() != "(think)") break;
    time_over = time_over || std::any_of(ga.begin(), ga.end(), [](const std::string& m) {
                  return m.find("referee time_over") != std::string::npos;
                });
    if (time_over && !coach_gone) {
      coach.reset();  // the coach process ends: its socket is gone without a bye
      coach_gone = true;
      gone_at = std::chrono::steady_clock::now();
    }
    if (!coach_gone) {
      for (auto m = coach->receive(300ms); m; m = coach->receive(300ms))
        if (*m == "(think)") {
          coach->send("(done)");
          break;
        }
    }
    a.send("(say hello)");
    a.send("(done)");
    b.send("(say world)");
    b.send("(done)");
    if (coach_gone) ++said_after;
  }
  server.join();
  EXPECT_TRUE(time_over);
  EXPECT_GE(said_after, 20);
  EXPECT_EQ(server.exitCode(), 0) << server.err();
  EXPECT_NE(server.err().find("the online coach (l) is gone"), std::string::npos) << server.err();
  // The 30 cycles of game_over_wait were not spent waiting 1250 ms each for the coach that is gone.
  EXPECT_LT(std::chrono::steady_clock::now() - gone_at, 20s) << server.err();
}

}  // namespace
}  // namespace pg::server
