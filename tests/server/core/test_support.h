#pragma once
// Shared set-ups for the server_core tests.
#include <memory>
#include <string>

#include "server/core/simulation.h"

namespace pg::server::test {

inline std::string dataPath(const std::string& name) {
  return std::string(PASSGRAD_TEST_DATA_DIR) + "/rcssserver-19/" + name;
}

// The parameters of the physics-noise-off run: trainer mode (no referees), every noise source 0.
inline ServerParam noiseOffParams() {
  ServerParam sp;
  sp.coach = true;
  sp.synch_mode = true;
  sp.player_rand = 0;
  sp.ball_rand = 0;
  sp.kick_rand = 0;
  sp.tackle_rand_factor = 0;
  sp.nr_extra_halfs = 0;
  sp.penalty_shoot_outs = false;
  return sp;
}

inline PlayerParam fixturePlayerParams(bool mult_default = true) {
  PlayerParam pp;
  pp.random_seed = 42;
  pp.allow_mult_default_type = mult_default;
  return pp;
}

// Two Alpha players and a play_on game, as in the physics fixture.
inline std::unique_ptr<Simulation> makeTrainerGame() {
  auto sim = std::make_unique<Simulation>(noiseOffParams(), fixturePlayerParams(), 1, /*noise=*/false);
  sim->connect("Alpha", false, 19);
  sim->connect("Alpha", false, 19);
  sim->executeTrainerCommand("(start)");
  sim->executeTrainerCommand("(change_mode play_on)");
  sim->takeEvents();
  return sim;
}

// A refereed game (default parameters) with the given players per side, all noise off.
inline std::unique_ptr<Simulation> makeRefereedGame(int left, int right, ServerParam sp = ServerParam{}) {
  sp.nr_extra_halfs = 0;
  auto sim = std::make_unique<Simulation>(sp, fixturePlayerParams(false), 7, /*noise=*/false);
  for (int i = 0; i < left; ++i) sim->connect("Alpha", i == 0, 19);
  for (int i = 0; i < right; ++i) sim->connect("Beta", i == 0, 19);
  return sim;
}

}  // namespace pg::server::test
