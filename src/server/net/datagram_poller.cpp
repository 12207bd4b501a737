#include "server/net/datagram_poller.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/epoll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

namespace pg::server {

DatagramPoller::DatagramPoller()
    : epoll_fd_(::epoll_create1(EPOLL_CLOEXEC)), wake_fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {
  buffers_.resize(static_cast<std::size_t>(kBatch) * (UdpSocket::kMaxDatagram + 1));
  epoll_event ev{};
  ev.events = EPOLLIN;
  ev.data.ptr = nullptr;  // the wake-up descriptor
  ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, wake_fd_, &ev);
}

DatagramPoller::~DatagramPoller() {
  if (wake_fd_ >= 0) ::close(wake_fd_);
  if (epoll_fd_ >= 0) ::close(epoll_fd_);
}

void DatagramPoller::add(std::shared_ptr<UdpSocket> socket, Handler handler) {
  auto e = std::make_shared<Entry>();
  e->socket = std::move(socket);
  e->handler = std::move(handler);
  epoll_event ev{};
  ev.events = EPOLLIN;
  ev.data.ptr = e.get();
  ::epoll_ctl(epoll_fd_, EPOLL_CTL_ADD, e->socket->nativeHandle(), &ev);
  entries_.push_back(std::move(e));
}

void DatagramPoller::remove(const UdpSocket* socket) {
  for (auto& e : entries_) {
    if (e->socket.get() != socket || e->removed) continue;
    e->removed = true;
    ::epoll_ctl(epoll_fd_, EPOLL_CTL_DEL, e->socket->nativeHandle(), nullptr);
  }
}

void DatagramPoller::wake() {
  const std::uint64_t one = 1;
  if (wake_fd_ >= 0) [[maybe_unused]] auto n = ::write(wake_fd_, &one, sizeof one);
}

int DatagramPoller::drain(Entry& entry) {
  const int fd = entry.socket->nativeHandle();
  mmsghdr msgs[kBatch];
  iovec iov[kBatch];
  sockaddr_in from[kBatch];
  for (int i = 0; i < kBatch; ++i) {
    iov[i].iov_base = buffers_.data() + static_cast<std::size_t>(i) * (UdpSocket::kMaxDatagram + 1);
    iov[i].iov_len = UdpSocket::kMaxDatagram;
    msgs[i] = mmsghdr{};
    msgs[i].msg_hdr.msg_iov = &iov[i];
    msgs[i].msg_hdr.msg_iovlen = 1;
    msgs[i].msg_hdr.msg_name = &from[i];
    msgs[i].msg_hdr.msg_namelen = sizeof from[i];
  }
  const int n = ::recvmmsg(fd, msgs, kBatch, MSG_DONTWAIT, nullptr);
  if (n < 0 && errno == ECONNREFUSED) entry.socket->notePeerRefused();
  if (n <= 0) return 0;
  for (int i = 0; i < n && !entry.removed; ++i) {
    const UdpEndpoint sender(boost::asio::ip::address_v4(ntohl(from[i].sin_addr.s_addr)), ntohs(from[i].sin_port));
    entry.handler(sender, std::string_view(static_cast<const char*>(iov[i].iov_base), msgs[i].msg_len));
  }
  return n;
}

int DatagramPoller::waitAndDispatch(Clock::time_point deadline, std::chrono::milliseconds max_block) {
  // Entries removed during the last dispatch are no longer referenced by epoll: release them now.
  std::erase_if(entries_, [](const auto& e) { return e->removed; });
  const auto now = Clock::now();
  long timeout_ms = 0;
  if (deadline > now) {
    const auto left = std::chrono::ceil<std::chrono::milliseconds>(deadline - now);
    timeout_ms = std::min<long>(left.count(), max_block.count());
  }
  epoll_event events[64];
  const int ready = ::epoll_wait(epoll_fd_, events, 64, static_cast<int>(timeout_ms));
  if (ready <= 0) return 0;
  int handled = 0;
  for (int i = 0; i < ready; ++i) {
    auto* entry = static_cast<Entry*>(events[i].data.ptr);
    if (entry == nullptr) {
      std::uint64_t v = 0;
      [[maybe_unused]] auto n = ::read(wake_fd_, &v, sizeof v);
      continue;
    }
    // A handler may remove this or another entry (bye, reconnect): removed entries stay alive
    // until the next call, so the pointer is valid; their remaining datagrams are dropped.
    if (!entry->removed) handled += drain(*entry);
  }
  return handled;
}

}  // namespace pg::server
