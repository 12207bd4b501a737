// The UDP client against a scripted server on loopback: init goes to the well-known port, the reply
// comes from a second socket (the server's per-client port), and every later datagram must go there.
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <csignal>
#include <thread>
#include <unistd.h>

#include "agent/server_connection.h"

namespace pg {
namespace {

namespace asio = boost::asio;
using asio::ip::udp;
using namespace std::chrono_literals;

struct ScriptedServer {
  asio::io_context io;
  udp::socket well_known{io, udp::endpoint(asio::ip::address_v4::loopback(), 0)};
  udp::socket per_client{io, udp::endpoint(asio::ip::address_v4::loopback(), 0)};

  std::string receive(udp::socket& s, udp::endpoint& from) {
    std::array<char, 8192> buf{};
    const std::size_t n = s.receive_from(asio::buffer(buf), from);
    return std::string(buf.data(), n);
  }
  void send(udp::socket& s, const std::string& text, const udp::endpoint& to) {
    std::string d = text;
    d.push_back('\0');
    s.send_to(asio::buffer(d), to);
  }
};

TEST(ServerConnection, InitMessages) {
  EXPECT_EQ(initMessage("PassGrad", 19, false), "(init PassGrad (version 19))");
  EXPECT_EQ(initMessage("PassGrad", 19, true), "(init PassGrad (version 19) (goalie))");
  EXPECT_EQ(reconnectMessage("PassGrad", 7), "(reconnect PassGrad 7)");
}

TEST(ServerConnection, RepliesComeFromThePerClientPortAndLaterCommandsGoThere) {
  ScriptedServer server;
  ServerConnection client("127.0.0.1", server.well_known.local_endpoint().port());
  ASSERT_TRUE(client.send(initMessage("T", 19, true)));

  udp::endpoint client_ep;
  const std::string init = server.receive(server.well_known, client_ep);
  EXPECT_EQ(init, std::string("(init T (version 19) (goalie))") + '\0');  // NUL-terminated
  server.send(server.per_client, "(init l 1 before_kick_off)", client_ep);

  const auto reply = client.receive(1000ms);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(*reply, "(init l 1 before_kick_off)");  // terminator stripped
  EXPECT_TRUE(client.peerKnown());
  EXPECT_EQ(client.peerPort(), server.per_client.local_endpoint().port());

  ASSERT_TRUE(client.send("(turn 30)(done)"));
  udp::endpoint from;
  EXPECT_EQ(server.receive(server.per_client, from), std::string("(turn 30)(done)") + '\0');
  EXPECT_EQ(from.port(), client.localPort());
}

TEST(ServerConnection, QueuedDatagramsComeOneByOneInOrder) {
  // A synch-mode cycle's sensors arrive together and are read in batches (more than one batch here).
  ScriptedServer server;
  ServerConnection client("127.0.0.1", server.well_known.local_endpoint().port());
  ASSERT_TRUE(client.send("(init T (version 19))"));
  udp::endpoint client_ep;
  server.receive(server.well_known, client_ep);
  for (int i = 0; i < 20; ++i) server.send(server.per_client, "(msg " + std::to_string(i) + ")", client_ep);
  for (int i = 0; i < 20; ++i) {
    const auto got = client.receive(1000ms);
    ASSERT_TRUE(got.has_value()) << i;
    EXPECT_EQ(*got, "(msg " + std::to_string(i) + ")");
  }
  EXPECT_EQ(client.peerPort(), server.per_client.local_endpoint().port());
  // A datagram of the largest size the server sends (8192 with its NUL) arrives whole.
  const std::string big(8191, 'x');
  server.send(server.per_client, big, client_ep);
  const auto got = client.receive(1000ms);
  ASSERT_TRUE(got.has_value());
  EXPECT_EQ(got->size(), big.size());
  EXPECT_FALSE(client.receive(10ms).has_value());
}

TEST(ServerConnection, ReceiveTimesOutWithoutBusyWaiting) {
  ScriptedServer server;
  ServerConnection client("127.0.0.1", server.well_known.local_endpoint().port());
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(client.receive(50ms).has_value());
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_GE(waited, 45ms);
  // The socket stays usable after a timeout.
  client.send("(init T (version 19))");
  udp::endpoint ep;
  server.receive(server.well_known, ep);
  server.send(server.well_known, "(init r 2 before_kick_off)", ep);
  const auto reply = client.receive(1000ms);
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(*reply, "(init r 2 before_kick_off)");
}

// Another signal that interrupts the wait (EINTR) is no stop: the receive waits for the rest of its
// time and still takes a datagram that comes after the interruption.
TEST(ServerConnection, AnInterruptedWaitGoesOnForTheRestOfItsTime) {
  struct sigaction alarm_action {};
  alarm_action.sa_handler = [](int) {};  // no SA_RESTART: poll returns EINTR
  struct sigaction old_action {};
  ASSERT_EQ(::sigaction(SIGALRM, &alarm_action, &old_action), 0);
  ScriptedServer server;
  ServerConnection client("127.0.0.1", server.well_known.local_endpoint().port(), true);
  ::ualarm(50000, 0);  // 50 ms into a 300 ms wait
  auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(client.receive(300ms).has_value());
  EXPECT_GE(std::chrono::steady_clock::now() - start, 290ms);
  EXPECT_FALSE(client.stopRequested());
  client.send("(init T (version 19))");
  udp::endpoint ep;
  server.receive(server.well_known, ep);
  std::thread late([&] {
    std::this_thread::sleep_for(150ms);
    server.send(server.well_known, "(init r 2 before_kick_off)", ep);
  });
  ::ualarm(50000, 0);  // interrupted again before the datagram comes
  start = std::chrono::steady_clock::now();
  const auto reply = client.receive(2000ms);
  late.join();
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(*reply, "(init r 2 before_kick_off)");
  EXPECT_GE(std::chrono::steady_clock::now() - start, 140ms);
  ::sigaction(SIGALRM, &old_action, nullptr);
}

TEST(ServerConnection, StopSignalEndsAWaitingReceive) {
  ScriptedServer server;
  ServerConnection client("127.0.0.1", server.well_known.local_endpoint().port(), true);
  std::thread killer([] {
    std::this_thread::sleep_for(100ms);
    ::kill(::getpid(), SIGTERM);
  });
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(client.receive(5000ms).has_value());
  killer.join();
  EXPECT_TRUE(client.stopRequested());
  EXPECT_LT(std::chrono::steady_clock::now() - start, 3000ms);
  EXPECT_FALSE(client.receive(1000ms).has_value());  // returns at once once stopped
}

TEST(ServerConnection, StopSignalWhileBusyIsSeenAtTheNextWait) {
  // A signal that comes while the player computes (not waiting) stays pending and ends the next wait.
  ScriptedServer server;
  ServerConnection client("127.0.0.1", server.well_known.local_endpoint().port(), true);
  ::kill(::getpid(), SIGINT);
  EXPECT_FALSE(client.receive(5000ms).has_value());
  EXPECT_TRUE(client.stopRequested());
}

TEST(ServerConnection, UnknownHostIsAClearError) {
  EXPECT_THROW(ServerConnection("no.such.host.invalid", 6000), std::runtime_error);
}

}  // namespace
}  // namespace pg
