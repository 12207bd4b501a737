// Same seed + same commands = the same game, bit for bit (noise on); another seed differs.
#include <gtest/gtest.h>

#include <sstream>

#include "test_support.h"

namespace pg::server::test {
namespace {

// A compact fingerprint of everything that moves or counts.
std::string fingerprint(const Simulation& sim) {
  std::ostringstream out;
  out.precision(17);
  const WorldState& ws = sim.state();
  out << ws.ball.pos.transpose() << ' ' << ws.ball.vel.transpose() << ' ' << static_cast<int>(ws.game.play_mode)
      << ' ' << ws.game.time << ' ' << ws.game.score[0] << ws.game.score[1] << '\n';
  for (const PlayerState& p : ws.players)
    out << p.pos.transpose() << ' ' << p.vel.transpose() << ' ' << p.body << ' ' << p.stamina << ' ' << p.type << ' '
        << p.counters.kick << p.counters.dash << p.counters.turn << p.counters.tackle << '\n';
  return out.str();
}

std::string playGame(std::uint64_t seed) {
  Simulation sim(ServerParam{}, PlayerParam{}, seed, /*noise=*/true);
  for (int i = 0; i < 3; ++i) sim.connect("Alpha", i == 0, 19);
  for (int i = 0; i < 3; ++i) sim.connect("Beta", i == 0, 19);
  sim.executePlayerCommands({Side::Left, 2}, "(move -1 0)");
  sim.executePlayerCommands({Side::Right, 2}, "(move -12 3)");
  sim.startKickOff();
  const char* scripts[] = {"(dash 100)", "(turn 30)", "(kick 80 10)", "(dash 60 45)", "(tackle 20)", "(turn -50)"};
  for (int cycle = 0; cycle < 300; ++cycle) {
    for (int i = 0; i < kMaxPlayers; ++i) {
      const PlayerId id = PlayerId::fromIndex(i);
      if (!sim.state().player(id).enabled) continue;
      sim.executePlayerCommands(id, scripts[(cycle + i) % 6]);
    }
    sim.step();
    sim.takeEvents();
  }
  return fingerprint(sim);
}

TEST(Determinism, SameSeedSameCommandsSameState) { EXPECT_EQ(playGame(2024), playGame(2024)); }

TEST(Determinism, AnotherSeedGivesAnotherGame) { EXPECT_NE(playGame(2024), playGame(2025)); }

TEST(Determinism, NoiseOffIsIndependentOfTheSeed) {
  auto run = [](std::uint64_t seed) {
    Simulation sim(noiseOffParams(), fixturePlayerParams(), seed, /*noise=*/false);
    sim.connect("Alpha", false, 19);
    sim.executeTrainerCommand("(start)");
    sim.executeTrainerCommand("(change_mode play_on)");
    for (int i = 0; i < 50; ++i) {
      sim.executePlayerCommands({Side::Left, 1}, i % 3 ? "(dash 100 20)" : "(turn 15)");
      sim.step();
    }
    return fingerprint(sim);
  };
  EXPECT_EQ(run(1), run(999));
}

}  // namespace
}  // namespace pg::server::test
