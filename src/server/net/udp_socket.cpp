#include "server/net/udp_socket.h"

#include <boost/asio/buffer.hpp>
#include <boost/asio/ip/address.hpp>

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

void UdpSocket::startReceiving(Handler handler) {
  handler_ = std::move(handler);
  receiveNext();
}

void UdpSocket::receiveNext() {
  if (!socket_.is_open()) return;
  socket_.async_receive_from(boost::asio::buffer(buffer_.data(), kMaxDatagram), sender_,
                             [self = shared_from_this()](const boost::system::error_code& ec, std::size_t n) {
                               if (ec == boost::asio::error::operation_aborted || !self->socket_.is_open()) return;
                               if (!ec && self->handler_) self->handler_(self->sender_, std::string_view(self->buffer_.data(), n));
                               self->receiveNext();
                             });
}

void UdpSocket::send(std::string_view text, const UdpEndpoint& to) {
  if (!socket_.is_open()) return;
  out_.assign(text);
  out_.push_back('\0');
  boost::system::error_code ec;
  socket_.send_to(boost::asio::buffer(out_), to, 0, ec);
}

void UdpSocket::close() {
  boost::system::error_code ec;
  socket_.close(ec);  // the handler stays: close() may be called from inside it
}

}  // namespace pg::server
