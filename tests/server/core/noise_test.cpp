// With noise on, the perturbations have the real server's ranges (spec 3.2, 3.4, 4.2).
#include <gtest/gtest.h>

#include <cmath>

#include "test_support.h"

namespace pg::server::test {
namespace {

std::unique_ptr<Simulation> noisyTrainerGame(std::uint64_t seed) {
  ServerParam sp;
  sp.coach = true;
  auto sim = std::make_unique<Simulation>(sp, fixturePlayerParams(), seed, /*noise=*/true);
  sim->connect("Alpha", false, 19);
  sim->executeTrainerCommand("(start)");
  sim->executeTrainerCommand("(change_mode play_on)");
  return sim;
}

TEST(Noise, TurnCarriesUpToTenPercent) {
  double lo = 1e9, hi = -1e9, sum = 0;
  const int n = 400;
  auto sim = noisyTrainerGame(5);
  PlayerState& p = sim->mutableState().player({Side::Left, 1});
  for (int i = 0; i < n; ++i) {
    p.vel.setZero();
    p.body = p.body_committed = 0;
    p.slots = CommandSlots{};
    sim->executePlayerCommands(p.id, "(turn 60)");
    lo = std::min(lo, p.body);
    hi = std::max(hi, p.body);
    sum += p.body;
  }
  EXPECT_GE(lo, 54.0 - 1e-9);
  EXPECT_LE(hi, 66.0 + 1e-9);
  EXPECT_LT(lo, 55.0);  // the whole range is used
  EXPECT_GT(hi, 65.0);
  EXPECT_NEAR(sum / n, 60.0, 0.5);
}

TEST(Noise, KickNoiseStaysWithinItsRadius) {
  auto sim = noisyTrainerGame(6);
  PlayerState& p = sim->mutableState().player({Side::Left, 1});
  const ServerParam& sp = sim->serverParam();
  double max_dev = 0;
  for (int i = 0; i < 300; ++i) {
    p.pos = Vec2(0, 0);
    p.vel.setZero();
    p.body = p.body_committed = 0;
    p.slots = CommandSlots{};
    sim->mutableState().ball = BallState{Vec2(0.6, 0), Vec2(0, 0), Vec2(0, 0)};
    sim->executePlayerCommands(p.id, "(kick 100 0)");
    const double eff = 100 * 0.027 * (1 - 0.25 * 0.215 / 0.7);
    const double max_rand = sp.kick_rand * ((0.5 + 0.25 * (0.215 / 0.7)) + 0.5);
    const double dev = (sim->state().ball.accel - Vec2(eff, 0)).norm();
    EXPECT_LE(dev, max_rand + 1e-9);
    max_dev = std::max(max_dev, dev);
  }
  EXPECT_GT(max_dev, 0.0);
}

TEST(Noise, MovementNoiseIsAtMostRandTimesSpeed) {
  auto sim = noisyTrainerGame(7);
  BallState& b = sim->mutableState().ball;
  for (int i = 0; i < 200; ++i) {
    b = BallState{Vec2(0, 0), Vec2(2, 0), Vec2(0, 0)};
    sim->step();
    // pos = vel + noise with |noise| <= ball_rand * |vel|
    EXPECT_LE((b.pos - Vec2(2, 0)).norm(), 0.05 * 2 + 1e-9);
  }
}

}  // namespace
}  // namespace pg::server::test
