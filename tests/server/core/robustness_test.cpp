// Random and malformed datagrams must never crash the core or corrupt the state (fuzz-style).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "test_support.h"

namespace pg::server::test {
namespace {

const char* kTokens[] = {"(", ")", " ", "dash", "turn", "turn_neck", "kick", "catch", "move", "say", "tackle",
                         "pointto", "attentionto", "ear", "change_view", "change_focus", "clang", "ver", "done",
                         "bye", "score", "sense_body", "synch_see", "on", "off", "our", "opp", "l", "r", "narrow",
                         "wide", "low", "\"", "100", "-5", "1e308", "-1e308", "nan", "inf", "5.", ".5", "1e", "0",
                         "2147483648", "Alpha", "partial", "\0", "\n", "!", "(say hi)", "((((", "))))"};

std::string randomDatagram(std::mt19937& rng) {
  std::string s;
  const int len = std::uniform_int_distribution<int>(0, 24)(rng);
  for (int i = 0; i < len; ++i) {
    if (rng() % 8 == 0) {
      s.push_back(static_cast<char>(rng() % 256));
    } else {
      s += kTokens[rng() % (sizeof(kTokens) / sizeof(kTokens[0]))];
    }
  }
  return s;
}

bool finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

TEST(Robustness, RandomPlayerTrainerAndInitDatagramsNeverBreakTheState) {
  std::mt19937 rng(77);
  Simulation sim(ServerParam{}, PlayerParam{}, 3, true);
  for (int i = 0; i < 4; ++i) sim.connect(i < 2 ? "Alpha" : "Beta", i % 2 == 0, 19);
  sim.startKickOff();
  for (int round = 0; round < 3000; ++round) {
    const PlayerId id = PlayerId::fromIndex(static_cast<int>(rng() % kMaxPlayers));
    const std::string text = randomDatagram(rng);
    sim.executePlayerCommands(id, text);
    if (round % 7 == 0) sim.executeTrainerCommand(randomDatagram(rng));
    if (round % 11 == 0) sim.handleInitDatagram("(init " + randomDatagram(rng));
    if (round % 13 == 0) sim.handleInitDatagram(randomDatagram(rng));
    if (round % 5 == 0) sim.step();
    sim.takeEvents();
    ASSERT_TRUE(finite(sim.state().ball.pos)) << "after '" << text << "'";
    for (const PlayerState& p : sim.state().players) {
      ASSERT_TRUE(finite(p.pos) && std::isfinite(p.body) && std::isfinite(p.stamina)) << "after '" << text << "'";
    }
  }
}

TEST(Robustness, ExtremeNumbersAreClamped) {
  auto sim = makeTrainerGame();
  const PlayerId p{Side::Left, 1};
  sim->mutableState().player(p).pos = Vec2(0, 0);
  sim->mutableState().ball.pos = Vec2(0.5, 0);
  sim->executePlayerCommands(p, "(kick 1e308 -1e308)");
  sim->step();
  sim->executePlayerCommands(p, "(dash 1e308 1e308)(turn_neck -1e308)");
  sim->step();
  sim->executePlayerCommands(p, "(turn 1e308)(change_focus 1e308 -1e308)(pointto 1e308 1e308)");
  sim->step();
  EXPECT_TRUE(finite(sim->state().ball.pos));
  EXPECT_LE(sim->state().ball.vel.norm(), sim->serverParam().ball_speed_max + 1e-9);
  EXPECT_TRUE(std::isfinite(sim->state().player(p).body));
  EXPECT_LE(std::fabs(sim->state().player(p).neck), 90.0);
}

TEST(Robustness, NonFiniteNumbersAreRefused) {
  auto sim = makeTrainerGame();
  const PlayerId p{Side::Left, 1};
  sim->mutableState().game.play_mode = PlayMode::BeforeKickOff;
  EXPECT_EQ(sim->executePlayerCommands(p, "(move 1e999 0)").replies.at(0), "(error illegal_command_form)");
  EXPECT_EQ(sim->executeTrainerCommand("(move (ball) inf 0)").replies.at(0), "(error illegal_object_form)");
  EXPECT_EQ(sim->executeTrainerCommand("(move (player Alpha 1) 0 0 nan)").replies.at(0), "(error illegal_object_form)");
  EXPECT_TRUE(finite(sim->state().player(p).pos));
  EXPECT_TRUE(finite(sim->state().ball.pos));
}

}  // namespace
}  // namespace pg::server::test
