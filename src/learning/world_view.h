#pragma once
// The only window the learning module has on the world: a read-only snapshot that the player agent
// fills from its own world model at the moment a midfielder controls the ball. Everything is in the
// team's OWN frame (we attack +x; the opponent goal mouth centre is at (+52.5, 0)), so the heuristics
// never need to know which side we play on.
#include <optional>
#include <vector>

#include "common/geom/vector2.h"

namespace pg::learning {

// The opponent goal mouth centre in the own frame (U4's goal_dist is measured to it).
inline const Vec2 kOpponentGoalCentre{52.5, 0.0};

// A player as the passer's world model holds it.
struct SeenPlayer {
  std::optional<int> unum;  // uniform number, when the passer knows it
  Vec2 position;            // own frame, metres
  int last_seen_cycle = 0;  // the cycle in which the passer last saw this player (U5's LastSeeCycle)
};

// A plain value snapshot rather than an abstract class: the agent copies what it holds, the learner
// can keep it or evaluate it later without holding references into the world model.
struct WorldView {
  int current_cycle = 0;  // the passer's current time (U5's CurrentCycle)
  int self_unum = 0;
  Vec2 self_position{0.0, 0.0};
  std::vector<SeenPlayer> teammates;  // every teammate the world model holds, self excluded
  std::vector<SeenPlayer> opponents;  // every opponent the world model holds
};

}  // namespace pg::learning
