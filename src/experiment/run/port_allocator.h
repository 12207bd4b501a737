#pragma once
// Free UDP port triples (player, coach, online coach port) for concurrent games on one machine.
#include <mutex>
#include <set>

namespace pg::experiment {

bool udpPortFree(int port);  // true when 127.0.0.1:port can be bound right now

class PortAllocator;

// A reserved triple; given back when destroyed.
class PortLease {
 public:
  PortLease(PortAllocator& owner, int base) : owner_(&owner), base_(base) {}
  ~PortLease();
  PortLease(PortLease&& other) noexcept : owner_(other.owner_), base_(other.base_) { other.owner_ = nullptr; }
  PortLease(const PortLease&) = delete;
  PortLease& operator=(const PortLease&) = delete;
  PortLease& operator=(PortLease&&) = delete;
  int playerPort() const { return base_; }
  int coachPort() const { return base_ + 1; }
  int onlineCoachPort() const { return base_ + 2; }

 private:
  PortAllocator* owner_;
  int base_;
};

class PortAllocator {
 public:
  // Searches from `first_port` upwards (wrapping inside [first_port, last_port]).
  PortAllocator(int first_port, int last_port);
  // Throws std::runtime_error when no free triple exists in the range.
  PortLease acquire();

 private:
  friend class PortLease;
  void release(int base);

  int first_;
  int last_;
  int next_;
  std::set<int> leased_;
  std::mutex mutex_;
};

// A search start that differs between processes, so that two experiments started together rarely
// probe the same ports.
int defaultFirstPort();

}  // namespace pg::experiment
