#pragma once
// One UDP socket as the server uses it: bound to a host and port (0 = a fresh ephemeral port) and
// sending texts with the terminating NUL byte every rcssserver datagram carries, either at once or
// queued and sent together with one sendmmsg() (a client's sense_body, see and think of one cycle).
// Receiving is done by DatagramPoller. A plain descriptor, not an asio socket: asio would add every
// socket to its own epoll set, and each datagram in or out would then also wake that set.
#include <sys/socket.h>
#include <sys/uio.h>

#include <boost/asio/ip/udp.hpp>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pg::server {

using UdpEndpoint = boost::asio::ip::udp::endpoint;

class UdpSocket {
 public:
  // The largest datagram read (rcssserver's MaxMesg); longer ones are truncated by the kernel.
  static constexpr std::size_t kMaxDatagram = 8192;

  static std::shared_ptr<UdpSocket> create() { return std::shared_ptr<UdpSocket>(new UdpSocket()); }
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  // Binds to host:port. Returns a readable error (e.g. "port 6000 on 127.0.0.1 is already in use").
  std::optional<std::string> bind(const std::string& host, int port);
  int localPort() const;
  // Connects the socket to its one peer (as rcssserver does with each client's socket): datagrams
  // to it then skip the kernel's route lookup, and only the peer's datagrams are received.
  void connectTo(const UdpEndpoint& peer);

  int nativeHandle() const { return fd_; }

  // Sends text + NUL; errors (client gone) are ignored as UDP has no connection to lose.
  void send(std::string_view text, const UdpEndpoint& to);
  // Queues text + NUL for `to` (a different destination flushes the queue first).
  void queue(std::string_view text, const UdpEndpoint& to);
  void flush();
  void close();
  bool isOpen() const { return fd_ >= 0; }
  // The kernel reported "port unreachable" for the connected peer (ICMP, on a send or a receive):
  // nothing listens there any more, the client process has closed its socket.
  bool peerRefused() const { return peer_refused_; }
  void notePeerRefused() { peer_refused_ = true; }

 private:
  UdpSocket() = default;

  int fd_ = -1;
  bool peer_refused_ = false;
  std::string queued_;                  // the queued datagrams back to back, each with its NUL
  std::vector<std::size_t> queued_ends_;
  UdpEndpoint queued_to_;
  std::optional<UdpEndpoint> connected_to_;
  std::vector<mmsghdr> msgs_;  // reused by flush() (no allocation per send)
  std::vector<iovec> iov_;
};

}  // namespace pg::server
