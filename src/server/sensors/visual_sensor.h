#pragma once
// The `see` message of one player (spec 6.1-6.3), built from the true world state.
// Objects appear in the server's order: the 55 landmarks, the ball, the players (left 1..11, then
// right 1..11, without the observer and disabled players), then the lines. Distances use the
// quantising noise model (or the Gaussian one after `(gaussian_see)`); unum/team/velocity
// information fades with distance through Bernoulli draws from the generator passed in.
#include <random>
#include <vector>

#include "common/params/player_type.h"
#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

// Full view angle in degrees for a player's current width and vision mode (spec 2.2).
double viewAngleDeg(const PlayerState& player, const ServerParam& sp);

// How many cycles separate two sees in synch-see mode: narrow 1, normal 2, wide 3.
int synchSeeInterval(ViewWidth width);

class VisualSensor {
 public:
  VisualSensor(const ServerParam& sp, const std::vector<PlayerType>& types);

  // Appends the whole `(see TIME ...)` text for `observer` to `out`.
  void build(const WorldState& world, PlayerId observer, std::mt19937_64& rng, MessageBuffer& out) const;

 private:
  struct Observer;
  void addLandmarks(const Observer& self, std::mt19937_64& rng, MessageBuffer& out) const;
  void addBall(const Observer& self, const BallState& ball, std::mt19937_64& rng, MessageBuffer& out) const;
  void addPlayer(const Observer& self, const WorldState& world, const PlayerState& other, std::mt19937_64& rng,
                 MessageBuffer& out) const;
  void addLines(const Observer& self, MessageBuffer& out) const;

  const ServerParam& sp_;
  const std::vector<PlayerType>& types_;
};

}  // namespace pg::server
