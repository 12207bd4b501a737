#include "agent/server_connection.h"

#include <netdb.h>
#include <poll.h>
#include <pthread.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace pg {
namespace {

constexpr std::size_t kMaxDatagram = 8192;  // the server's MaxMesg
constexpr std::size_t kSlot = kMaxDatagram + 1;

sockaddr_in resolve(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const int rc = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
  if (rc != 0 || found == nullptr)
    throw std::runtime_error("cannot resolve server host '" + host + "': " + ::gai_strerror(rc));
  sockaddr_in address{};
  std::memcpy(&address, found->ai_addr, sizeof address);
  ::freeaddrinfo(found);
  return address;
}

std::string systemError(const char* what) { return std::string(what) + ": " + std::strerror(errno); }

}  // namespace

ServerConnection::ServerConnection(const std::string& host, int port, bool handle_stop_signals)
    : init_endpoint_(resolve(host, port)), in_(kBatch * kSlot) {
  socket_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (socket_ < 0) throw std::runtime_error(systemError("cannot open UDP socket"));
  sockaddr_in any{};
  any.sin_family = AF_INET;
  any.sin_addr.s_addr = htonl(INADDR_ANY);
  any.sin_port = 0;
  if (::bind(socket_, reinterpret_cast<const sockaddr*>(&any), sizeof any) != 0) {
    const std::string message = systemError("cannot bind UDP socket");
    ::close(socket_);
    throw std::runtime_error(message);
  }
  out_.reserve(kMaxDatagram + 1);
  if (handle_stop_signals) {
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    ::pthread_sigmask(SIG_BLOCK, &stop, &old_mask_);
    signal_fd_ = ::signalfd(-1, &stop, SFD_NONBLOCK | SFD_CLOEXEC);
    if (signal_fd_ < 0) {
      const std::string message = systemError("cannot watch stop signals");
      ::pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
      ::close(socket_);
      throw std::runtime_error(message);
    }
  }
}

ServerConnection::~ServerConnection() {
  ::close(socket_);
  if (signal_fd_ >= 0) {
    // A stop signal read here has done its job; one still pending would otherwise kill us on unblock.
    takeStopSignals();
    ::close(signal_fd_);
    ::pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
  }
}

bool ServerConnection::send(std::string_view message) {
  out_.assign(message);
  out_.push_back('\0');
  const sockaddr_in& to = peer_known_ ? peer_ : init_endpoint_;
  const ssize_t sent =
      ::sendto(socket_, out_.data(), out_.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  return sent == static_cast<ssize_t>(out_.size());
}

void ServerConnection::resetPeer() { peer_known_ = false; }

std::optional<std::string_view> ServerConnection::receive(std::chrono::milliseconds timeout) {
  if (stop_requested_) return std::nullopt;
  if (batch_next_ >= batch_size_) {
    // Poll first: in synch mode the queue is empty after a think, and a poll that finds data
    // returns at once, so this costs one call more only when datagrams were already waiting.
    // The clock is read again only when a wait ends without a datagram (timed out, interrupted by
    // EINTR, or readable with nothing to read), to wait for the rest of the time: once a cycle saved.
    const auto until = std::chrono::steady_clock::now() + timeout;
    auto left = std::max(timeout, std::chrono::milliseconds(0));
    while (true) {
      if (wait(left)) {
        if (readBatch()) break;
      } else if (stop_requested_) {
        return std::nullopt;
      }
      left = std::chrono::ceil<std::chrono::milliseconds>(until - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
    }
  }
  const std::size_t i = batch_next_++;
  const char* text = in_.data() + i * kSlot;
  std::size_t n = lengths_[i];
  while (n > 0 && text[n - 1] == '\0') --n;
  // Any first answer fixes the peer: a server on a multi-homed host may answer from another address.
  if (!peer_known_) {
    peer_ = senders_[i];
    peer_known_ = true;
  }
  return std::string_view(text, n);
}

bool ServerConnection::wait(std::chrono::milliseconds timeout) {
  std::array<pollfd, 2> fds{};
  fds[0] = {socket_, POLLIN, 0};
  fds[1] = {signal_fd_, POLLIN, 0};
  const nfds_t count = signal_fd_ >= 0 ? 2 : 1;
  const int ready = ::poll(fds.data(), count, static_cast<int>(timeout.count()));
  if (ready <= 0) return false;
  if (count == 2 && (fds[1].revents & POLLIN)) {
    takeStopSignals();
    stop_requested_ = true;
    return false;
  }
  return (fds[0].revents & (POLLIN | POLLERR)) != 0;
}

bool ServerConnection::readBatch() {
  std::array<mmsghdr, kBatch> headers{};
  std::array<iovec, kBatch> slots{};
  for (std::size_t i = 0; i < kBatch; ++i) {
    slots[i] = {in_.data() + i * kSlot, kMaxDatagram};
    headers[i].msg_hdr.msg_iov = &slots[i];
    headers[i].msg_hdr.msg_iovlen = 1;
    headers[i].msg_hdr.msg_name = &senders_[i];
    headers[i].msg_hdr.msg_namelen = sizeof senders_[i];
  }
  const int got = ::recvmmsg(socket_, headers.data(), kBatch, MSG_DONTWAIT, nullptr);
  batch_next_ = 0;
  batch_size_ = got > 0 ? static_cast<std::size_t>(got) : 0;
  for (std::size_t i = 0; i < batch_size_; ++i) lengths_[i] = headers[i].msg_len;
  return batch_size_ > 0;
}

void ServerConnection::takeStopSignals() {
  signalfd_siginfo info;
  while (::read(signal_fd_, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
  }
}

unsigned short ServerConnection::localPort() const {
  sockaddr_in local{};
  socklen_t size = sizeof local;
  if (::getsockname(socket_, reinterpret_cast<sockaddr*>(&local), &size) != 0) return 0;
  return ntohs(local.sin_port);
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
