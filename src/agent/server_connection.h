#pragma once
// The UDP link to the server. The first datagram goes to the well-known player port; the server then
// answers from a port of its own for this client, and every later datagram goes there. Every datagram
// we send ends in one NUL byte, as the protocol asks.
//
// Plain POSIX sockets, tuned for 22 players sharing two cores with the server: a wait is one poll(),
// after which one recvmmsg() takes every datagram already queued (a synch-mode cycle's sense_body,
// see, hears and think usually arrive together), and a send is one sendto() from a reused buffer.
#include <netinet/in.h>

#include <array>
#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <signal.h>

namespace pg {

class ServerConnection {
 public:
  // Resolves host:port; throws std::runtime_error with a clear message when that fails.
  // With `handle_stop_signals`, SIGINT and SIGTERM end a waiting receive() and set stopRequested(),
  // so the player can say bye and save before it exits. The signals are blocked and read from a
  // signalfd inside the same poll() that waits for the server (no handler, no thread); this relies on
  // the process having one thread, as the player has.
  ServerConnection(const std::string& host, int port, bool handle_stop_signals = false);
  ~ServerConnection();
  ServerConnection(const ServerConnection&) = delete;
  ServerConnection& operator=(const ServerConnection&) = delete;

  // Sends to the server's per-client port once known, to the well-known port before.
  bool send(std::string_view message);
  // Forget the per-client port (before sending init/reconnect again).
  void resetPeer();

  // The next datagram, waiting up to `timeout` when none is queued. The NUL terminator is stripped.
  // The text stays valid until the next receive(). The first datagram from the server fixes the
  // per-client port.
  std::optional<std::string_view> receive(std::chrono::milliseconds timeout);

  bool stopRequested() const { return stop_requested_; }
  bool peerKnown() const { return peer_known_; }
  unsigned short peerPort() const { return ntohs(peer_.sin_port); }
  unsigned short localPort() const;

 private:
  static constexpr std::size_t kBatch = 8;  // datagrams taken per recvmmsg

  bool wait(std::chrono::milliseconds timeout);  // true when the socket became readable
  bool readBatch();                              // true when at least one datagram was taken
  void takeStopSignals();

  int socket_ = -1;
  int signal_fd_ = -1;
  sigset_t old_mask_{};
  bool stop_requested_ = false;
  sockaddr_in init_endpoint_{};
  sockaddr_in peer_{};
  bool peer_known_ = false;
  std::string out_;  // the datagram being sent, reused
  std::vector<char> in_;  // kBatch receive buffers back to back
  std::array<sockaddr_in, kBatch> senders_{};
  std::array<std::size_t, kBatch> lengths_{};
  std::size_t batch_size_ = 0;  // datagrams in the current batch
  std::size_t batch_next_ = 0;  // the next one to hand out
};

// "(init TEAM (version V))" with "(goalie)" for the goalkeeper, or "(reconnect TEAM UNUM)".
std::string initMessage(const std::string& team, double version, bool goalie);
std::string reconnectMessage(const std::string& team, int unum);

}  // namespace pg
