#pragma once
// A minimal blocking UDP client in the style of an rcssserver client: it sends its first datagram to
// the server's well-known port and then talks to whatever port the reply came from. Used by the
// protocol tests and the benchmark (scripted players); plain POSIX sockets so that many clients can
// share one poll() loop.
#include <chrono>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pg::server {

class UdpClient {
 public:
  UdpClient();
  ~UdpClient();
  UdpClient(const UdpClient&) = delete;
  UdpClient& operator=(const UdpClient&) = delete;

  bool ok() const { return fd_ >= 0; }
  int fd() const { return fd_; }

  // Sends text (+ NUL unless `terminate` is false) to 127.0.0.1:port.
  void sendTo(std::string_view text, int port, bool terminate = true);
  // Sends to the port the last reply came from (the client's own server socket).
  void send(std::string_view text, bool terminate = true);
  // Connects the socket to its server socket (after the init reply): sends then skip the route
  // lookup, and only that socket's datagrams are received. For clients that talk to nothing else.
  void connectToServer();

  // Next datagram without its trailing NUL, or nullopt after `timeout`. Records the source port.
  std::optional<std::string> receive(std::chrono::milliseconds timeout);
  // Same without waiting (the socket must be readable, e.g. after poll()).
  std::optional<std::string> receiveNow();
  // Every datagram already queued (one recvmmsg), appended to `out`; returns how many.
  int receiveQueued(std::vector<std::string>& out);
  int lastSourcePort() const { return last_source_port_; }
  int serverPort() const { return server_port_; }
  void setServerPort(int port) { server_port_ = port; }

 private:
  int fd_ = -1;
  int server_port_ = 0;
  int last_source_port_ = 0;
  bool connected_ = false;
  std::string out_;
  char buffer_[9000];
};

}  // namespace pg::server
