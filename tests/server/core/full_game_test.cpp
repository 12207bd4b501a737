// A whole refereed game of 22 simple ball chasers, driven through the command interface only:
// the referees must cycle through their modes and the game must end at time_over after two halves.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>

#include "test_support.h"

namespace pg::server::test {
namespace {

// Chase the ball; when it is kickable, kick it towards the opponent goal.
std::string chaserCommand(const Simulation& sim, const PlayerState& p) {
  const Vec2 ball = sim.state().ball.pos;
  const Vec2 goal(p.id.side == Side::Left ? 52.5 : -52.5, 0);
  const double body = p.body_committed;
  if ((ball - p.pos).norm() < sim.typeOf(p.id).kickableArea(sim.serverParam()) - 0.05) {
    const double dir = normalizeDeg(directionOf(goal - p.pos).degrees() - body);
    return "(kick 100 " + std::to_string(dir) + ")";
  }
  const double turn = normalizeDeg(directionOf(ball - p.pos).degrees() - body);
  if (std::fabs(turn) > 15) return "(turn " + std::to_string(turn) + ")";
  return "(dash 80)";
}

TEST(FullGame, TwentyTwoChasersPlayTwoHalvesToTimeOver) {
  ServerParam sp;
  sp.nr_extra_halfs = 0;
  sp.penalty_shoot_outs = false;
  Simulation sim(sp, PlayerParam{}, 2026, /*noise=*/true);
  for (Side side : {Side::Left, Side::Right})
    for (int i = 0; i < kTeamSize; ++i) ASSERT_TRUE(sim.connect(side == Side::Left ? "Alpha" : "Beta", i == 0, 19).ok());
  ASSERT_TRUE(sim.allPlayersConnected());
  for (int i = 0; i < kMaxPlayers; ++i) {
    const PlayerId id = PlayerId::fromIndex(i);
    const double x = -5.0 - 4.0 * (id.unum % 6), y = -20.0 + 4.0 * id.unum;
    sim.executePlayerCommands(id, "(move " + std::to_string(x) + " " + std::to_string(y) + ")");
  }
  sim.startKickOff();
  std::map<std::string, int> heard;
  int steps = 0;
  while (!sim.isGameOver() && steps < 20000) {
    if (sim.state().game.play_mode == PlayMode::BeforeKickOff && sim.state().game.time > 0) sim.startKickOff();
    for (const PlayerState& p : sim.state().players)
      if (p.enabled) sim.executePlayerCommands(p.id, chaserCommand(sim, p));
    sim.step();
    ++steps;
    for (const std::string& m : sim.takeEvents().referee) ++heard[m.substr(0, m.rfind('_'))];
    const Vec2 b = sim.state().ball.pos;
    ASSERT_TRUE(std::fabs(b.x()) < 60 && std::fabs(b.y()) < 45) << "ball at " << b.transpose();
  }
  EXPECT_TRUE(sim.isGameOver());
  EXPECT_EQ(sim.state().game.time, 6000);
  EXPECT_GE(heard["half"], 1);
  EXPECT_GE(heard["kick_off"], 2);
  EXPECT_GE(heard["play"], 10);  // play_on after many restarts
  int restarts = 0;
  for (const char* kind : {"kick_in", "goal_kick", "corner_kick", "free_kick", "goal_l", "goal_r", "drop"})
    restarts += heard[kind];
  EXPECT_GE(restarts, 5);
  for (const auto& [name, count] : heard) std::cout << "  " << name << ": " << count << "\n";
}

}  // namespace
}  // namespace pg::server::test
