// The UDP protocol of soccer_server against the real rcssserver trace (session-v19.log): handshake
// order and content, error strings, synch-mode think/done, see and sense_body grammar.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <map>

#include "common/params/param_io.h"
#include "common/sexp/sexp_reader.h"
#include "server/net/udp_client.h"
#include "test_server.h"
#include "udp_receive.h"

namespace pg::server {
namespace {

using namespace std::chrono_literals;
using testing::TestServer;
using testing::receiveAll;
using testing::receiveUntil;

// First `recv` text of connection 1 that starts with `prefix` in the real session.
std::string fixtureMessage(const std::string& prefix) {
  std::ifstream in(std::string(PASSGRAD_TEST_DATA_DIR) + "/rcssserver-19/session-v19.log");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("recv ", 0) != 0) continue;
    const std::string text = line.substr(line.find(' ', 5) + 1);
    if (text.rfind(prefix, 0) == 0) return text;
  }
  return {};
}

// The names of the (name value) children, in order.
std::vector<std::string> entryNames(const std::string& message) {
  sexp::Document doc;
  EXPECT_FALSE(doc.parse(message)) << message.substr(0, 80);
  std::vector<std::string> names;
  for (sexp::Node n = doc.top().first().next(); n.valid(); n = n.next()) names.emplace_back(n.head());
  return names;
}

// The structure of a message: list heads and atom kinds, numbers replaced by '#'.
std::string shape(sexp::Node n) {
  if (!n.isList()) {
    if (n.isString()) return "\"s\"";
    return n.toDouble() ? "#" : std::string(n.text());
  }
  std::string out = "(";
  bool first = true;
  for (sexp::Node c : n) {
    if (!first) out += ' ';
    out += shape(c);
    first = false;
  }
  return out + ")";
}

std::string shapeOf(const std::string& text) {
  sexp::Document doc;
  if (doc.parse(text)) return "<unparsable>";
  return shape(doc.top());
}

const std::vector<std::string> kSynch = {"server::synch_mode=true"};

TEST(Protocol, InitHandshakeMatchesTheRealServer) {
  TestServer server(kSynch);
  UdpClient c;
  c.sendTo("(init Alpha (version 19))", server.port());
  auto welcome = receiveUntil(c, "(ok synch_see)");
  ASSERT_EQ(welcome.size(), 1u + 1 + 1 + 18 + 1);
  EXPECT_EQ(welcome[0], "(init l 1 before_kick_off)");
  EXPECT_NE(c.lastSourcePort(), server.port()) << "replies must come from the client's own socket";
  EXPECT_EQ(entryNames(welcome[1]), entryNames(fixtureMessage("(server_param ")));
  EXPECT_EQ(entryNames(welcome[1]).size(), 200u);
  EXPECT_EQ(welcome[1], serializeServerParam(server.app().simulation().serverParam(), 19));
  EXPECT_EQ(entryNames(welcome[2]), entryNames(fixtureMessage("(player_param ")));
  for (int id = 0; id < 18; ++id) {
    const std::string& t = welcome[static_cast<std::size_t>(3 + id)];
    EXPECT_EQ(t.rfind("(player_type (id " + std::to_string(id) + ")", 0), 0u) << t;
    EXPECT_EQ(entryNames(t), entryNames(fixtureMessage("(player_type ")));
  }
  EXPECT_EQ(welcome.back(), "(ok synch_see)");
  // A second player of the same team, then the first sensors.
  UdpClient goalie;
  goalie.sendTo("(init Alpha (version 18) (goalie))", server.port());
  const auto w2 = receiveUntil(goalie, "(ok synch_see)");
  ASSERT_FALSE(w2.empty());
  EXPECT_EQ(w2[0], "(init l 2 before_kick_off)");
  EXPECT_NE(goalie.lastSourcePort(), c.serverPort());
  const auto sensors = receiveUntil(c, "(think)");
  ASSERT_GE(sensors.size(), 2u);
  EXPECT_EQ(shapeOf(sensors[sensors.size() - 2]), shapeOf(fixtureMessage("(sense_body ")));
}

