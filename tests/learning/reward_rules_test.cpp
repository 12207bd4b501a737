// The reward rules (reward_rule.h) on hand-made episodes: signs, scale, clipping, the goal windows at
// their boundaries, and the registry.
#include "learning/reward_rule.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace pg::learning {
namespace {

Episode episode(int begin, int end, EpisodeEnd reason = EpisodeEnd::OpponentKeeps) {
  Episode e;
  e.team = Team::Us;
  e.begin = begin;
  e.end = end;
  e.reason = reason;
  return e;
}

Episode withBall(Episode e, double x_begin, double x_end) {
  e.ball_at_begin = Vec2{x_begin, 3.0};
  e.ball_at_end = Vec2{x_end, -7.0};
  return e;
}

Episode goalBy(Team scorer, int begin, int end) {
  Episode e = episode(begin, end, EpisodeEnd::Goal);
  e.scored_by = scorer;
  return e;
}

double rewardOf(const char* rule, const EpisodeFacts& facts, int cycle) {
  return makeRewardRule(rule)->decisionReward(facts, cycle);
}

TEST(RewardRegistry, ListsTheFourRulesWithThePapersFirst) {
  const std::vector<std::string> expected{"inverse_length", "remaining_length", "territory", "goal"};
  EXPECT_EQ(rewardRuleNames(), expected);
  EXPECT_EQ(std::string(kDefaultReward), expected.front());
  for (const auto& name : expected) {
    EXPECT_TRUE(isRewardRule(name));
    EXPECT_EQ(makeRewardRule(name)->name(), name);
  }
  EXPECT_FALSE(isRewardRule("Goal"));
  try {
    makeRewardRule("length");
    FAIL() << "an unknown rule must throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("remaining_length"), std::string::npos) << e.what();
  }
}

TEST(RewardRegistry, OnlyTheGoalRuleWaits) {
  EXPECT_EQ(makeRewardRule("inverse_length")->waitCycles(), 0);
  EXPECT_EQ(makeRewardRule("remaining_length")->waitCycles(), 0);
  EXPECT_EQ(makeRewardRule("territory")->waitCycles(), 0);
  EXPECT_EQ(makeRewardRule("goal")->waitCycles(), 100);
}

TEST(InverseLengthReward, IsMinusOneOverLForEveryDecision) {
  const EpisodeFacts facts{episode(100, 120), std::nullopt};
  for (const int t : {100, 110, 120}) EXPECT_DOUBLE_EQ(rewardOf("inverse_length", facts, t), -0.05);
  // The shortest kept episode (six cycles) gives the most negative reward.
  EXPECT_DOUBLE_EQ(rewardOf("inverse_length", {episode(10, 16), std::nullopt}, 12), -1.0 / 6.0);
  EXPECT_GT(rewardOf("inverse_length", {episode(0, 600), std::nullopt}, 0), -0.002);
}

TEST(RemainingLengthReward, CountsFromTheDecisionToTheEpisodesEnd) {
  const EpisodeFacts facts{episode(100, 140), std::nullopt};
  EXPECT_DOUBLE_EQ(rewardOf("remaining_length", facts, 100), -1.0 / 40.0);  // the paper's -1/L at the begin
  EXPECT_DOUBLE_EQ(rewardOf("remaining_length", facts, 130), -0.1);
  EXPECT_DOUBLE_EQ(rewardOf("remaining_length", facts, 139), -1.0);
  // A decision in the ball's last cycle counts as one cycle of possession, not as a division by 0.
  EXPECT_DOUBLE_EQ(rewardOf("remaining_length", facts, 140), -1.0);
  // Always negative, and a later decision (nearer the loss) is blamed more.
  double previous = -0.0;
  for (int t = 100; t <= 140; ++t) {
    const double r = rewardOf("remaining_length", facts, t);
    EXPECT_LT(r, 0.0);
    if (t > 100) {
      EXPECT_LE(r, previous);
    }
    previous = r;
  }
}

TEST(TerritoryReward, IsTheGainInXOverHalfTheFieldForEveryDecision) {
  const EpisodeFacts forward{withBall(episode(0, 40), -10.0, 16.25), std::nullopt};
  EXPECT_DOUBLE_EQ(rewardOf("territory", forward, 0), 0.5);
  EXPECT_DOUBLE_EQ(rewardOf("territory", forward, 40), 0.5);
  const EpisodeFacts back{withBall(episode(0, 40), 5.0, -21.25), std::nullopt};
  EXPECT_DOUBLE_EQ(rewardOf("territory", back, 10), -0.5);
  // No gain, no reward, however long the team kept the ball.
  EXPECT_DOUBLE_EQ(rewardOf("territory", {withBall(episode(0, 500), 12.0, 12.0), std::nullopt}, 3), 0.0);
  // y does not count.
  EXPECT_DOUBLE_EQ(rewardOf("territory", {withBall(episode(0, 9), 0.0, 0.0), std::nullopt}, 3), 0.0);
}

TEST(TerritoryReward, IsClippedToPlusMinusOne) {
  EXPECT_DOUBLE_EQ(rewardOf("territory", {withBall(episode(0, 80), -52.0, 52.0), std::nullopt}, 0), 1.0);
  EXPECT_DOUBLE_EQ(rewardOf("territory", {withBall(episode(0, 80), 40.0, -40.0), std::nullopt}, 0), -1.0);
  EXPECT_DOUBLE_EQ(rewardOf("territory", {withBall(episode(0, 80), -26.25, 26.25), std::nullopt}, 0), 1.0);
}

TEST(TerritoryReward, AGoalOfOursReachesTheGoalLineAndOneAgainstUsOurs) {
  Episode ours = goalBy(Team::Us, 0, 50);
  ours.ball_at_begin = Vec2{20.0, 0.0};
  ours.ball_at_end = Vec2{0.0, 0.0};  // where the ball lies after the goal does not matter
  EXPECT_DOUBLE_EQ(rewardOf("territory", {ours, std::nullopt}, 10), (52.5 - 20.0) / 52.5);
  ours.ball_at_begin = Vec2{-10.0, 0.0};
  EXPECT_DOUBLE_EQ(rewardOf("territory", {ours, std::nullopt}, 10), 1.0);  // 62.5 / 52.5, clipped
  ours.ball_at_end.reset();  // not needed for a goal
  ours.ball_at_begin = Vec2{0.0, 0.0};
  EXPECT_DOUBLE_EQ(rewardOf("territory", {ours, std::nullopt}, 10), 1.0);
  Episode theirs = goalBy(Team::Them, 0, 50);
  theirs.ball_at_begin = Vec2{-30.0, 0.0};
  EXPECT_DOUBLE_EQ(rewardOf("territory", {theirs, std::nullopt}, 10), (-52.5 + 30.0) / 52.5);
  theirs.ball_at_begin = Vec2{10.0, 0.0};
  EXPECT_DOUBLE_EQ(rewardOf("territory", {theirs, std::nullopt}, 10), -1.0);
}

TEST(TerritoryReward, WithoutABallPositionItIsZero) {
  Episode e = episode(0, 30);
  EXPECT_DOUBLE_EQ(rewardOf("territory", {e, std::nullopt}, 5), 0.0);
  e.ball_at_begin = Vec2{0.0, 0.0};
  EXPECT_DOUBLE_EQ(rewardOf("territory", {e, std::nullopt}, 5), 0.0);
}

TEST(GoalReward, AGoalThatEndsTheEpisodeDecidesIt) {
  EXPECT_DOUBLE_EQ(rewardOf("goal", {goalBy(Team::Us, 10, 90), std::nullopt}, 20), 1.0);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {goalBy(Team::Them, 10, 90), std::nullopt}, 20), -1.0);
}

