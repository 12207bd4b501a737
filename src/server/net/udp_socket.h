#pragma once
// One UDP socket on an asio io_context, as the server uses it: bound to a host and port (0 = a fresh
// ephemeral port), receiving datagrams asynchronously into a fixed buffer, and sending texts with
// the terminating NUL byte every rcssserver datagram carries.
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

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

  // Calls `handler` for every datagram until close().
  void startReceiving(Handler handler);
  // Sends text + NUL; errors (client gone) are ignored as UDP has no connection to lose.
  void send(std::string_view text, const UdpEndpoint& to);
  void close();
  bool isOpen() const { return socket_.is_open(); }

 private:
  explicit UdpSocket(boost::asio::io_context& io) : socket_(io) {}
  void receiveNext();

  boost::asio::ip::udp::socket socket_;
  Handler handler_;
  UdpEndpoint sender_;
  std::array<char, kMaxDatagram + 1> buffer_{};
  std::string out_;
};

}  // namespace pg::server