TEST(Protocol, BadInitsGetTheRealServersErrors) {
  TestServer server(kSynch);
  UdpClient bad;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"(init Alpha (version 99))", "(error no_more_player_or_goalie_or_illegal_client_version)"},
      {"(init Alpha (version 6.9))", "(error no_more_player_or_goalie_or_illegal_client_version)"},  // below 7 (issue 22)
      {"(init !bad (version 19))", "(error illegal_teamname)"},
      {"(init ThisTeamNameIsTooLong (version 19))", "(error illegal_teamname_or_too_long_teamname)"},
      {"(hello)", "(error unknown_command)"},
      {"(reconnect Zeta 1)", "(error no_such_team_or_player)"},
  };
  for (const auto& [send, want] : cases) {
    bad.sendTo(send, server.port());
    const auto reply = bad.receive(2000ms);
    ASSERT_TRUE(reply) << send;
    EXPECT_EQ(*reply, want) << send;
    EXPECT_EQ(bad.lastSourcePort(), server.port());
  }
  // Alpha (claimed above by the failed inits) and Beta fill both sides; a third name is refused.
  UdpClient beta, gamma;
  beta.sendTo("(init Beta (version 19))", server.port());
  ASSERT_TRUE(beta.receive(2000ms));
  gamma.sendTo("(init Gamma (version 19))", server.port());
  const auto no_team = receiveUntil(gamma, "(error");
  ASSERT_FALSE(no_team.empty());
  EXPECT_EQ(no_team.back(), "(error no_more_team)");
}

TEST(Protocol, CommandErrorsWarningsAndInitPortMisuse) {
  TestServer server(kSynch);
  UdpClient c;
  c.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(c, "(think)");
  c.send("(dash)");
  c.send("(done)");
  auto got = receiveUntil(c, "(think)");
  EXPECT_NE(std::find(got.begin(), got.end(), "(error illegal_command_form)"), got.end());
  c.send("(turn_neck -10)(done)", /*terminate=*/false);
  got = receiveUntil(c, "(think)");
  EXPECT_NE(std::find(got.begin(), got.end(), "(warning message_not_null_terminated)"), got.end());
  c.sendTo("(turn_neck 0)", server.port());
  c.send("(done)");
  got = receiveUntil(c, "(think)");
  EXPECT_NE(std::find(got.begin(), got.end(), "(error only_init_allowed_on_init_port)"), got.end());
}

TEST(Protocol, SynchModeSeeScheduleFollowsTheViewWidth) {
  TestServer server(kSynch);
  UdpClient c;
  c.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(c, "(think)");
  // Count sees per think phase for each width.
  const auto seesOver = [&](const std::string& first_commands, int cycles) {
    int sees = 0;
    for (int k = 0; k < cycles; ++k) {
      c.send((k == 0 ? first_commands : std::string()) + "(done)");
      for (const auto& m : receiveUntil(c, "(think)")) sees += m.rfind("(see ", 0) == 0 ? 1 : 0;
    }
    return sees;
  };
  EXPECT_EQ(seesOver("(change_view narrow)", 6), 6);
  EXPECT_EQ(seesOver("(change_view wide)", 12), 4);
  EXPECT_EQ(seesOver("(change_view normal)", 12), 6);
}

TEST(Protocol, SeeAndSenseBodyHaveTheFixtureStructure) {
  TestServer server({"server::synch_mode=true"});
  UdpClient a, b;
  a.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(a, "(ok synch_see)");
  b.sendTo("(init Beta (version 19))", server.port());
  receiveUntil(b, "(ok synch_see)");
  a.send("(move -10 0)(done)");
  b.send("(move -15 -10)(done)");  // mirrored: global (15, 10)
  std::vector<std::string> sees;
  for (int k = 0; k < 4; ++k) {
    for (const auto& m : receiveUntil(a, "(think)")) {
      if (m.rfind("(see ", 0) == 0) sees.push_back(m);
      if (m.rfind("(sense_body ", 0) == 0) {
        EXPECT_EQ(shapeOf(m), shapeOf(fixtureMessage("(sense_body "))) << m;
      }
    }
    receiveUntil(b, "(think)");
    a.send("(done)");
    b.send("(done)");
  }
  ASSERT_FALSE(sees.empty());
  // Standing at (-10, 0) facing 0 with the opponent at (15, 10): the flags and the player as the real
  // server showed them in see-samples.log sample 1.
  const std::string& see = sees.back();
  EXPECT_NE(see.find("((f c) 10 0 0 0)"), std::string::npos) << see;
  // 27.1 m: the unum fades at random between 20 and 40 m (both forms occur on the real server).
  EXPECT_TRUE(see.find("((p \"Beta\" 1) 27.1 22 0 0 0 0)") != std::string::npos ||
              see.find("((p \"Beta\") 27.1 22)") != std::string::npos)
      << see;
  EXPECT_NE(see.find("((l r) 62.8 90)"), std::string::npos) << see;
  EXPECT_NE(shapeOf(see), "<unparsable>");
}

