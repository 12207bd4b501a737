// A player whose welcome was lost (UDP) sends the same init again from the same socket: it gets the
// welcome again for the seat it already has, instead of a second seat that nobody would use (found
// with bench/faults/udp_chaos: at 10 % loss, teams ended with silent ghosts and players turned away).
#include <gtest/gtest.h>

#include "server/net/udp_client.h"
#include "test_server.h"

namespace pg::server {
namespace {

using namespace std::chrono_literals;
using testing::TestServer;

// The welcome (init reply, parameters, player types, ok synch_see), without the (think)s and sensors
// that a seated player gets in between.
std::vector<std::string> welcomeOf(UdpClient& c) {
  std::vector<std::string> out;
  while (auto m = c.receive(2000ms)) {
    if (m->rfind("(think)", 0) == 0 || m->rfind("(sense_body", 0) == 0 || m->rfind("(see ", 0) == 0 ||
        m->rfind("(hear ", 0) == 0)
      continue;
    out.push_back(*m);
    if (m->rfind("(ok synch_see)", 0) == 0) break;
  }
  return out;
}

TEST(RepeatedInit, TheSameInitFromTheSameSocketGetsTheSameSeatAgain) {
  TestServer server({"server::synch_mode=true"});
  UdpClient first, second;
  first.sendTo("(init Alpha (version 19))", server.port());
  const auto welcome = welcomeOf(first);
  ASSERT_FALSE(welcome.empty());
  EXPECT_EQ(welcome.front(), "(init l 1 before_kick_off)");
  const int client_port = first.lastSourcePort();
  // The welcome "was lost": the same init again, from the same socket.
  first.sendTo("(init Alpha (version 19))", server.port());
  const auto again = welcomeOf(first);
  ASSERT_EQ(again.size(), welcome.size());
  EXPECT_EQ(again.front(), "(init l 1 before_kick_off)");
  EXPECT_EQ(again.back(), "(ok synch_see)");
  EXPECT_EQ(first.lastSourcePort(), client_port) << "the same per-client port answers";
  // Another socket is another player, as before.
  second.sendTo("(init Alpha (version 19))", server.port());
  const auto other = welcomeOf(second);
  ASSERT_FALSE(other.empty());
  EXPECT_EQ(other.front(), "(init l 2 before_kick_off)");
  // An init that differs (here: asks to be the goalie) is still a new init, as on rcssserver.
  first.sendTo("(init Alpha (version 19) (goalie))", server.port());
  const auto third = welcomeOf(first);
  ASSERT_FALSE(third.empty());
  EXPECT_EQ(third.front(), "(init l 3 before_kick_off)");
}

}  // namespace
}  // namespace pg::server
