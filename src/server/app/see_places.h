#pragma once
// Where in rcssserver's visual-tick window a client without synch see starts counting (issue 22).
//
// rcssserver 19 (synch mode) handles an init only while it waits for the (done)s of a think phase,
// so a new player's see counter starts at 0 in the think of place 0, 1 or 2 of the 300 ms window
// (player_serializer.h, VisualTicks), and the place decides on which ticks it sees for the rest of
// its connection: nothing resets the counter but a see or a reconnect. rcssserver's window runs from
// the server's start and every think before the kick-off lasts at least 50 ms of wall time, so which
// place a player gets is a matter of when its datagram arrives: the players of a team spread over
// the three places (in a recording, 9 v9 clients started 0.05-0.45 s apart fell into all three).
//
// Ours holds a synch auto-mode game until both teams are in (ServerApp::holdingForTeams): nothing is
// simulated or sent and the window does not move, so every player would start in the same place and
// see on the same ticks. Taking the place from the moment of connection, as rcssserver does, would
// make a seeded game depend on wall time. So a player that connects during the hold gets the place
// of a seeded draw per seat instead: uniform over the three, as wall-clock arrival makes it on
// rcssserver, independent of the other seats, and the same for the same seed whatever the order or
// timing in which the players connect. A player that connects when the game is not held (no auto
// mode, a reconnect in play) starts where our window stands, which is rcssserver's rule itself.
#include <array>
#include <cstdint>
#include <random>

#include "server/core/world_state.h"
#include "server/sensors/player_serializer.h"

namespace pg::server {

class SeePlaces {
 public:
  // Its own generator, so that the draws move no other random number of the game.
  explicit SeePlaces(std::uint64_t seed) {
    std::mt19937_64 rng(seed ^ 0xC2B2AE3D27D4EB4FULL);
    for (int& place : places_) place = static_cast<int>(rng() % 3);
  }

  // The window place (0-2) of the think in which the init of seat `index` counts as handled.
  int place(int index) const { return places_[static_cast<std::size_t>(index)]; }

  // The visual count a client starts with when it connects while our window is in place `now`: the
  // ticks it would have counted since the think of place(index), less the sees it would have had.
  int startCount(int index, int now, int interval) const {
    return VisualTicks::between(place(index), now) % interval;
  }

 private:
  std::array<int, kMaxPlayers> places_{};
};

}  // namespace pg::server
