#pragma once
// A fixed number of game slots shared by series that play at the same time (table1 plays its
// evaluations beside its learning games). Each game holds a slot while it runs, so no more than
// `count` games ever run at once, and a slot one series frees is taken at once by another.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>

namespace pg::experiment {

class GameSlots {
 public:
  explicit GameSlots(int count);

  class Lease {
   public:
    explicit Lease(GameSlots& owner) : owner_(&owner) {}
    Lease(Lease&& other) noexcept : owner_(other.owner_) { other.owner_ = nullptr; }
    Lease& operator=(Lease&&) = delete;
    Lease(const Lease&) = delete;
    ~Lease() {
      if (owner_) owner_->release();
    }

   private:
    GameSlots* owner_;
  };

  // Waits for a free slot; none when should_stop() turned true first (it is asked every 100 ms).
  std::optional<Lease> acquire(const std::function<bool()>& should_stop);
  int freeSlots();

 private:
  void release();

  std::mutex mutex_;
  std::condition_variable freed_;
  int free_;
};

// Holds a slot of `slots` for the lifetime of the returned lease when slots is set; with no slots
// (a series on its own) nothing is waited for. Throws GameInterrupted when stopped while waiting.
std::optional<GameSlots::Lease> holdSlot(GameSlots* slots, const std::function<bool()>& should_stop);

}  // namespace pg::experiment
