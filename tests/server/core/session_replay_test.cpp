// Replays connection 1 of session-v19.log (a real v19 player session) through the core and requires
// the same command replies, in the same order (warnings, errors, score, ok). The two replies that
// depend on raw socket details (message_not_null_terminated, only_init_allowed_on_init_port) and the
// init sequence belong to server-io and are left out.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "test_support.h"

namespace pg::server::test {
namespace {

bool isCommandReply(const std::string& text) {
  if (text == "(warning message_not_null_terminated)" || text == "(error only_init_allowed_on_init_port)") return false;
  return text.rfind("(ok ", 0) == 0 || text.rfind("(error ", 0) == 0 || text.rfind("(warning ", 0) == 0 ||
         text.rfind("(score ", 0) == 0;
}

TEST(SessionReplay, SameRepliesAsTheRealServer) {
  std::ifstream in(dataPath("session-v19.log"));
  ServerParam sp;
  sp.synch_mode = true;
  sp.auto_mode = true;
  Simulation sim(sp, fixturePlayerParams(false), 42, /*noise=*/true);
  std::vector<std::string> expected, actual;
  std::optional<PlayerId> me, goalie;
  bool init_done = false;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("send ", 0) == 0) {
      const std::string text = line.substr(5);
      if (!me) {
        const ConnectResult r = sim.handleInitDatagram(text);
        ASSERT_TRUE(r.ok()) << r.error;
        me = r.player;
        continue;
      }
      for (const std::string& reply : sim.executePlayerCommands(*me, text).replies)
        if (isCommandReply(reply)) actual.push_back(reply);
    } else if (line.rfind("send2 ", 0) == 0) {
      const std::string text = line.substr(6);
      if (!goalie) {
        goalie = sim.handleInitDatagram(text).player;
        continue;
      }
      sim.executePlayerCommands(*goalie, text);
    } else if (line.rfind("send3 ", 0) == 0) {
      sim.handleInitDatagram(line.substr(6));
    } else if (line.rfind("recv ", 0) == 0) {
      const std::string text = line.substr(line.find(' ', 5) + 1);
      if (text.rfind("(sense_body", 0) == 0) {
        init_done = true;
        sim.step();  // every sense_body follows one simulator step
      } else if (text.find("referee kick_off_l") != std::string::npos && sim.state().game.play_mode == PlayMode::BeforeKickOff) {
        sim.startKickOff();
      } else if (init_done && isCommandReply(text)) {
        expected.push_back(text);
      }
    }
    sim.takeEvents();
  }
  ASSERT_EQ(expected.size(), 14u);
  EXPECT_EQ(actual, expected);
}

}  // namespace
}  // namespace pg::server::test
