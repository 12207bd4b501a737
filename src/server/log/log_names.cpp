#include "server/log/log_names.h"

namespace pg::server {

std::string teamNameScore(const GameState& game) {
  // rcssserver adds "_PENALTIES[w]" per team after a drawn game in which both teams took penalties
  // ('w' marks the winner of pen_random_winner's coin toss).
  const auto taken = [&](std::size_t s) { return game.penalty_score[s] + game.penalty_miss[s]; };
  const bool penalties = game.score[0] == game.score[1] && taken(0) > 0 && taken(1) > 0;
  std::string out;
  for (int side = 0; side < 2; ++side) {
    if (side == 1) out += "-vs-";
    const std::string& name = game.team_names[static_cast<std::size_t>(side)];
    if (name.empty()) {
      out += "null";
    } else {
      out += name;
      out += '_';
      out += std::to_string(game.score[static_cast<std::size_t>(side)]);
      if (penalties) {
        out += '_';
        out += std::to_string(game.penalty_score[static_cast<std::size_t>(side)]);
        if (game.penalty_winner && sideIndex(*game.penalty_winner) == side) out += 'w';
      }
    }
  }
  return out;
}

std::string withSlash(const std::string& dir) {
  if (dir.empty()) return "./";
  return dir.back() == '/' ? dir : dir + '/';
}

std::string formatLocalTime(const std::string& format, std::time_t when) {
  std::tm local{};
  localtime_r(&when, &local);
  char buf[128];
  // The format is a server parameter (log_date_format), so it cannot be a literal.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
  const std::size_t n = std::strftime(buf, sizeof buf, format.c_str(), &local);
#pragma GCC diagnostic pop
  return std::string(buf, n);
}

std::string LogNaming::runningPath() const {
  return withSlash(dir) + (fixed ? fixed_name : std::string("incomplete")) + suffix;
}

std::string LogNaming::finalPath(const GameState& game, std::time_t start) const {
  if (fixed) return runningPath();
  return withSlash(dir) + (dated ? formatLocalTime(date_format, start) : std::string()) + teamNameScore(game) + suffix;
}

}  // namespace pg::server