TEST(Protocol, MalformedDatagramsNeverStallTheServer) {
  TestServer server(kSynch);
  UdpClient c, junk;
  c.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(c, "(think)");
  const std::vector<std::string> garbage = {"", "(", ")", "((((((((((", std::string(8500, '('), "\xff\xfe\x00\x01",
                                            "(init", "(init Alpha (version", "(reconnect", "(dispinit version 5)",
                                            "(move 1e999 -1e999)", "(say \"unterminated", std::string("a\0b", 3)};
  for (const auto& g : garbage) {
    junk.sendTo(g, server.port());
    junk.sendTo(g, server.trainerPort());
    c.send(g);
  }
  c.send("(done)");
  // The server still runs its cycles and answers a fresh client.
  EXPECT_FALSE(receiveUntil(c, "(think)").empty());
  c.send("(done)");
  const auto again = receiveUntil(c, "(think)");
  ASSERT_FALSE(again.empty());
  EXPECT_EQ(again.back(), "(think)");
  UdpClient late;
  late.sendTo("(init Alpha (version 19))", server.port());
  const auto reply = late.receive(2000ms);
  ASSERT_TRUE(reply);
  EXPECT_EQ(*reply, "(init l 2 before_kick_off)");
}

TEST(Protocol, TrainerNeedsCoachModeAndThenGetsParameters) {
  {
    TestServer server(kSynch);
    UdpClient t;
    t.sendTo("(init (version 19))", server.trainerPort());
    const auto r = t.receive(2000ms);
    ASSERT_TRUE(r);
    EXPECT_EQ(*r, "(error connected_offline_coach_without_coach_mode)");
  }
  TestServer server({"server::synch_mode=true", "server::coach_w_referee=true"});
  UdpClient t;
  t.sendTo("(init (version 19))", server.trainerPort());
  const auto welcome = receiveAll(t, 500ms);
  ASSERT_EQ(welcome.size(), 1u + 1 + 1 + 18);
  EXPECT_EQ(welcome[0], "(init ok)");
  EXPECT_NE(t.lastSourcePort(), server.trainerPort());
}

TEST(Protocol, SynchAutoModeHoldsTheGameUntilBothTeamsAreIn) {
  // Nothing is simulated or sensed before the teams are complete, so every player meets the same
  // pre-game cycles and a seeded game repeats whatever the connection timing. connect_wait still
  // ends the wait: then the game goes on with who is there.
  TestServer server({"server::synch_mode=true", "server::auto_mode=true", "server::connect_wait=20"});
  UdpClient lone;
  lone.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(lone, "(ok synch_see)");
  const auto phases = [&](int n) {
    std::vector<std::string> all;
    for (int k = 0; k < n; ++k) {
      const auto got = receiveUntil(lone, "(think)");
      all.insert(all.end(), got.begin(), got.end());
      lone.send("(done)");
    }
    return all;
  };
  const auto starts = [](const std::vector<std::string>& v, const std::string& head) {
    return std::count_if(v.begin(), v.end(), [&](const std::string& m) { return m.rfind(head, 0) == 0; });
  };
  const auto held = phases(15);
  EXPECT_EQ(starts(held, "(sense_body"), 0);
  EXPECT_EQ(starts(held, "(see"), 0);
  EXPECT_EQ(starts(held, "(think)"), 15);
  const auto after = phases(15);
  EXPECT_GT(starts(after, "(sense_body"), 5);
  EXPECT_EQ(starts(after, "(hear 0 referee kick_off_l)"), 1);
}

TEST(Protocol, SayIsHeardNextCycleWithinRangeAndRefereeAtOnce) {
  TestServer server({"server::synch_mode=true", "server::auto_mode=true", "server::connect_wait=12"});
  UdpClient a1, a2, b1;
  for (auto [c, init] : {std::pair{&a1, "(init Alpha (version 19))"}, std::pair{&a2, "(init Alpha (version 19))"},
                         std::pair{&b1, "(init Beta (version 19))"}}) {
    c->sendTo(init, server.port());
    receiveUntil(*c, "(ok synch_see)");
  }
  // One think phase: each client answers as soon as its (think) arrives, so nobody is left waiting.
  const auto cycle = [&](const std::string& c1, const std::string& c3) {
    std::array<std::vector<std::string>, 3> got;
    got[0] = receiveUntil(a1, "(think)");
    a1.send(c1 + "(done)");
    got[1] = receiveUntil(a2, "(think)");
    a2.send("(done)");
    got[2] = receiveUntil(b1, "(think)");
    b1.send(c3 + "(done)");
    return got;
  };
  // Several cycles together, since the clients' queues need not be in step with each other.
  const auto cycles = [&](int n, const std::string& first_c1, const std::string& first_c3) {
    std::array<std::vector<std::string>, 3> all;
    for (int k = 0; k < n; ++k) {
      const auto got = cycle(k == 0 ? first_c1 : "", k == 0 ? first_c3 : "");
      for (int i = 0; i < 3; ++i) all[static_cast<std::size_t>(i)].insert(all[static_cast<std::size_t>(i)].end(), got[static_cast<std::size_t>(i)].begin(), got[static_cast<std::size_t>(i)].end());
    }
    return all;
  };
  const auto before = cycles(2, "", "(move -50 30)");  // Beta 1 to global (50, -30): > 50 m from Alpha's bench
  // Synch auto mode holds the game while players are missing, until connect_wait runs out; then it
  // kicks off with who is there, and every player hears the referee at once.
  const auto later = cycles(14, "", "");
  const auto heard = cycles(3, "(say \"hello\")", "");
  const auto has = [](const std::vector<std::string>& v, const std::string& part) {
    return std::any_of(v.begin(), v.end(),
                       [&](const std::string& m) { return m.rfind("(hear ", 0) == 0 && m.find(part) != std::string::npos; });
  };
  EXPECT_TRUE(has(heard[0], " self \"hello\")"));
  EXPECT_TRUE(has(heard[1], " our 1 \"hello\")"));
  EXPECT_FALSE(has(heard[2], "hello"));
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_FALSE(has(before[i], " referee kick_off_l)"));
    EXPECT_TRUE(has(later[i], " referee kick_off_l)"));
  }
}

