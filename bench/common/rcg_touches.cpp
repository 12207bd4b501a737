#include "rcg_touches.h"

#include <array>

namespace pg::bench {

namespace bits = pg::server::player_state_bits;

std::vector<Touch> touchesOf(const pg::server::RcgLog& log) {
  std::vector<Touch> touches;
  // Tackle bits of the previous record, per side and number, to find the step that set them.
  std::array<std::array<bool, 12>, 2> was_tackling{};
  for (std::size_t i = 0; i < log.shows.size(); ++i) {
    const pg::server::ShowFrame& f = log.shows[i];
    for (const pg::server::ShowPlayer& p : f.players) {
      if (p.unum <= 0 || p.unum > 11) continue;
      const int side = p.side == pg::Side::Left ? 0 : 1;
      // rcssserver sets the kick (catch, tackle) bit for every such command it takes and adds the
      // fault bit when it failed: a ball out of reach is no touch.
      const bool kick = (p.state & bits::kKick) != 0 && (p.state & bits::kKickFault) == 0;
      const bool tackling = (p.state & bits::kTackle) != 0 && (p.state & bits::kTackleFault) == 0;
      const bool tackle = tackling && !was_tackling[side][p.unum];
      was_tackling[side][p.unum] = tackling;
      const bool caught = (p.state & bits::kCatch) != 0 && (p.state & bits::kCatchFault) == 0;
      if (kick || tackle || caught) touches.push_back({f.time, i, side, p.unum, kick, tackle, caught, f.bvx, f.bvy, f.bx, f.by});
    }
  }
  return touches;
}

std::vector<std::string> modeAtShows(const pg::server::RcgLog& log) {
  std::vector<std::string> modes(log.shows.size());
  std::string mode = "before_kick_off";
  std::size_t next = 0;
  for (std::size_t i = 0; i < log.shows.size(); ++i) {
    while (next < log.playmodes.size() && next < log.playmode_shows.size() && log.playmode_shows[next] <= i)
      mode = log.playmodes[next++].second;
    modes[i] = mode;
  }
  return modes;
}

}  // namespace pg::bench