TEST(GoalReward, WithoutAGoalItIsZero) {
  EXPECT_DOUBLE_EQ(rewardOf("goal", {episode(10, 90), std::nullopt}, 20), 0.0);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {episode(10, 90, EpisodeEnd::RefereeAward), std::nullopt}, 20), 0.0);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {episode(10, 90, EpisodeEnd::TimeOver), std::nullopt}, 20), 0.0);
}

TEST(GoalReward, OurGoalCountsUpTo50CyclesAfterTheEnd) {
  const Episode e = episode(10, 90);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {e, GoalEvent{Team::Us, 90}}, 20), 1.0);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {e, GoalEvent{Team::Us, 91}}, 20), 1.0);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {e, GoalEvent{Team::Us, 140}}, 20), 1.0);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {e, GoalEvent{Team::Us, 141}}, 20), 0.0);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {e, GoalEvent{Team::Us, 190}}, 20), 0.0);
}

TEST(GoalReward, TheirGoalCountsUpTo100CyclesAfterTheEnd) {
  const Episode e = episode(10, 90);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {e, GoalEvent{Team::Them, 90}}, 20), -1.0);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {e, GoalEvent{Team::Them, 141}}, 20), -1.0);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {e, GoalEvent{Team::Them, 190}}, 20), -1.0);
  EXPECT_DOUBLE_EQ(rewardOf("goal", {e, GoalEvent{Team::Them, 191}}, 20), 0.0);
}

TEST(EpisodeReward, IsTheCommonValueTheMeanOrTheRewardAtTheBegin) {
  const auto rule = makeRewardRule("remaining_length");
  const EpisodeFacts facts{episode(0, 7), std::nullopt};
  const double same[] = {-1.0 / 7.0, -1.0 / 7.0, -1.0 / 7.0};
  EXPECT_EQ(episodeReward(*rule, facts, same), -1.0 / 7.0);  // exactly, no rounding through a mean
  const double mixed[] = {-0.25, -0.5, -1.0};
  EXPECT_DOUBLE_EQ(episodeReward(*rule, facts, mixed), -1.75 / 3.0);
  EXPECT_DOUBLE_EQ(episodeReward(*rule, facts, {}), -1.0 / 7.0);
}

}  // namespace
}  // namespace pg::learning
