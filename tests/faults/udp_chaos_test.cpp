// bench/faults/udp_chaos between a client socket and a scripted server that answers init from a new
// per-client port, as rcssserver does: the relay must follow that port, and its counts must match
// what really arrived on each side.
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <regex>
#include <thread>

#include "fault_support.h"

namespace pg::faults {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;
using std::chrono::seconds;

struct Socket {
  int fd = -1;
  Socket() {
    fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  }
  ~Socket() { ::close(fd); }
  int port() const {
    sockaddr_in a{};
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    return ntohs(a.sin_port);
  }
  void sendTo(const std::string& text, const sockaddr_in& to) const {
    ::sendto(fd, text.data(), text.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  }
  // The next datagram within `timeout`, with its sender.
  std::optional<std::pair<std::string, sockaddr_in>> receive(milliseconds timeout) const {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
    char buffer[9000];
    sockaddr_in from{};
    socklen_t len = sizeof from;
    const ssize_t n = ::recvfrom(fd, buffer, sizeof buffer, 0, reinterpret_cast<sockaddr*>(&from), &len);
    if (n < 0) return std::nullopt;
    return std::make_pair(std::string(buffer, static_cast<std::size_t>(n)), from);
  }
};

sockaddr_in loopback(int port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  return a;
}

long statsField(const std::string& stats, const std::string& direction, int column) {
  std::istringstream in(stats);
  for (std::string line; std::getline(in, line);) {
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string x; std::getline(fields, x, '\t');) f.push_back(x);
    if (!f.empty() && f[0] == direction && static_cast<int>(f.size()) > column) return std::stol(f[column]);
  }
  return -1;
}

TEST(UdpChaos, FollowsThePerClientPortAndCountsWhatItDropped) {
  if (!programsBuilt({"udp_chaos"})) GTEST_SKIP() << "needs udp_chaos";
  const fs::path dir = testDir("udp_chaos");
  Socket well_known, per_client, client;
  const int relay_port = freeUdpPort();
  const pid_t relay = spawn({(binDir() / "udp_chaos").string(), "--server-port", std::to_string(well_known.port()),
                             "--listen-port", std::to_string(relay_port), "--seed", "5", "--drop-to-server", "0.3",
                             "--stats", (dir / "stats.tsv").string()},
                            dir / "relay.out");
  ASSERT_GT(relay, 0);
  ASSERT_TRUE(waitForLines(dir / "relay.out", "udp_chaos: listening", 1, Clock::now() + seconds(5)));

  // init goes through (retried: the relay drops 30 % towards the server); the reply comes from the
  // server's per-client port and reaches the client from a port of the relay other than its listening one.
  std::optional<std::pair<std::string, sockaddr_in>> init;
  for (int attempt = 0; attempt < 20 && !init; ++attempt) {
    client.sendTo("(init Team (version 19))", loopback(relay_port));
    init = well_known.receive(milliseconds(200));
  }
  ASSERT_TRUE(init.has_value());
  EXPECT_EQ(init->first, "(init Team (version 19))");
  per_client.sendTo("(init l 1 before_kick_off)", init->second);
  const auto reply = client.receive(milliseconds(2000));
  ASSERT_TRUE(reply.has_value());
  EXPECT_EQ(reply->first, "(init l 1 before_kick_off)");
  const int relay_client_port = ntohs(reply->second.sin_port);
  EXPECT_NE(relay_client_port, relay_port);

  // 1,000 commands to the relay's per-client port arrive at the server's per-client port, less the drops.
  constexpr int kCommands = 1000;
  int arrived = 0;
  const auto drain = [&](milliseconds wait) {
    while (auto d = per_client.receive(wait)) arrived += d->first.rfind("(dash ", 0) == 0 ? 1 : 0;
  };
  for (int i = 0; i < kCommands; ++i) {
    client.sendTo("(dash " + std::to_string(i) + ")", reply->second);
    if (i % 20 == 19) drain(milliseconds(2));  // read as we go: the socket buffers hold a few hundred
  }
  drain(milliseconds(500));
  EXPECT_EQ(well_known.receive(milliseconds(50)), std::nullopt) << "a command went to the well-known port";
  ::kill(relay, SIGTERM);
  ASSERT_EQ(waitUntil(relay, Clock::now() + seconds(5)), 0);
  const std::string stats = readFile(dir / "stats.tsv");
  const long received = statsField(stats, "to_server", 1), dropped = statsField(stats, "to_server", 2),
             sent = statsField(stats, "to_server", 6);
  EXPECT_EQ(sent, received - dropped) << stats;
  EXPECT_EQ(sent - 1, arrived) << stats;  // the one init that got through, then the commands
  EXPECT_NEAR(static_cast<double>(dropped) / static_cast<double>(received), 0.3, 0.05) << stats;
  EXPECT_EQ(statsField(stats, "to_client", 6), 1) << stats;
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace pg::faults
