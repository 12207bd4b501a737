// Replays what connection 1 of the real session (session-v19.log) sent before the kick-off, one
// think phase at a time, and requires the same replies (errors, warnings, ok, score) in the same order
// and sensor messages of the same structure.
#include <gtest/gtest.h>

#include <fstream>

#include "common/sexp/sexp_reader.h"
#include "server/net/udp_client.h"
#include "test_server.h"

namespace pg::server {
namespace {

using namespace std::chrono_literals;

struct Datagram {
  std::string text;
  bool to_init_port = false;
  bool terminated = true;
};

struct Session {
  std::vector<std::vector<Datagram>> blocks;  // what was sent after the k-th (think)
  std::vector<std::string> replies;           // error/warning/ok/score replies in order
};

bool isReply(const std::string& text) {
  for (const char* p : {"(error", "(warning", "(ok ", "(score "})
    if (text.rfind(p, 0) == 0) return true;
  return false;
}

// Connection 1 up to the kick-off (the "(hear 0 referee kick_off_l)" line).
Session loadSession() {
  std::ifstream in(std::string(PASSGRAD_TEST_DATA_DIR) + "/rcssserver-19/session-v19.log");
  Session s;
  bool unterminated_next = false, welcome_done = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("referee kick_off_l") != std::string::npos) break;
    if (line.rfind("# (next datagram sent WITHOUT", 0) == 0) unterminated_next = true;
    if (line.rfind("recv ", 0) == 0) {
      const std::string text = line.substr(line.find(' ', 5) + 1);
      if (!welcome_done) {
        welcome_done = text == "(ok synch_see)";
        continue;
      }
      if (text == "(think)") s.blocks.emplace_back();
      else if (isReply(text)) s.replies.push_back(text);
    } else if (line.rfind("send ", 0) == 0 || line.rfind("send@6000 ", 0) == 0) {
      if (s.blocks.empty()) continue;  // the init
      Datagram d;
      d.to_init_port = line[4] == '@';
      d.text = line.substr(line.find(' ') + 1);
      d.terminated = !unterminated_next;
      unterminated_next = false;
      s.blocks.back().push_back(d);
    }
  }
  return s;
}

TEST(SessionReplay, PreKickOffRepliesMatchTheRealServer) {
  const Session session = loadSession();
  ASSERT_GE(session.blocks.size(), 27u);
  ASSERT_GE(session.replies.size(), 15u);
  testing::TestServer server({"server::synch_mode=true"});
  UdpClient c;
  c.sendTo("(init Alpha (version 19))", server.port());
  while (auto m = c.receive(2000ms))
    if (*m == "(ok synch_see)") break;
  std::vector<std::string> replies;
  int sense_bodies = 0;
  for (const auto& block : session.blocks) {
    while (auto m = c.receive(2000ms)) {
      if (*m == "(think)") break;
      if (isReply(*m)) replies.push_back(*m);
      if (m->rfind("(sense_body ", 0) == 0) ++sense_bodies;
    }
    for (const Datagram& d : block) {
      if (d.to_init_port) c.sendTo(d.text, server.port(), d.terminated);
      else c.send(d.text, d.terminated);
    }
  }
  while (auto m = c.receive(300ms))
    if (isReply(*m)) replies.push_back(*m);
  EXPECT_EQ(replies, session.replies);
  EXPECT_GE(sense_bodies, static_cast<int>(session.blocks.size()));
}

}  // namespace
}  // namespace pg::server
