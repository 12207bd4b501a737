#include "experiment/run/port_allocator.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>
#include <string>

namespace pg::experiment {

bool udpPortFree(int port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool free = ::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0;
  ::close(fd);
  return free;
}

PortLease::~PortLease() {
  if (owner_) owner_->release(base_);
}

PortAllocator::PortAllocator(int first_port, int last_port) : first_(first_port), last_(last_port), next_(first_port) {
  if (first_port < 1024 || last_port > 65533 || last_port - first_port < 3)
    throw std::invalid_argument("port range must lie within 1024..65535 and hold at least one triple");
}

PortLease PortAllocator::acquire() {
  const std::lock_guard lock(mutex_);
  const int span = last_ - first_ - 1;
  for (int tried = 0; tried < span; tried += 3) {
    const int base = next_;
    next_ += 3;
    if (next_ + 2 > last_) next_ = first_;
    if (leased_.count(base) || !udpPortFree(base) || !udpPortFree(base + 1) || !udpPortFree(base + 2)) continue;
    leased_.insert(base);
    return PortLease(*this, base);
  }
  throw std::runtime_error("no free UDP port triple in " + std::to_string(first_) + ".." + std::to_string(last_));
}

void PortAllocator::release(int base) {
  const std::lock_guard lock(mutex_);
  leased_.erase(base);
}

int defaultFirstPort() { return 20000 + static_cast<int>(::getpid() % 3000) * 6; }

}  // namespace pg::experiment
