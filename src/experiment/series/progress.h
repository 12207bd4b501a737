#pragma once
// The one progress line printed per finished game of a long command.
#include <chrono>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>

#include "experiment/results/game_record.h"

namespace pg::experiment {

// "mm:ss" (minutes keep counting past 59); negative durations print as 00:00.
std::string formatMinutesSeconds(double seconds);

// "game k of N: LEFT a - b RIGHT, elapsed mm:ss, left ~mm:ss"
std::string progressLine(const GameRecord& record, int total_games, double elapsed_seconds,
                         double remaining_seconds);

class Progress {
 public:
  // `already_done` games of `total_games` were finished by an earlier run; the estimate of the time
  // left uses the games of this run only. Thread-safe.
  Progress(int total_games, int already_done, std::ostream& out);
  void gameFinished(const GameRecord& record);
  // Any other line of the series (a failed game...), written under the same lock.
  void note(const std::string& line);

 private:
  using Clock = std::chrono::steady_clock;
  int total_;
  int done_;
  int done_here_ = 0;
  Clock::time_point started_ = Clock::now();
  std::ostream& out_;
  std::mutex mutex_;
};

}  // namespace pg::experiment
