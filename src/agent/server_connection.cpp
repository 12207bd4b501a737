#include "agent/server_connection.h"

#include <boost/asio/ip/address.hpp>
#include <csignal>
#include <sstream>
#include <stdexcept>

namespace pg {
namespace asio = boost::asio;
using asio::ip::udp;

namespace {
constexpr std::size_t kMaxDatagram = 8192;  // the server's MaxMesg
}

ServerConnection::ServerConnection(const std::string& host, int port, bool handle_stop_signals)
    : socket_(io_), signals_(io_) {
  boost::system::error_code ec;
  udp::resolver resolver(io_);
  const auto results = resolver.resolve(udp::v4(), host, std::to_string(port), ec);
  if (ec || results.empty()) throw std::runtime_error("cannot resolve server host '" + host + "': " + ec.message());
  init_endpoint_ = *results.begin();
  socket_.open(udp::v4(), ec);
  if (ec) throw std::runtime_error("cannot open UDP socket: " + ec.message());
  socket_.bind(udp::endpoint(udp::v4(), 0), ec);
  if (ec) throw std::runtime_error("cannot bind UDP socket: " + ec.message());
  buffer_.resize(kMaxDatagram + 1);
  // receive() first reads whatever is queued without going through the reactor (one recvfrom instead
  // of an epoll registration and wait per datagram); Asio's async reads work on it all the same.
  socket_.non_blocking(true, ec);
  if (handle_stop_signals) {
    signals_.add(SIGINT);
    signals_.add(SIGTERM);
    signals_.async_wait([this](const boost::system::error_code& error, int) {
      if (error) return;
      stop_requested_ = true;
      socket_.cancel();  // ends the receive that is waiting
    });
  }
}

bool ServerConnection::send(std::string_view message) {
  std::string datagram(message);
  datagram.push_back('\0');
  boost::system::error_code ec;
  socket_.send_to(asio::buffer(datagram), peer_known_ ? peer_ : init_endpoint_, 0, ec);
  return !ec;
}

void ServerConnection::resetPeer() { peer_known_ = false; }

std::optional<std::string> ServerConnection::receive(std::chrono::milliseconds timeout) {
  std::optional<std::string> result;
  if (stop_requested_) return result;
  udp::endpoint sender;
  const auto keep = [&](std::size_t n) {
    while (n > 0 && buffer_[n - 1] == '\0') --n;
    result.emplace(buffer_.data(), n);
    // Any first answer fixes the peer: a server on a multi-homed host may answer from another address.
    if (!peer_known_) {
      peer_ = sender;
      peer_known_ = true;
    }
  };
  // A datagram already queued is read at once, without the reactor.
  boost::system::error_code read_error;
  const std::size_t ready = socket_.receive_from(asio::buffer(buffer_.data(), kMaxDatagram), sender, 0, read_error);
  if (!read_error) {
    keep(ready);
    // Now and then let the reactor run, so that a stop signal is seen even when datagrams never stop.
    if (++fast_reads_ % 32 == 0) {
      io_.restart();
      io_.poll();
    }
    return result;
  }
  bool done = false;
  std::size_t received = 0;
  socket_.async_receive_from(asio::buffer(buffer_.data(), kMaxDatagram), sender,
                             [&](const boost::system::error_code& ec, std::size_t n) {
                               done = true;
                               if (!ec) received = n + 1;  // + 1: 0 means nothing came
                             });
  io_.restart();
  const auto until = std::chrono::steady_clock::now() + timeout;
  // run_one_until rather than run_for: the pending signal wait would keep run_for busy until the end.
  while (!done && !stop_requested_ && io_.run_one_until(until) > 0) {
  }
  if (!done) {
    // Timed out or stopped: cancel the read and let its handler run so the next call starts clean.
    socket_.cancel();
    while (!done && io_.run_one() > 0) {
    }
  }
  if (received > 0) keep(received - 1);
  return result;
}

unsigned short ServerConnection::localPort() const {
  boost::system::error_code ec;
  return socket_.local_endpoint(ec).port();
}

std::string initMessage(const std::string& team, double version, bool goalie) {
  std::ostringstream s;
  s << "(init " << team << " (version " << version << ")" << (goalie ? " (goalie)" : "") << ")";
  return s.str();
}

std::string reconnectMessage(const std::string& team, int unum) {
  return "(reconnect " + team + " " + std::to_string(unum) + ")";
}

}  // namespace pg
