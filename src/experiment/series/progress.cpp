#include "experiment/series/progress.h"

#include <cmath>
#include <cstdio>

namespace pg::experiment {

std::string formatMinutesSeconds(double seconds) {
  const long total = seconds > 0.0 ? std::lround(seconds) : 0;
  char text[32];
  std::snprintf(text, sizeof text, "%02ld:%02ld", total / 60, total % 60);
  return text;
}

std::string progressLine(const GameRecord& r, int total_games, double elapsed_seconds, double remaining_seconds) {
  return "game " + std::to_string(r.game) + " of " + std::to_string(total_games) + ": " + r.left_team + " " +
         std::to_string(r.left_score) + " - " + std::to_string(r.right_score) + " " + r.right_team +
         ", elapsed " + formatMinutesSeconds(elapsed_seconds) + ", left ~" + formatMinutesSeconds(remaining_seconds);
}

Progress::Progress(int total_games, int already_done, std::ostream& out)
    : total_(total_games), done_(already_done), out_(out) {}

void Progress::gameFinished(const GameRecord& record) {
  const std::lock_guard lock(mutex_);
  ++done_;
  ++done_here_;
  const double elapsed = std::chrono::duration<double>(Clock::now() - started_).count();
  // Wall time per game of this run already reflects how many games run at once.
  const double remaining = elapsed / done_here_ * std::max(0, total_ - done_);
  out_ << progressLine(record, total_, elapsed, remaining) << std::endl;
}

void Progress::note(const std::string& line) {
  const std::lock_guard lock(mutex_);
  out_ << line << std::endl;
}

}  // namespace pg::experiment
