#include <gtest/gtest.h>

#include "agent/action_timing.h"

namespace pg {
namespace {

using Next = ActionTiming::Next;

TEST(ActionTiming, SeePeriods) {
  EXPECT_EQ(seePeriodCycles(ViewWidth::Narrow), 1);
  EXPECT_EQ(seePeriodCycles(ViewWidth::Normal), 2);
  EXPECT_EQ(seePeriodCycles(ViewWidth::Wide), 3);
}

TEST(ActionTiming, RealTimeNarrowWaitsForTheSeeEveryCycle) {
  ActionTiming t(false);
  for (int cycle = 0; cycle < 5; ++cycle) {
    EXPECT_EQ(t.onSenseBody(ViewWidth::Narrow), Next::WaitForSee);
    EXPECT_TRUE(t.onSee());  // decide on the see
    t.acted();
    EXPECT_FALSE(t.pending());
  }
}

TEST(ActionTiming, RealTimeNormalWaitsEverySecondCycle) {
  ActionTiming t(false);
  EXPECT_EQ(t.onSenseBody(ViewWidth::Normal), Next::WaitForSee);  // nothing seen yet: a see may come
  EXPECT_TRUE(t.onSee());
  t.acted();
  EXPECT_EQ(t.onSenseBody(ViewWidth::Normal), Next::ActNow);  // one cycle after a see: none due
  t.acted();
  EXPECT_EQ(t.onSenseBody(ViewWidth::Normal), Next::WaitForSee);
  EXPECT_TRUE(t.onSee());
  t.acted();
}

TEST(ActionTiming, RealTimeWideWaitsEveryThirdCycle) {
  ActionTiming t(false);
  t.onSenseBody(ViewWidth::Wide);
  t.onSee();
  t.acted();
  EXPECT_EQ(t.onSenseBody(ViewWidth::Wide), Next::ActNow);
  t.acted();
  EXPECT_EQ(t.onSenseBody(ViewWidth::Wide), Next::ActNow);
  t.acted();
  EXPECT_EQ(t.onSenseBody(ViewWidth::Wide), Next::WaitForSee);
}

TEST(ActionTiming, MissingSeeDecidesAtTheDeadlineOnce) {
  ActionTiming t(false);
  EXPECT_EQ(t.onSenseBody(ViewWidth::Narrow), Next::WaitForSee);
  EXPECT_TRUE(t.onSeeDeadline());
  t.acted();
  // A late see of the same cycle must not cause a second decision.
  EXPECT_FALSE(t.onSee());
  EXPECT_FALSE(t.onSeeDeadline());
}

TEST(ActionTiming, UnexpectedSeeAfterActingDoesNotDecideAgain) {
  ActionTiming t(false);
  t.onSenseBody(ViewWidth::Normal);
  t.onSee();
  t.acted();
  EXPECT_EQ(t.onSenseBody(ViewWidth::Normal), Next::ActNow);
  t.acted();
  EXPECT_FALSE(t.onSee());  // the phase moved (change_view): only remembered, no second decision
  // ... and the next due see is counted from it.
  EXPECT_EQ(t.onSenseBody(ViewWidth::Normal), Next::ActNow);
}

TEST(ActionTiming, SynchModeDecidesOnThinkOnly) {
  ActionTiming t(true);
  EXPECT_EQ(t.onSenseBody(ViewWidth::Narrow), Next::WaitForThink);
  EXPECT_FALSE(t.onSee());
  EXPECT_FALSE(t.onSeeDeadline());
  EXPECT_TRUE(t.pending());
  EXPECT_TRUE(t.onThink());
  t.acted();
  EXPECT_FALSE(t.pending());
}

TEST(ActionTiming, ThinkSwitchesToSynchMode) {
  ActionTiming t(false);
  t.onThink();
  EXPECT_TRUE(t.synchMode());
  EXPECT_EQ(t.onSenseBody(ViewWidth::Normal), Next::WaitForThink);
}

}  // namespace
}  // namespace pg

#include "agent/kick_commitment.h"

namespace pg {
namespace {

TEST(KickCommitment, PassIsKeptForConsecutiveKickableCycles) {
  KickCommitment k;
  const Intent pass = intent::Pass{9, Vec2(10.0, 3.0)};
  k.record(10, pass);
  auto kept = k.carriedOver(11, true);
  ASSERT_TRUE(kept.has_value());
  ASSERT_TRUE(std::holds_alternative<intent::Pass>(*kept));
  EXPECT_EQ(std::get<intent::Pass>(*kept).receiver_unum, 9);
  k.record(11, *kept);
  ASSERT_TRUE(k.carriedOver(12, true).has_value());
  k.record(12, *k.carriedOver(12, true));
  // Three kicks made: decide afresh.
  EXPECT_FALSE(k.carriedOver(13, true).has_value());
}

TEST(KickCommitment, EndsWhenTheBallLeavesOrACycleIsSkipped) {
  KickCommitment k;
  k.record(10, intent::Shoot{Vec2(52.5, 6.0)});
  EXPECT_FALSE(k.carriedOver(11, false).has_value());  // the ball is gone
  EXPECT_FALSE(k.carriedOver(12, true).has_value());   // not the next cycle
  EXPECT_TRUE(k.carriedOver(11, true).has_value());
}

TEST(KickCommitment, DribblesAndMovesAreNotCarriedOver) {
  KickCommitment k;
  k.record(10, intent::Dribble{Vec2(52.5, 0.0)});
  EXPECT_FALSE(k.carriedOver(11, true).has_value());
  k.record(11, intent::Shoot{Vec2(52.5, 6.0)});
  k.record(12, intent::GoTo{Vec2(0.0, 0.0), 100.0, 1.0});
  EXPECT_FALSE(k.carriedOver(13, true).has_value());
}

}  // namespace
}  // namespace pg
