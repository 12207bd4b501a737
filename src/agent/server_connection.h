#pragma once
// The UDP link to the server. The first datagram goes to the well-known player port; the server then
// answers from a port of its own for this client, and every later datagram goes there. Every datagram
// we send ends in one NUL byte, as the protocol asks.
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/signal_set.hpp>
#include <chrono>
#include <optional>
#include <string>
#include <string_view>

namespace pg {

class ServerConnection {
 public:
  // Resolves host:port; throws std::runtime_error with a clear message when that fails.
  // With `handle_stop_signals`, SIGINT and SIGTERM end a waiting receive() and set stopRequested(),
  // so the player can say bye and save before it exits (handled inside the receive loop, no thread).
  ServerConnection(const std::string& host, int port, bool handle_stop_signals = false);

  // Sends to the server's per-client port once known, to the well-known port before.
  bool send(std::string_view message);
  // Forget the per-client port (before sending init/reconnect again).
  void resetPeer();

  // Blocks until a datagram arrives or `timeout` passes. The NUL terminator is stripped. The first
  // datagram from the server fixes the per-client port.
  std::optional<std::string> receive(std::chrono::milliseconds timeout);

  bool stopRequested() const { return stop_requested_; }
  bool peerKnown() const { return peer_known_; }
  unsigned short peerPort() const { return peer_.port(); }
  unsigned short localPort() const;

 private:
  boost::asio::io_context io_;
  boost::asio::ip::udp::socket socket_;
  boost::asio::signal_set signals_;
  bool stop_requested_ = false;
  boost::asio::ip::udp::endpoint init_endpoint_;
  boost::asio::ip::udp::endpoint peer_;
  bool peer_known_ = false;
  std::string buffer_;
  unsigned long fast_reads_ = 0;  // datagrams read without the reactor
};

// "(init TEAM (version V))" with "(goalie)" for the goalkeeper, or "(reconnect TEAM UNUM)".
std::string initMessage(const std::string& team, double version, bool goalie);
std::string reconnectMessage(const std::string& team, int unum);

}  // namespace pg
