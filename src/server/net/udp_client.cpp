#include "server/net/udp_client.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <string>

namespace pg::server {

UdpClient::UdpClient() {
  fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd_ < 0) return;
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  local.sin_port = 0;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
    ::close(fd_);
    fd_ = -1;
  }
}

UdpClient::~UdpClient() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpClient::sendTo(std::string_view text, int port, bool terminate) {
  if (fd_ < 0) return;
  std::string out(text);
  if (terminate) out.push_back('\0');
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  ::sendto(fd_, out.data(), out.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to);
}

void UdpClient::send(std::string_view text, bool terminate) {
  if (!connected_) return sendTo(text, server_port_, terminate);
  out_.assign(text);
  if (terminate) out_.push_back('\0');
  ::send(fd_, out_.data(), out_.size(), 0);
}

void UdpClient::connectToServer() {
  if (fd_ < 0 || server_port_ == 0) return;
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  to.sin_port = htons(static_cast<std::uint16_t>(server_port_));
  connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&to), sizeof to) == 0;
}

std::optional<std::string> UdpClient::receive(std::chrono::milliseconds timeout) {
  if (fd_ < 0) return std::nullopt;
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return std::nullopt;
  return receiveNow();
}

std::optional<std::string> UdpClient::receiveNow() {
  sockaddr_in from{};
  socklen_t len = sizeof from;
  const ssize_t n = ::recvfrom(fd_, buffer_, sizeof buffer_, MSG_DONTWAIT, reinterpret_cast<sockaddr*>(&from), &len);
  if (n < 0) return std::nullopt;
  last_source_port_ = ntohs(from.sin_port);
  if (server_port_ == 0) server_port_ = last_source_port_;  // the first reply names our server socket
  std::size_t size = static_cast<std::size_t>(n);
  while (size > 0 && buffer_[size - 1] == '\0') --size;
  return std::string(buffer_, size);
}

int UdpClient::receiveQueued(std::vector<std::string>& out) {
  constexpr int kBatch = 16;
  static thread_local std::vector<char> storage(kBatch * 9000);
  mmsghdr msgs[kBatch];
  iovec iov[kBatch];
  sockaddr_in from[kBatch];
  for (int i = 0; i < kBatch; ++i) {
    iov[i] = {storage.data() + i * 9000, 9000};
    msgs[i] = mmsghdr{};
    msgs[i].msg_hdr.msg_iov = &iov[i];
    msgs[i].msg_hdr.msg_iovlen = 1;
    msgs[i].msg_hdr.msg_name = &from[i];
    msgs[i].msg_hdr.msg_namelen = sizeof from[i];
  }
  const int n = ::recvmmsg(fd_, msgs, kBatch, MSG_DONTWAIT, nullptr);
  if (n <= 0) return 0;
  for (int i = 0; i < n; ++i) {
    last_source_port_ = ntohs(from[i].sin_port);
    if (server_port_ == 0) server_port_ = last_source_port_;
    std::size_t size = msgs[i].msg_len;
    const char* data = static_cast<const char*>(iov[i].iov_base);
    while (size > 0 && data[size - 1] == '\0') --size;
    out.emplace_back(data, size);
  }
  return n;
}

}  // namespace pg::server