TEST(Protocol, ReconnectTakesOverTheSlotAndByeEndsTheSensors) {
  TestServer server(kSynch);
  UdpClient first, second;
  first.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(first, "(think)");
  second.sendTo("(reconnect Alpha 1)", server.port());
  const auto welcome = receiveUntil(second, "(ok synch_see)");
  ASSERT_EQ(welcome.size(), 22u);
  EXPECT_EQ(welcome[0], "(reconnect l before_kick_off)");
  first.send("(done)");  // the old socket is closed: ignored
  EXPECT_FALSE(receiveUntil(second, "(think)").empty());
  receiveAll(first, 50ms);
  second.send("(done)");
  EXPECT_FALSE(receiveUntil(second, "(think)").empty());
  EXPECT_TRUE(receiveAll(first, 100ms).empty()) << "the replaced client gets nothing any more";
  second.send("(bye)");
  receiveAll(second, 50ms);
  EXPECT_TRUE(receiveAll(second, 200ms).empty()) << "no sensors after bye";
}

TEST(Protocol, FullstateHasTheFixtureStructure) {
  TestServer server({"server::synch_mode=true", "server::fullstate_l=true"});
  UdpClient a, b;
  a.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(a, "(ok synch_see)");
  b.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(b, "(ok synch_see)");
  std::string fullstate;
  for (int k = 0; k < 3; ++k) {
    for (const auto& m : receiveUntil(a, "(think)"))
      if (m.rfind("(fullstate ", 0) == 0) fullstate = m;
    receiveUntil(b, "(think)");
    a.send("(done)");
    b.send("(done)");
  }
  // The real server's first fullstate of the physics trace: two left players, nothing moved yet.
  std::ifstream in(std::string(PASSGRAD_TEST_DATA_DIR) + "/rcssserver-19/physics-noise-off-raw.log");
  std::string want;
  for (std::string line; std::getline(in, line) && want.empty();)
    if (const auto at = line.find("(fullstate "); line.rfind("recv ", 0) == 0 && at != std::string::npos)
      want = line.substr(at);
  ASSERT_FALSE(want.empty());
  ASSERT_FALSE(fullstate.empty());
  EXPECT_EQ(shapeOf(fullstate), shapeOf(want)) << fullstate << "\n" << want;
  EXPECT_NE(fullstate.find("((p l 1 0) -3 -37 0 0 0 0 (focus_point 0 0) (stamina 8000 1 1 130600))"),
            std::string::npos)
      << fullstate;
}

TEST(Protocol, RealTimeModeStepsEvery100msAndExecutesOnArrival) {
  TestServer server({});
  UdpClient c;
  c.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(c, "(ok synch_see)");
  c.send("(turn_neck 30)");
  int bodies = 0;
  bool thinks = false, turned = false;
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < 550ms) {
    const auto m = c.receive(100ms);
    if (!m) continue;
    if (m->rfind("(sense_body ", 0) == 0) {
      ++bodies;
      turned = turned || m->find("(head_angle 30)") != std::string::npos || m->find("(head_angle 29)") != std::string::npos;
    }
    thinks = thinks || *m == "(think)";
  }
  EXPECT_GE(bodies, 2);  // about 5 in 550 ms; a loaded machine may delay a few
  EXPECT_LE(bodies, 8);
  EXPECT_FALSE(thinks);
  EXPECT_TRUE(turned);
}

}  // namespace
}  // namespace pg::server
