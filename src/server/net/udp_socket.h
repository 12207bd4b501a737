#pragma once
// One UDP socket on an asio io_context, as the server uses it: bound to a host and port (0 = a fresh
// ephemeral port) and sending texts with the terminating NUL byte every rcssserver datagram carries,
// either at once or queued and sent together with one sendmmsg() (a client's sense_body, see and
// think of one cycle). Receiving is done by DatagramPoller.
#include <sys/socket.h>
#include <sys/uio.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pg::server {

using UdpEndpoint = boost::asio::ip::udp::endpoint;

class UdpSocket : public std::enable_shared_from_this<UdpSocket> {
 public:
  // The largest datagram read (rcssserver's MaxMesg); longer ones are truncated by the kernel.
  static constexpr std::size_t kMaxDatagram = 8192;
  using Handler = std::function<void(const UdpEndpoint& from, std::string_view bytes)>;

  static std::shared_ptr<UdpSocket> create(boost::asio::io_context& io) {
    return std::shared_ptr<UdpSocket>(new UdpSocket(io));
  }

  // Binds to host:port. Returns a readable error (e.g. "port 6000 on 127.0.0.1 is already in use").
  std::optional<std::string> bind(const std::string& host, int port);
  int localPort() const;
  // Connects the socket to its one peer (as rcssserver does with each client's socket): datagrams
  // to it then skip the kernel's route lookup, and only the peer's datagrams are received.
  void connectTo(const UdpEndpoint& peer);

  int nativeHandle() { return socket_.native_handle(); }

  // Sends text + NUL; errors (client gone) are ignored as UDP has no connection to lose.
  void send(std::string_view text, const UdpEndpoint& to);
  // Queues text + NUL for `to` (a different destination flushes the queue first).
  void queue(std::string_view text, const UdpEndpoint& to);
  void flush();
  void close();
  bool isOpen() const { return socket_.is_open(); }

 private:
  explicit UdpSocket(boost::asio::io_context& io) : socket_(io) {}

  boost::asio::ip::udp::socket socket_;
  std::string queued_;                  // the queued datagrams back to back, each with its NUL
  std::vector<std::size_t> queued_ends_;
  UdpEndpoint queued_to_;
  std::optional<UdpEndpoint> connected_to_;
  std::vector<mmsghdr> msgs_;  // reused by flush() (no allocation per send)
  std::vector<iovec> iov_;
};

}  // namespace pg::server
