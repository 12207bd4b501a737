#include "server/net/udp_socket.h"

#include <boost/asio/buffer.hpp>
#include <boost/asio/ip/address.hpp>
#include <sys/socket.h>
#include <sys/uio.h>

namespace pg::server {

std::optional<std::string> UdpSocket::bind(const std::string& host, int port) {
  boost::system::error_code ec;
  const auto address = boost::asio::ip::make_address(host, ec);
  if (ec) return "'" + host + "' is not an IP address";
  const UdpEndpoint local(address, static_cast<unsigned short>(port));
  socket_.open(local.protocol(), ec);
  if (ec) return "cannot open a UDP socket: " + ec.message();
  socket_.bind(local, ec);
  if (ec) {
    socket_.close();
    if (ec == boost::asio::error::address_in_use)
      return "UDP port " + std::to_string(port) + " on " + host + " is already in use";
    return "cannot bind UDP port " + std::to_string(port) + " on " + host + ": " + ec.message();
  }
  // A deep receive buffer so that 22 clients' bursts are never dropped.
  socket_.set_option(boost::asio::socket_base::receive_buffer_size(1 << 20), ec);
  socket_.set_option(boost::asio::socket_base::send_buffer_size(1 << 20), ec);
  return std::nullopt;
}

int UdpSocket::localPort() const {
  boost::system::error_code ec;
  const auto ep = socket_.local_endpoint(ec);
  return ec ? 0 : ep.port();
}

void UdpSocket::send(std::string_view text, const UdpEndpoint& to) {
  if (!socket_.is_open()) return;
  flush();  // keep the order of queued datagrams
  out_.assign(text);
  out_.push_back('\0');
  boost::system::error_code ec;
  socket_.send_to(boost::asio::buffer(out_), to, 0, ec);
}

void UdpSocket::queue(std::string_view text, const UdpEndpoint& to) {
  if (!queued_ends_.empty() && to != queued_to_) flush();
  queued_to_ = to;
  queued_.append(text);
  queued_.push_back('\0');
  queued_ends_.push_back(queued_.size());
  if (queued_ends_.size() >= 64) flush();
}

void UdpSocket::flush() {
  if (queued_ends_.empty()) return;
  if (socket_.is_open()) {
    std::vector<mmsghdr> msgs(queued_ends_.size());
    std::vector<iovec> iov(queued_ends_.size());
    std::size_t begin = 0;
    for (std::size_t i = 0; i < queued_ends_.size(); ++i) {
      iov[i].iov_base = queued_.data() + begin;
      iov[i].iov_len = queued_ends_[i] - begin;
      begin = queued_ends_[i];
      msgs[i] = mmsghdr{};
      msgs[i].msg_hdr.msg_iov = &iov[i];
      msgs[i].msg_hdr.msg_iovlen = 1;
      msgs[i].msg_hdr.msg_name = queued_to_.data();
      msgs[i].msg_hdr.msg_namelen = static_cast<socklen_t>(queued_to_.size());
    }
    std::size_t sent = 0;
    while (sent < msgs.size()) {
      const int n = ::sendmmsg(socket_.native_handle(), msgs.data() + sent, static_cast<unsigned>(msgs.size() - sent), 0);
      if (n <= 0) break;  // the client is gone or the buffer is full: UDP drops, as the real server would
      sent += static_cast<std::size_t>(n);
    }
  }
  queued_.clear();
  queued_ends_.clear();
}

void UdpSocket::close() {
  boost::system::error_code ec;
  flush();
  socket_.close(ec);
}

}  // namespace pg::server
