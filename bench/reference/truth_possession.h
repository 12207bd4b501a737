#pragma once
// The paper's possession episodes (docs/method.md "Possession episodes") computed from the truth of a
// game, by the learners' own code: each cycle's true positions become the PossessionObservation that a
// player of each side would give its learning::PossessionTracker if it saw everything (the nearest
// player by learning::nearestToBall, the cycle, the play mode). The tracker's rules are not repeated
// here. Fed from a game log (reference_figures.h) or live from a trainer's see_global (the tests).
#include <array>
#include <vector>

#include "common/geom/side.h"
#include "common/geom/vector2.h"
#include "common/protocol/play_mode.h"
#include "learning/possession_tracker.h"

namespace pg::reference {

// One cycle (or stoppage sub-cycle) of the truth, in the global frame.
struct TruthSnapshot {
  int cycle = 0;  // the server's time; repeated while the clock is stopped
  PlayMode mode = PlayMode::Unknown;
  Vec2 ball{0.0, 0.0};
  std::vector<Vec2> left, right;  // the players on the field of each side
};

// What a player of `our_side` that saw this snapshot would report to its tracker.
learning::PossessionObservation observationFor(const TruthSnapshot& snapshot, Side our_side);

// An episode as seen by the team that kept the ball.
struct SideEpisode {
  Side side = Side::Left;
  learning::Episode episode;
};

// One tracker per side, as the two teams' learners would run them. Each side's own episodes
// (learning::Team::Us) are its episodes; the other team's, as that side sees them, are not kept
// (the other side's tracker has them from its own point of view).
class TruthPossession {
 public:
  void observe(const TruthSnapshot& snapshot);
  // Ends the game: an episode still open ends at `cycle` (learning::EpisodeEnd::GameEnd).
  void finish(int cycle);
  // The finished episodes of both sides, in the order they ended.
  const std::vector<SideEpisode>& episodes() const { return episodes_; }

 private:
  void keep(Side side, const std::optional<learning::Episode>& e);
  std::array<learning::PossessionTracker, 2> trackers_;
  std::vector<SideEpisode> episodes_;
};

}  // namespace pg::reference
