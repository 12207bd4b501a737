// When an online coach may say a freeform and how many (freeform_limits.h), against the numbers
// rcssserver 19's OnlineCoach gives: windows of freeform_send_period cycles every
// freeform_wait_period cycles of play_on, and say_coach_cnt_max more each normal game time.
#include <gtest/gtest.h>

#include <vector>

#include "server/app/freeform_limits.h"

namespace pg::server {
namespace {

// The play_on cycles (counted from the one play_on began, up to `last`) in which a freeform may go.
std::vector<int> openCycles(const ServerParam& sp, int last) {
  std::vector<int> out;
  const int start = 1000;
  for (int k = 0; k <= last; ++k)
    if (freeformWindowOpen(PlayMode::PlayOn, start + k, start, sp)) out.push_back(k);
  return out;
}

TEST(FreeformLimits, OutsidePlayOnAFreeformMayAlwaysGo) {
  const ServerParam sp;
  for (PlayMode m : {PlayMode::BeforeKickOff, PlayMode::KickOffLeft, PlayMode::FreeKickRight, PlayMode::TimeOver})
    EXPECT_TRUE(freeformWindowOpen(m, 5, 0, sp));
}

TEST(FreeformLimits, DefaultWindowsOpenAfterSixHundredCyclesOfPlayOn) {
  const ServerParam sp;  // freeform_wait_period 600, freeform_send_period 20
  const auto open = openCycles(sp, 1900);
  std::vector<int> expected;
  for (int k = 601; k < 620; ++k) expected.push_back(k);  // more than one wait period, remainder < 20
  for (int k = 1200; k < 1220; ++k) expected.push_back(k);
  for (int k = 1800; k < 1820; ++k) expected.push_back(k);
  EXPECT_EQ(open, expected);
}

TEST(FreeformLimits, SmallPeriodsGiveTheSamePattern) {
  ServerParam sp;
  sp.freeform_wait_period = 4;
  sp.freeform_send_period = 2;
  EXPECT_EQ(openCycles(sp, 13), (std::vector<int>{5, 8, 9, 12, 13}));
  sp.freeform_send_period = 0;
  EXPECT_TRUE(openCycles(sp, 13).empty());
  sp.freeform_send_period = 4;  // a send period as long as the wait: every cycle after the first wait
  EXPECT_EQ(openCycles(sp, 8), (std::vector<int>{5, 6, 7, 8}));
  sp.freeform_wait_period = 0;  // rcssserver would divide by zero; ours opens no window
  EXPECT_TRUE(openCycles(sp, 8).empty());
}

TEST(FreeformLimits, TheBudgetCountsAndGrowsOnlyWhenItIsPositive) {
  ServerParam sp;
  sp.say_coach_cnt_max = 2;
  FreeformBudget b = FreeformBudget::fromParams(sp);
  EXPECT_TRUE(b.mayGo());
  b.said = 2;
  EXPECT_FALSE(b.mayGo());
  b.award(sp);
  EXPECT_EQ(b.allowed, 4);
  EXPECT_TRUE(b.mayGo());

  sp.say_coach_cnt_max = 0;
  FreeformBudget none = FreeformBudget::fromParams(sp);
  EXPECT_FALSE(none.mayGo());
  none.award(sp);
  EXPECT_FALSE(none.mayGo());

  sp.say_coach_cnt_max = -1;
  FreeformBudget unlimited = FreeformBudget::fromParams(sp);
  unlimited.said = 100000;
  EXPECT_TRUE(unlimited.mayGo());
}

TEST(FreeformLimits, TheAwardComesAtEachMultipleOfTheNormalGameTime) {
  ServerParam sp;  // 2 halves of 300 s at 100 ms: 6000 cycles
  EXPECT_TRUE(freeformAwardDue(6000, 0, sp));
  EXPECT_TRUE(freeformAwardDue(12000, 0, sp));
  EXPECT_FALSE(freeformAwardDue(3000, 0, sp));  // half time is not enough
  EXPECT_FALSE(freeformAwardDue(6000, 1, sp));  // once, not again in the stoppage after it
  EXPECT_FALSE(freeformAwardDue(0, 0, sp));
  sp.nr_normal_halfs = 0;
  EXPECT_FALSE(freeformAwardDue(6000, 0, sp));
}

}  // namespace
}  // namespace pg::server
