// The trainer and the online coaches over UDP, as rcssserver 19 treats them: the trainer hears the
// referee only with (ear on); online coaches connect on olcoach_port and see the whole field.
#include <gtest/gtest.h>

#include <algorithm>

#include "server/net/udp_client.h"
#include "test_server.h"

namespace pg::server {
namespace {

using namespace std::chrono_literals;
using testing::TestServer;

std::vector<std::string> receiveAll(UdpClient& c, std::chrono::milliseconds timeout = 200ms) {
  std::vector<std::string> out;
  while (auto m = c.receive(timeout)) out.push_back(*m);
  return out;
}

std::vector<std::string> receiveUntil(UdpClient& c, const std::string& prefix, std::chrono::milliseconds timeout = 3000ms) {
  std::vector<std::string> out;
  while (auto m = c.receive(timeout)) {
    out.push_back(*m);
    if (m->rfind(prefix, 0) == 0) break;
  }
  return out;
}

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

TEST(Trainer, HearsTheRefereeOnlyWithItsEarOn) {
  TestServer server({"server::synch_mode=true", "server::coach_w_referee=true"});
  UdpClient player, trainer;
  player.sendTo("(init Alpha (version 19))", server.port());
  receiveUntil(player, "(ok synch_see)");
  trainer.sendTo("(init (version 19))", server.trainerPort());
  receiveAll(trainer);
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
  EXPECT_TRUE(anyStartsWith(ear_on, "(hear ") && std::any_of(ear_on.begin(), ear_on.end(), [](const std::string& m) {
                return m.find(" referee play_on)") != std::string::npos;
              }));
  trainer.send("(ear off)");
  for (int k = 0; k < 2; ++k) playerCycle(player);
  trainer.send("(change_mode free_kick_l)");
  for (int k = 0; k < 3; ++k) playerCycle(player);
  EXPECT_FALSE(anyStartsWith(receiveAll(trainer), "(hear "));
}

}  // namespace
}  // namespace pg::server
