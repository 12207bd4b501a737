#include "experiment/run/game_slots.h"

#include <algorithm>

#include "experiment/run/game_runner.h"

namespace pg::experiment {

GameSlots::GameSlots(int count) : free_(std::max(1, count)) {}

std::optional<GameSlots::Lease> GameSlots::acquire(const std::function<bool()>& should_stop) {
  std::unique_lock lock(mutex_);
  while (free_ == 0) {
    if (should_stop && should_stop()) return std::nullopt;
    freed_.wait_for(lock, std::chrono::milliseconds(100));
  }
  if (should_stop && should_stop()) return std::nullopt;
  --free_;
  return std::optional<Lease>(std::in_place, *this);
}

int GameSlots::freeSlots() {
  const std::lock_guard lock(mutex_);
  return free_;
}

void GameSlots::release() {
  {
    const std::lock_guard lock(mutex_);
    ++free_;
  }
  freed_.notify_one();
}

std::optional<GameSlots::Lease> holdSlot(GameSlots* slots, const std::function<bool()>& should_stop) {
  if (!slots) return std::nullopt;
  auto lease = slots->acquire(should_stop);
  if (!lease) throw GameInterrupted("interrupted");
  return lease;
}

}  // namespace pg::experiment
