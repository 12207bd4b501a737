#pragma once
// rcssserver's log file naming (spec 10.1): while running `incomplete.rcg` / `incomplete.rcl` in the
// log directory (or the fixed name when *_log_fixed is on); at the end the file is renamed to
// [DATE]LEFT_SL-vs-RIGHT_SR with DATE from log_date_format when *_log_dated is on. A missing team is
// `null`.
#include <ctime>
#include <string>

#include "server/core/world_state.h"

namespace pg::server {

// "LEFT_SL-vs-RIGHT_SR" from the team names and scores.
std::string teamNameScore(const GameState& game);

// dir with exactly one trailing '/'.
std::string withSlash(const std::string& dir);

// strftime of `format` at `when` (local time, as the real server does).
std::string formatLocalTime(const std::string& format, std::time_t when);

struct LogNaming {
  std::string dir;
  bool fixed = false;
  std::string fixed_name;
  bool dated = true;
  std::string date_format;
  std::string suffix;  // ".rcg" / ".rcl"

  std::string runningPath() const;  // where the file is written while the game runs
  // The final path, or the running path for a fixed name (never renamed).
  std::string finalPath(const GameState& game, std::time_t start) const;
};

}  // namespace pg::server
