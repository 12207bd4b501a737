#pragma once
// What drives the cycles (spec 2.1, 2.3). The server loop offers the phases; a Timer decides when
// they run. RealTimeTimer: a step every simulator_step ms of wall time, commands executed as they
// arrive. SynchTimer: (think) -> wait for every (done) (at most 1250 ms real time) -> step at once.
#include <chrono>

namespace pg::server {

using Clock = std::chrono::steady_clock;

class CycleLoop {
 public:
  virtual ~CycleLoop() = default;
  virtual bool finished() const = 0;
  // Receives and handles datagrams until `deadline` or until `stop_early()` says so.
  virtual void poll(Clock::time_point deadline, bool stop_when_all_done) = 0;
  virtual void step() = 0;  // simulator step plus everything sent after it
  // Synch mode: sends (think) and remembers whom to wait for.
  virtual void beginThink() = 0;
  virtual bool allDone() const = 0;
  // Synch mode: the wait ran out (someone missed the cycle).
  virtual void missedCycle() = 0;
  // Synch mode: how long the think phase must last at least (pre-game pacing), from its start.
  virtual Clock::duration minimumThinkTime() const = 0;
};

class Timer {
 public:
  virtual ~Timer() = default;
  virtual void run(CycleLoop& loop) = 0;
};

class RealTimeTimer final : public Timer {
 public:
  explicit RealTimeTimer(std::chrono::milliseconds step) : step_(step) {}
  void run(CycleLoop& loop) override {
    auto next = Clock::now() + step_;
    while (!loop.finished()) {
      loop.poll(next, false);
      if (loop.finished()) break;
      if (Clock::now() >= next) {
        loop.step();
        next += step_;
        // Never try to catch up a backlog in bursts: restart the schedule after a long stall.
        if (Clock::now() > next + step_ * 5) next = Clock::now() + step_;
      }
    }
  }

 private:
  std::chrono::milliseconds step_;
};

class SynchTimer final : public Timer {
 public:
  static constexpr std::chrono::milliseconds kMaxWait{1250};
  void run(CycleLoop& loop) override {
    while (!loop.finished()) {
      loop.beginThink();
      const auto start = Clock::now();
      const auto deadline = start + kMaxWait;
      const auto earliest = start + loop.minimumThinkTime();
      while (!loop.finished() && Clock::now() < deadline && !loop.allDone()) loop.poll(deadline, true);
      if (loop.finished()) break;
      if (!loop.allDone()) loop.missedCycle();
      // Pre-game pacing: keep serving (new connections) until the minimum think time has passed.
      while (!loop.finished() && Clock::now() < earliest) loop.poll(earliest, false);
      if (loop.finished()) break;
      loop.step();
    }
  }
};

}  // namespace pg::server
