// The order of one synch think phase's player commands (server/app/command_order.h): the seeded
// shuffle repeats with its seed, differs between seeds and favours neither side, and the order
// decides hand-made cycles in which a keeper's catch and another player's tackle or kick meet the
// same ball.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "core/test_support.h"
#include "server/app/command_order.h"
#include "server/app/options.h"

namespace pg::server {
namespace {

constexpr int kSlots = 2 * kTeamSize;

TEST(CommandOrder, ParsesItsTwoNamesAndTheServerDefaultIsShuffled) {
  EXPECT_EQ(parseCommandOrder("shuffled"), CommandOrder::Shuffled);
  EXPECT_EQ(parseCommandOrder("sides"), CommandOrder::Sides);
  EXPECT_FALSE(parseCommandOrder("arrival"));
  EXPECT_FALSE(parseCommandOrder(""));
  EXPECT_EQ(toString(CommandOrder::Sides), "sides");
  EXPECT_EQ(ServerOptions{}.command_order, CommandOrder::Shuffled);
}

TEST(CommandOrder, TheCommandLineAndTheConfSetItAndBadValuesAreRefused) {
  auto parsed = parseServerOptions({"--command-order", "sides"});
  ASSERT_TRUE(parsed.options) << parsed.error;
  EXPECT_EQ(parsed.options->command_order, CommandOrder::Sides);
  parsed = parseServerOptions({"--command-order", "random"});
  EXPECT_FALSE(parsed.options);
  EXPECT_NE(parsed.error.find("--command-order needs shuffled or sides"), std::string::npos);
  EXPECT_FALSE(parseServerOptions({"--command-order"}).options);
  // A conf file's soccer_server::command_order, overridden by the command line.
  const std::string conf = ::testing::TempDir() + "command_order_test.conf";
  {
    std::ofstream out(conf);
    out << "soccer_server::command_order = sides\n";
  }
  parsed = parseServerOptions({"--conf", conf});
  ASSERT_TRUE(parsed.options) << parsed.error;
  EXPECT_EQ(parsed.options->command_order, CommandOrder::Sides);
  parsed = parseServerOptions({"--conf", conf, "--command-order", "shuffled"});
  ASSERT_TRUE(parsed.options) << parsed.error;
  EXPECT_EQ(parsed.options->command_order, CommandOrder::Shuffled);
  {
    std::ofstream out(conf);
    out << "soccer_server::command_order = arrival\n";
  }
  parsed = parseServerOptions({"--conf", conf});
  EXPECT_FALSE(parsed.options);
  EXPECT_NE(parsed.error.find("soccer_server::command_order needs shuffled or sides"), std::string::npos) << parsed.error;
  std::remove(conf.c_str());
}

TEST(CommandOrder, SidesIsLeftOneToElevenThenRightEveryCycle) {
  ExecutionOrder order(CommandOrder::Sides, 7);
  std::vector<int> expected(kSlots);
  for (int i = 0; i < kSlots; ++i) expected[static_cast<std::size_t>(i)] = i;
  for (int cycle = 0; cycle < 5; ++cycle) EXPECT_EQ(order.forCycle(kSlots, cycle, 0), expected);
}

TEST(CommandOrder, EachShuffledCycleIsAPermutationOfAllSlots) {
  ExecutionOrder order(CommandOrder::Shuffled, 11);
  for (int cycle = 0; cycle < 200; ++cycle) {
    std::vector<int> o = order.forCycle(kSlots, cycle / 4, cycle % 4);
    std::sort(o.begin(), o.end());
    for (int i = 0; i < kSlots; ++i) ASSERT_EQ(o[static_cast<std::size_t>(i)], i);
  }
}

TEST(CommandOrder, TheSameSeedGivesTheSameOrdersAndAnotherSeedOthers) {
  ExecutionOrder a(CommandOrder::Shuffled, 5), b(CommandOrder::Shuffled, 5), c(CommandOrder::Shuffled, 6);
  // b is asked for more cycles first (as pre-game steps that wait for the teams would): a cycle's
  // order depends on the seed and the cycle only.
  for (int extra = 0; extra < 7; ++extra) b.forCycle(kSlots, 0, extra);
  int same_as_other_seed = 0, same_as_previous = 0;
  std::vector<int> previous;
  for (int cycle = 0; cycle < 100; ++cycle) {
    const std::vector<int> oa = a.forCycle(kSlots, cycle, 0);
    EXPECT_EQ(oa, b.forCycle(kSlots, cycle, 0)) << "cycle " << cycle;
    EXPECT_EQ(oa, a.forCycle(kSlots, cycle, 0)) << "cycle " << cycle << " asked again";
    same_as_other_seed += oa == c.forCycle(kSlots, cycle, 0) ? 1 : 0;
    same_as_previous += oa == previous ? 1 : 0;
    previous = oa;
  }
  // 22! orders: two draws that agree by chance are as good as impossible.
  EXPECT_EQ(same_as_other_seed, 0);
  EXPECT_EQ(same_as_previous, 0);  // a fresh order every cycle
  // Stoppage cycles (the time stands) get fresh orders too.
  const std::vector<int> standing = a.forCycle(kSlots, 40, 0);  // a copy: forCycle reuses its vector
  EXPECT_NE(standing, a.forCycle(kSlots, 40, 1));
}

TEST(CommandOrder, BothSidesComeFirstAboutEquallyOftenAndEverySlotEquallyOften) {
  ExecutionOrder order(CommandOrder::Shuffled, 2026);
  constexpr int kCycles = 40000;
  int left_first = 0, keeper_before_opponent = 0;
  std::vector<int> first_slot(kSlots, 0);
  for (int cycle = 0; cycle < kCycles; ++cycle) {
    const std::vector<int>& o = order.forCycle(kSlots, cycle, 0);
    left_first += o.front() < kTeamSize ? 1 : 0;
    ++first_slot[static_cast<std::size_t>(o.front())];
    // The right keeper (slot 11) against the left number 9 (slot 8).
    const auto keeper = std::find(o.begin(), o.end(), kTeamSize);
    const auto striker = std::find(o.begin(), o.end(), 8);
    keeper_before_opponent += keeper < striker ? 1 : 0;
  }
  // Binomial(40000, 1/2): sd 100, so 5 sd is 500.
  EXPECT_NEAR(left_first, kCycles / 2, 500);
  EXPECT_NEAR(keeper_before_opponent, kCycles / 2, 500);
  // Binomial(40000, 1/22): mean 1818, sd 42; 5 sd.
  for (int slot = 0; slot < kSlots; ++slot) EXPECT_NEAR(first_slot[static_cast<std::size_t>(slot)], 1818, 210) << slot;
}

// ---------------------------------------------------------------- a cycle the order decides

// A keeper catches a ball that another player, 0.8 m from it, plays in the same cycle. As in
// rcssserver 19: a successful catch gives the keeper's side a free kick at once, which moves the
// opponents out of the ball's circle (FreeKickRef::playModeChange) and puts the ball at rest; an
// intentional foul (`(tackle DIR on)`) freezes every opponent with the ball in its kickable area
// (Player::setFoulCharged takes its command slot), a keeper too; a kick during the free kick is
// legal and starts play (FreeKickRef::kickTaken calls play_on).
//  - an opponent's intentional tackle before the catch: the keeper is frozen and never catches;
//    after the catch: the tackler stands 9 m away and its tackle misses, the catch holds;
//  - a teammate's kick before the catch leaves nothing (the ball is placed); after the catch it
//    takes the ball out of the keeper's hands and the referee calls play_on.
enum class Other { OpponentFoulTackle, TeammateKick };

struct Duel {
  std::unique_ptr<Simulation> sim;
  PlayerId keeper, other;
};

Duel makeDuel(Side keeper_side, Other other) {
  Duel d{test::makeRefereedGame(2, 2), {}, {}};
  Simulation& sim = *d.sim;
  sim.startKickOff();
  sim.mutableState().game.play_mode = PlayMode::PlayOn;
  const Side opponent_side = keeper_side == Side::Left ? Side::Right : Side::Left;
  d.keeper = PlayerId{keeper_side, 1};
  d.other = PlayerId{other == Other::TeammateKick ? keeper_side : opponent_side, 2};
  const double toward_field = keeper_side == Side::Left ? 1.0 : -1.0;
  PlayerState& keeper = sim.mutableState().player(d.keeper);
  EXPECT_TRUE(keeper.goalie);
  keeper.pos = Vec2(-50.0 * toward_field, 0);
  keeper.body = keeper.body_committed = keeper_side == Side::Left ? 0.0 : 180.0;  // facing the field
  PlayerState& p = sim.mutableState().player(d.other);
  p.pos = Vec2(-48.5 * toward_field, 0);
  // Facing the ball: the opponent faces its goal; the teammate, beyond the ball too, faces its own.
  p.body = p.body_committed = keeper_side == Side::Left ? 180.0 : 0.0;
  sim.mutableState().ball.pos = Vec2(-49.3 * toward_field, 0);
  sim.mutableState().ball.vel = Vec2(0, 0);
  sim.takeEvents();
  return d;
}

// What ServerApp::executePending does with the players' pending commands: each slot's in turn.
void executeCycle(Simulation& sim, const std::vector<int>& order, const std::map<int, std::string>& commands) {
  for (const int slot : order) {
    const auto it = commands.find(slot);
    if (it != commands.end()) sim.executePlayerCommands(PlayerId::fromIndex(slot), it->second);
  }
}

struct Outcome {
  bool keeper_caught = false;  // executed and not a fault
  bool keeper_frozen = false;
  PlayMode mode = PlayMode::PlayOn;  // after the step
  double ball_speed = 0.0;           // after the step
};

Outcome playDuel(Side keeper_side, Other other, const std::vector<int>& order) {
  Duel d = makeDuel(keeper_side, other);
  // The teammate kicks back toward the field (180 degrees from its body), the opponent tackles ahead.
  const std::string play = other == Other::TeammateKick ? "(kick 100 180)" : "(tackle 0 on)";
  executeCycle(*d.sim, order, {{d.other.index(), play}, {d.keeper.index(), "(catch 0)"}});
  const PlayerState& keeper = d.sim->state().player(d.keeper);
  Outcome out;
  out.keeper_caught = keeper.flags.catch_ && !keeper.flags.catch_fault;
  out.keeper_frozen = keeper.flags.foul_charged;
  d.sim->step();
  out.mode = d.sim->state().game.play_mode;
  out.ball_speed = d.sim->state().ball.vel.norm();
  return out;
}

PlayMode keepersFreeKick(Side keeper_side) {
  return keeper_side == Side::Left ? PlayMode::FreeKickLeft : PlayMode::FreeKickRight;
}

void expectCatchHolds(const Outcome& o, Side keeper_side) {
  EXPECT_TRUE(o.keeper_caught);
  EXPECT_EQ(o.mode, keepersFreeKick(keeper_side));
  EXPECT_EQ(o.ball_speed, 0.0);
}

// The first cycle of a seeded shuffle in which slot `a` comes before slot `b`.
std::vector<int> firstShuffledOrderWith(int a, int b, std::uint64_t seed) {
  ExecutionOrder order(CommandOrder::Shuffled, seed);
  for (int cycle = 0; cycle < 100; ++cycle) {
    const std::vector<int>& o = order.forCycle(kSlots, cycle, 0);
    if (std::find(o.begin(), o.end(), a) < std::find(o.begin(), o.end(), b)) return o;
  }
  ADD_FAILURE() << "no such order in 100 cycles";
  return {};
}

TEST(CommandOrderDecides, UnderSidesALeftFoulTackleAlwaysFreezesTheRightKeeperBeforeItsCatch) {
  ExecutionOrder sides(CommandOrder::Sides, 1);
  const Outcome o = playDuel(Side::Right, Other::OpponentFoulTackle, sides.forCycle(kSlots, 1, 0));
  EXPECT_TRUE(o.keeper_frozen);
  EXPECT_FALSE(o.keeper_caught);
  EXPECT_NE(o.mode, PlayMode::FreeKickRight);
}

TEST(CommandOrderDecides, UnderSidesTheLeftKeepersCatchAlwaysComesFirstAndHoldsAgainstARightFoulTackle) {
  ExecutionOrder sides(CommandOrder::Sides, 1);
  const Outcome o = playDuel(Side::Left, Other::OpponentFoulTackle, sides.forCycle(kSlots, 1, 0));
  EXPECT_FALSE(o.keeper_frozen);
  expectCatchHolds(o, Side::Left);
}

TEST(CommandOrderDecides, ShuffledGivesEitherKeeperEitherOutcomeAgainstAFoulTackle) {
  const int left_keeper = PlayerId{Side::Left, 1}.index(), left_2 = PlayerId{Side::Left, 2}.index();
  const int right_keeper = PlayerId{Side::Right, 1}.index(), right_2 = PlayerId{Side::Right, 2}.index();
  Outcome o = playDuel(Side::Right, Other::OpponentFoulTackle, firstShuffledOrderWith(right_keeper, left_2, 3));
  expectCatchHolds(o, Side::Right);
  o = playDuel(Side::Right, Other::OpponentFoulTackle, firstShuffledOrderWith(left_2, right_keeper, 3));
  EXPECT_TRUE(o.keeper_frozen);
  EXPECT_FALSE(o.keeper_caught);
  o = playDuel(Side::Left, Other::OpponentFoulTackle, firstShuffledOrderWith(left_keeper, right_2, 3));
  expectCatchHolds(o, Side::Left);
  o = playDuel(Side::Left, Other::OpponentFoulTackle, firstShuffledOrderWith(right_2, left_keeper, 3));
  EXPECT_TRUE(o.keeper_frozen);
  EXPECT_FALSE(o.keeper_caught);
}

TEST(CommandOrderDecides, ATeammatesKickAfterTheCatchUndoesItBeforeItLeavesNothing) {
  // Under sides a keeper (number 1) always precedes its teammates: every such catch is undone.
  ExecutionOrder sides(CommandOrder::Sides, 1);
  for (const Side side : {Side::Left, Side::Right}) {
    const Outcome o = playDuel(side, Other::TeammateKick, sides.forCycle(kSlots, 1, 0));
    EXPECT_TRUE(o.keeper_caught);
    EXPECT_EQ(o.mode, PlayMode::PlayOn);
    EXPECT_GT(o.ball_speed, 1.0);  // kicked out of the keeper's hands
  }
  const int right_keeper = PlayerId{Side::Right, 1}.index(), right_2 = PlayerId{Side::Right, 2}.index();
  expectCatchHolds(playDuel(Side::Right, Other::TeammateKick, firstShuffledOrderWith(right_2, right_keeper, 3)),
                   Side::Right);
}

}  // namespace
}  // namespace pg::server
