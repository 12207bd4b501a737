#include "server/net/udp_socket.h"

#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <boost/asio/ip/address.hpp>
#include <cstring>

#include <cerrno>

namespace pg::server {

UdpSocket::~UdpSocket() { close(); }

std::optional<std::string> UdpSocket::bind(const std::string& host, int port) {
  boost::system::error_code ec;
  const auto address = boost::asio::ip::make_address(host, ec);
  if (ec) return "'" + host + "' is not an IP address";
  const UdpEndpoint local(address, static_cast<unsigned short>(port));
  close();
  fd_ = ::socket(local.protocol().family(), SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) return std::string("cannot open a UDP socket: ") + std::strerror(errno);
  if (::bind(fd_, local.data(), static_cast<socklen_t>(local.size())) != 0) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    if (error == EADDRINUSE) return "UDP port " + std::to_string(port) + " on " + host + " is already in use";
    return "cannot bind UDP port " + std::to_string(port) + " on " + host + ": " + std::strerror(error);
  }
  // A deep receive buffer so that 22 clients' bursts are never dropped.
  const int size = 1 << 20;
  ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &size, sizeof size);
  ::setsockopt(fd_, SOL_SOCKET, SO_SNDBUF, &size, sizeof size);
  return std::nullopt;
}

int UdpSocket::localPort() const {
  sockaddr_storage local{};
  socklen_t len = sizeof local;
  if (fd_ < 0 || ::getsockname(fd_, reinterpret_cast<sockaddr*>(&local), &len) != 0) return 0;
  if (local.ss_family == AF_INET) return ntohs(reinterpret_cast<const sockaddr_in&>(local).sin_port);
  if (local.ss_family == AF_INET6) return ntohs(reinterpret_cast<const sockaddr_in6&>(local).sin6_port);
  return 0;
}

void UdpSocket::connectTo(const UdpEndpoint& peer) {
  if (fd_ >= 0 && ::connect(fd_, peer.data(), static_cast<socklen_t>(peer.size())) == 0) connected_to_ = peer;
}

void UdpSocket::send(std::string_view text, const UdpEndpoint& to) {
  queue(text, to);
  flush();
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
  if (fd_ >= 0) {
    const std::size_t count = queued_ends_.size();
    msgs_.resize(count);
    iov_.resize(count);
    // A connected socket sends to its peer without an address (and so without a route lookup).
    const bool to_peer = connected_to_ && *connected_to_ == queued_to_;
    std::size_t begin = 0;
    for (std::size_t i = 0; i < count; ++i) {
      iov_[i].iov_base = queued_.data() + begin;
      iov_[i].iov_len = queued_ends_[i] - begin;
      begin = queued_ends_[i];
      msgs_[i] = mmsghdr{};
      msgs_[i].msg_hdr.msg_iov = &iov_[i];
      msgs_[i].msg_hdr.msg_iovlen = 1;
      msgs_[i].msg_hdr.msg_name = to_peer ? nullptr : queued_to_.data();
      msgs_[i].msg_hdr.msg_namelen = to_peer ? 0 : static_cast<socklen_t>(queued_to_.size());
    }
    std::size_t sent = 0;
    bool retried = false;
    while (sent < count) {
      const int n = ::sendmmsg(fd_, msgs_.data() + sent, static_cast<unsigned>(count - sent), 0);
      if (n > 0) {
        sent += static_cast<std::size_t>(n);
        continue;
      }
      // A connected socket reports an earlier ICMP "port unreachable" once, on the next send: that
      // error belongs to an old datagram, so this batch is tried once more.
      if (n < 0 && errno == ECONNREFUSED && !retried) {
        retried = true;
        if (connected_to_) peer_refused_ = true;
        continue;
      }
      break;  // the client is gone or the buffer is full: UDP drops, as the real server would
    }
  }
  queued_.clear();
  queued_ends_.clear();
}

void UdpSocket::close() {
  if (fd_ < 0) return;
  flush();
  ::close(fd_);
  fd_ = -1;
}

}  // namespace pg::server
