#pragma once
// Waits on many UDP sockets at once and hands every arrived datagram to its socket's handler.
// One epoll_wait() per wake-up and one recvmmsg() per ready socket keep the system calls per cycle low
// (the synch-mode loop is bound by them), instead of one readiness round trip per datagram.
#include <chrono>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

#include "server/net/udp_socket.h"

namespace pg::server {

class DatagramPoller {
 public:
  using Handler = std::function<void(const UdpEndpoint& from, std::string_view bytes)>;
  using Clock = std::chrono::steady_clock;

  DatagramPoller();
  ~DatagramPoller();
  DatagramPoller(const DatagramPoller&) = delete;
  DatagramPoller& operator=(const DatagramPoller&) = delete;

  void add(std::shared_ptr<UdpSocket> socket, Handler handler);
  void remove(const UdpSocket* socket);  // safe from inside a handler

  // Blocks until datagrams arrive, wake() is called or `deadline` passes (at most `max_block`), then
  // dispatches everything that is ready. Returns the number of datagrams handled.
  int waitAndDispatch(Clock::time_point deadline, std::chrono::milliseconds max_block);
  // Thread-safe: makes a blocked waitAndDispatch return.
  void wake();

 private:
  struct Entry {
    std::shared_ptr<UdpSocket> socket;
    Handler handler;
    bool removed = false;
  };
  int drain(Entry& entry);

  std::vector<std::shared_ptr<Entry>> entries_;
  int epoll_fd_ = -1;
  int wake_fd_ = -1;
  static constexpr int kBatch = 32;
  std::vector<char> buffers_;
};

}  // namespace pg::server
