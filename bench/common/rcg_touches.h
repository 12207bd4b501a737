#pragma once
// What the players did to the ball in a game log, read from the player state bits of its show records
// (the step that led to each record): every kick, tackle and catch, in order. Shared by the game tools
// (bench/team/game_stats, bench/reference/reference_stats) so that they count the same events.
#include <cstddef>
#include <string>
#include <vector>

#include "server/log/rcg_reader.h"

namespace pg::bench {

struct Touch {
  int time = 0;
  std::size_t show = 0;  // index into RcgLog::shows
  int side = 0;          // 0 left, 1 right
  int unum = 0;
  bool kick = false, tackle = false, caught = false;
  double bvx = 0, bvy = 0, bx = 0, by = 0;  // the ball after the step
};

// Every kick that took place (the kick bit without the kick fault bit), successful tackle (the tackle
// bit without the tackle fault bit, counted in the step that set it: rcssserver keeps the bits while
// the tackle lasts) and successful catch (the catch bit without the catch fault bit).
std::vector<Touch> touchesOf(const pg::server::RcgLog& log);

// The play mode in force at each show record (the last playmode record before it in the file;
// "before_kick_off" before the first one). Parallel to log.shows.
std::vector<std::string> modeAtShows(const pg::server::RcgLog& log);

}  // namespace pg::bench
