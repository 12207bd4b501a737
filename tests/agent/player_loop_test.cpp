// The sense-think-act loop against a scripted server that replays the real server's datagrams of
// tests/data/rcssserver-19/session-v19.log (connection 1). In synch mode the player must answer every
// (think) with one datagram that ends in (done) and holds at most one body command; in real-time
// mode (the same trace without thinks) it must send at most one datagram per cycle.
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <fstream>
#include <regex>
#include <thread>

#include "agent/player_agent.h"
#include "formations/formation.h"

namespace pg {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;
using namespace std::chrono_literals;

std::vector<std::string> serverDatagrams() {
  std::ifstream in(std::string(PASSGRAD_TEST_DATA_DIR) + "/rcssserver-19/session-v19.log");
  std::vector<std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("recv ", 0) != 0) continue;
    const auto space = line.find(' ', 5);
    out.push_back(line.substr(space + 1));
  }
  return out;
}

int bodyCommandCount(const std::string& datagram) {
  static const std::regex body(R"(\((dash|turn|kick|catch|move|tackle) )");
  return static_cast<int>(std::distance(std::sregex_iterator(datagram.begin(), datagram.end(), body),
                                        std::sregex_iterator()));
}

class ScriptedServer {
 public:
  ScriptedServer() : well_known_(io_, udp::endpoint(asio::ip::address_v4::loopback(), 0)),
                     per_client_(io_, udp::endpoint(asio::ip::address_v4::loopback(), 0)) {}
  int port() const { return well_known_.local_endpoint().port(); }

  // Waits for the init, then plays `script`. After each "(think)" it waits for the answer; otherwise,
  // in real-time style, it collects what arrives within `cycle_gap` after each cycle's messages.
  void play(const std::vector<std::string>& script, bool synch, std::chrono::milliseconds cycle_gap) {
    udp::endpoint client;
    init = receiveFrom(well_known_, client, 5000ms);
    for (std::size_t i = 0; i < script.size(); ++i) {
      if (!synch && script[i].rfind("(sense_body", 0) == 0) cycles.emplace_back();
      send(script[i], client);
      if (synch && script[i] == "(think)") {
        think_answers.push_back(receiveFrom(per_client_, client, 2000ms));
        continue;
      }
      const bool cycle_ends = i + 1 == script.size() || script[i + 1].rfind("(sense_body", 0) == 0;
      if (synch || !cycle_ends || cycles.empty()) continue;
      // Everything the client sends until the next cycle starts belongs to this cycle.
      const auto until = std::chrono::steady_clock::now() + cycle_gap;
      while (std::chrono::steady_clock::now() < until) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
        auto d = receiveFrom(per_client_, client, std::max(left, 1ms));
        if (!d.empty()) cycles.back().push_back(d);
      }
    }
  }

  std::string init;
  std::vector<std::string> think_answers;
  std::vector<std::vector<std::string>> cycles;  // real-time: datagrams per cycle

 private:
  void send(const std::string& text, const udp::endpoint& to) {
    std::string d = text;
    d.push_back('\0');
    per_client_.send_to(asio::buffer(d), to);
  }
  std::string receiveFrom(udp::socket& s, udp::endpoint& from, std::chrono::milliseconds timeout) {
    std::string out;
    std::array<char, 8192> buf{};
    s.async_receive_from(asio::buffer(buf), from, [&](const boost::system::error_code& ec, std::size_t n) {
      if (!ec) out.assign(buf.data(), n);
    });
    io_.restart();
    io_.run_for(timeout);
    if (!io_.stopped()) {
      s.cancel();
      io_.restart();
      io_.run();
    }
    while (!out.empty() && out.back() == '\0') out.pop_back();
    return out;
  }
  asio::io_context io_;
  udp::socket well_known_;
  udp::socket per_client_;
};

PlayerOptions testOptions(int port) {
  PlayerOptions o;
  o.port = port;
  o.team = "Alpha";
  o.seed = 5;
  o.server_timeout_s = 0.5;
  o.learning.policy = learning::PolicyMode::Random;
  o.learning.episode_log = "none";
  return o;
}

FormationSet formations() {
  return std::get<FormationSet>(loadFormations(std::string(PASSGRAD_SOURCE_DIR) + "/conf/formations.conf"));
}

TEST(PlayerLoop, SynchModeAnswersEveryThinkWithOneDoneAndOneBodyCommandAtMost) {
  const auto script = serverDatagrams();
  ASSERT_GT(script.size(), 100u);
  ScriptedServer server;
  std::thread server_thread([&] { server.play(script, true, 0ms); });
  PlayerAgent agent(testOptions(server.port()), formations(), 5);
  const int code = agent.run();
  server_thread.join();

  // The script ends without time_over: the player leaves when the server goes quiet, and says so.
  EXPECT_EQ(code, PlayerAgent::kExitServerLost);
  EXPECT_EQ(server.init, "(init Alpha (version 19))");  // the NUL terminator is stripped by the script
  const auto thinks = std::count(script.begin(), script.end(), std::string("(think)"));
  ASSERT_EQ(static_cast<long>(server.think_answers.size()), thinks);
  int moves = 0;
  for (const std::string& answer : server.think_answers) {
    ASSERT_GE(answer.size(), 6u) << "no answer to a think";
    EXPECT_EQ(answer.substr(answer.size() - 6), "(done)") << answer;
    EXPECT_EQ(answer.find("(done)"), answer.size() - 6) << "done twice: " << answer;
    EXPECT_LE(bodyCommandCount(answer), 1) << answer;
    moves += answer.find("(move ") != std::string::npos ? 1 : 0;
  }
  EXPECT_GE(moves, 1);  // before kick-off it goes to its formation spot
}

TEST(PlayerLoop, RealTimeModeSendsAtMostOneDatagramPerCycle) {
  std::vector<std::string> script;
  for (std::string d : serverDatagrams()) {
    if (d == "(think)") continue;
    if (d.rfind("(server_param", 0) == 0) d = std::regex_replace(d, std::regex(R"(\(synch_mode 1\))"), "(synch_mode 0)");
    script.push_back(d);
  }
  ScriptedServer server;
  std::thread server_thread([&] { server.play(script, false, 40ms); });
  PlayerAgent agent(testOptions(server.port()), formations(), 5);
  const int code = agent.run();
  server_thread.join();

  // The script ends without time_over: the player leaves when the server goes quiet, and says so.
  EXPECT_EQ(code, PlayerAgent::kExitServerLost);
  ASSERT_GT(server.cycles.size(), 50u);
  std::size_t acted = 0;
  for (const auto& cycle : server.cycles) {
    EXPECT_LE(cycle.size(), 1u) << (cycle.empty() ? "" : cycle[0] + " | " + cycle.back());
    for (const auto& d : cycle) {
      EXPECT_LE(bodyCommandCount(d), 1) << d;
      EXPECT_EQ(d.find("(done)"), std::string::npos) << d;
    }
    acted += cycle.size();
  }
  EXPECT_GT(acted, server.cycles.size() / 2);
}

}  // namespace
}  // namespace pg
