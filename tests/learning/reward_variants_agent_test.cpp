// The reward rules inside the learner: the tracker's ball and scorer fields, the per-decision update,
// and how the goal rule's episodes wait for their reward (pass_learning_agent.h).
#include <gtest/gtest.h>

#include <vector>

#include "learning/pass_learning_agent.h"
#include "temp_dir.h"

namespace pg::learning {
namespace {

using testing::TempDir;

PossessionObservation at(int cycle, NearestToBall nearest, double ball_x, PlayMode mode = PlayMode::PlayOn) {
  return {cycle, nearest, mode, Side::Left, Vec2{ball_x, 1.0}};
}

TEST(PossessionTrackerBall, EpisodesCarryTheBallWhereTheyBeganAndWereLost) {
  PossessionTracker tracker;
  std::optional<Episode> began, ended;
  for (int c = 1; c <= 10; ++c)
    if (auto u = tracker.observe(at(c, NearestToBall::Us, -10.0 + c)); u.began) began = u.began;
  ASSERT_TRUE(began);
  EXPECT_EQ(began->begin, 1);
  ASSERT_TRUE(began->ball_at_begin);
  EXPECT_DOUBLE_EQ(began->ball_at_begin->x(), -9.0);  // the run's first cycle
  for (int c = 11; c <= 20; ++c)
    if (auto u = tracker.observe(at(c, NearestToBall::Them, 10.0 + c)); u.ended) ended = u.ended;
  ASSERT_TRUE(ended);
  EXPECT_EQ(ended->end, 11);
  ASSERT_TRUE(ended->ball_at_begin && ended->ball_at_end);
  EXPECT_DOUBLE_EQ(ended->ball_at_begin->x(), -9.0);
  EXPECT_DOUBLE_EQ(ended->ball_at_end->x(), 21.0);  // the first cycle of their run, not when it was seen
  EXPECT_FALSE(ended->scored_by);
}

TEST(PossessionTrackerBall, AnUnknownBallKeepsTheLastKnownPosition) {
  PossessionTracker tracker;
  tracker.observe(at(1, NearestToBall::Unknown, 30.0));
  std::optional<Episode> began;
  for (int c = 2; c <= 8; ++c) {
    PossessionObservation o{c, NearestToBall::Us, PlayMode::PlayOn, Side::Left, std::nullopt};
    if (auto u = tracker.observe(o); u.began) began = u.began;
  }
  ASSERT_TRUE(began && began->ball_at_begin);
  EXPECT_DOUBLE_EQ(began->ball_at_begin->x(), 30.0);
  const auto closed = tracker.close(9, EpisodeEnd::GameEnd);
  ASSERT_TRUE(closed && closed->ball_at_end);
  EXPECT_DOUBLE_EQ(closed->ball_at_end->x(), 30.0);
}

TEST(PossessionTrackerBall, AGoalNamesItsScorerWithOrWithoutAnOpenEpisode) {
  PossessionTracker tracker;
  for (int c = 1; c <= 8; ++c) tracker.observe(at(c, NearestToBall::Us, 40.0));
  const auto goal = tracker.observe(at(9, NearestToBall::Us, 52.6, PlayMode::GoalLeft));
  ASSERT_TRUE(goal.ended);
  EXPECT_EQ(goal.ended->reason, EpisodeEnd::Goal);
  EXPECT_EQ(goal.ended->scored_by, Team::Us);
  EXPECT_EQ(goal.goal, Team::Us);
  // Playing on the right, goal_l is the opponent's goal; no episode is open after the restart.
  PossessionTracker right;
  const auto u = right.observe({5, NearestToBall::Them, PlayMode::GoalLeft, Side::Right, Vec2{-52.6, 0.0}});
  EXPECT_FALSE(u.ended);
  EXPECT_EQ(u.goal, Team::Them);
  EXPECT_FALSE(right.observe({6, NearestToBall::Them, PlayMode::GoalLeft, Side::Right, std::nullopt}).goal);
}

TEST(ReinforceLearnerRewards, PerDecisionRewardsWeighEachEligibility) {
  ReinforceLearner learner(Weights{}, 0.1, RewardBaseline::RunningMean, RecentRewards(std::vector<double>{-0.5}));
  learner.recordDecision(10, {1, 0, 0, 0, 0});
  learner.recordDecision(20, {0, 2, 0, 0, 0});
  learner.recordDecision(30, {1, 1, 0, 0, -1});
  const ClosedEpisode closed = learner.closeEpisode(5, 31);
  ASSERT_EQ(closed.decisions.size(), 3u);
  EXPECT_EQ(learner.pendingDecisions(), 0u);
  const double rewards[] = {-0.25, -1.0, 0.5};
  const auto result = learner.learnFrom(closed, rewards, -0.25, true);
  ASSERT_TRUE(result.applied);
  EXPECT_DOUBLE_EQ(result.baseline, -0.5);
  // eps * sum_t (r_t - b) e(t), b = -0.5: advantages 0.25, -0.5, 1.
  const Weights expected{0.1 * (0.25 + 1.0), 0.1 * (-0.5 * 2 + 1.0), 0.0, 0.0, 0.1 * -1.0};
  for (std::size_t j = 0; j < kHeuristicCount; ++j) EXPECT_DOUBLE_EQ(learner.weights()[j], expected[j]) << j;
  ASSERT_EQ(learner.recentRewards().size(), 2u);
  EXPECT_DOUBLE_EQ(learner.recentRewards().oldestFirst().back(), -0.25);
  EXPECT_THROW(learner.learnFrom(closed, std::vector<double>{1.0}, 1.0, true), std::invalid_argument);
}

TEST(ReinforceLearnerRewards, EqualRewardsGiveExactlyThePapersUpdate) {
  const Weights e1{0.3, -0.7, 0.11, 0.013, -0.9}, e2{0.1, 0.2, -0.3, 0.4, 0.5};
  ReinforceLearner paper(Weights{}, 0.1), rule(Weights{}, 0.1);
  for (ReinforceLearner* l : {&paper, &rule}) {
    l->recordDecision(3, e1);
    l->recordDecision(8, e2);
  }
  paper.finishEpisode(1, 30);
  const ClosedEpisode closed = rule.closeEpisode(1, 30);
  const double r = -1.0 / 29.0;
  rule.learnFrom(closed, std::vector<double>{r, r}, r, true);
  EXPECT_EQ(paper.weights(), rule.weights());  // bit for bit: the digests of a default run stay
}

// --- the agent -------------------------------------------------------------------------------

LearningOptions optionsWith(const TempDir& dir, const char* reward) {
  LearningOptions o;
  o.policy = PolicyMode::Learn;
  o.weights_dir = dir.path() / "weights";
  o.episode_log = "none";
  o.reward = reward;
  return o;
}

WorldView viewAt(int cycle) {
  WorldView v;
  v.current_cycle = cycle;
  v.self_unum = 7;
  v.self_position = {0, 0};
  v.teammates = {{6, Vec2{-15, 10}, cycle - 3}, {9, Vec2{25, -5}, cycle}};
  v.opponents = {{4, Vec2{10, -3}, cycle}};
  return v;
}

std::vector<EpisodeReport> feed(PassLearningAgent& agent, int from, int to, NearestToBall nearest, double ball_x = 0.0,
                                PlayMode mode = PlayMode::PlayOn) {
  std::vector<EpisodeReport> all;
  for (int c = from; c <= to; ++c)
    for (auto& r : agent.observe(at(c, nearest, ball_x, mode))) all.push_back(r);
  return all;
}

// An episode of ours from cycle 1 to 31 with one decision at cycle 10; returns the agent's state after
// their run has lasted six cycles (the tracker reports the end at cycle 36).
std::vector<EpisodeReport> oneEpisode(PassLearningAgent& agent, std::mt19937_64& rng) {
  feed(agent, 1, 9, NearestToBall::Us);
  agent.choosePass(viewAt(10), rng);
  feed(agent, 10, 30, NearestToBall::Us);
  return feed(agent, 31, 36, NearestToBall::Them);
}

TEST(GoalRewardAgent, WaitsAHundredCyclesThenSettlesWithZero) {
  TempDir dir;
  PassLearningAgent agent(optionsWith(dir, "goal"), 7);
  std::mt19937_64 rng(3);
  EXPECT_TRUE(oneEpisode(agent, rng).empty());
  EXPECT_EQ(agent.waitingEpisodes(), 1u);
  EXPECT_TRUE(feed(agent, 37, 131, NearestToBall::Them).empty());  // end 31 + 100: a goal could still count
  const auto settled = feed(agent, 132, 132, NearestToBall::Them);
  ASSERT_EQ(settled.size(), 1u);
  EXPECT_EQ(settled[0].episode.end, 31);
  EXPECT_DOUBLE_EQ(settled[0].reward, 0.0);
  EXPECT_TRUE(settled[0].learned);
  EXPECT_EQ(agent.weights(), Weights{});  // r = 0 moves nothing
  EXPECT_EQ(agent.waitingEpisodes(), 0u);
}

TEST(GoalRewardAgent, OurGoalWithinFiftyCyclesRewardsEveryWaitingEpisode) {
  TempDir dir;
  PassLearningAgent agent(optionsWith(dir, "goal"), 7);
  std::mt19937_64 rng(3);
  oneEpisode(agent, rng);
  // A second episode of ours, 40..60, then theirs again: two episodes wait.
  feed(agent, 37, 39, NearestToBall::Them);
  feed(agent, 40, 45, NearestToBall::Us);
  agent.choosePass(viewAt(46), rng);
  feed(agent, 46, 60, NearestToBall::Us);
  feed(agent, 61, 70, NearestToBall::Them);
  EXPECT_EQ(agent.waitingEpisodes(), 2u);
  // Our goal at 81: 50 cycles after the first episode's end (31), 20 after the second's (61).
  const auto settled = feed(agent, 71, 81, NearestToBall::Us, 30.0, PlayMode::PlayOn);
  EXPECT_TRUE(settled.empty());
  const auto goal = agent.observe(at(82, NearestToBall::Us, 52.6, PlayMode::GoalLeft));
  ASSERT_EQ(goal.size(), 3u);  // the two waiting ones, oldest first, and ours from 71 that the goal ended
  EXPECT_EQ(goal[0].episode.end, 31);
  EXPECT_DOUBLE_EQ(goal[0].reward, 0.0);  // 82 - 31 = 51 > 50
  EXPECT_EQ(goal[1].episode.end, 61);
  EXPECT_DOUBLE_EQ(goal[1].reward, 1.0);
  EXPECT_TRUE(goal[1].learned);
  EXPECT_EQ(goal[2].episode.reason, EpisodeEnd::Goal);
  EXPECT_DOUBLE_EQ(goal[2].reward, 1.0);
  EXPECT_FALSE(goal[2].learned);  // no decision of this midfielder in it
  EXPECT_NE(agent.weights(), Weights{});
}

TEST(GoalRewardAgent, TheirGoalAHundredCyclesLaterPunishesWithEpsTimesEligibility) {
  TempDir dir;
  // The expected update, r = -1, b = 0, one decision: eps * -1 * e(10). A twin with the paper's rule
  // and the same draws has the same eligibility and moved w by eps * (-1/30) * e.
  PassLearningAgent twin(optionsWith(dir, "inverse_length"), 7);
  std::mt19937_64 twin_rng(3);
  oneEpisode(twin, twin_rng);
  Weights expected = twin.weights();
  for (double& w : expected) w *= 30.0;
  ASSERT_NE(expected, Weights{});

  PassLearningAgent agent(optionsWith(dir, "goal"), 7);
  std::mt19937_64 rng(3);
  oneEpisode(agent, rng);
  EXPECT_TRUE(feed(agent, 37, 130, NearestToBall::Them, -40.0).empty());
  const auto goal = agent.observe(at(131, NearestToBall::Them, -52.6, PlayMode::GoalRight));  // 31 + 100
  ASSERT_EQ(goal.size(), 1u);
  EXPECT_DOUBLE_EQ(goal[0].reward, -1.0);
  for (std::size_t j = 0; j < kHeuristicCount; ++j) EXPECT_NEAR(agent.weights()[j], expected[j], 1e-12) << j;
}

TEST(GoalRewardAgent, HalfTimeAndTheGameEndSettleWithZero) {
  TempDir dir;
  PassLearningAgent agent(optionsWith(dir, "goal"), 7);
  std::mt19937_64 rng(3);
  oneEpisode(agent, rng);
  const auto half = feed(agent, 40, 40, NearestToBall::Them, 0.0, PlayMode::BeforeKickOff);
  ASSERT_EQ(half.size(), 1u);
  EXPECT_DOUBLE_EQ(half[0].reward, 0.0);
  EXPECT_EQ(agent.waitingEpisodes(), 0u);

  TempDir dir2;
  PassLearningAgent ending(optionsWith(dir2, "goal"), 7);
  std::mt19937_64 rng2(3);
  oneEpisode(ending, rng2);
  feed(ending, 37, 44, NearestToBall::Us);  // our run from 37: an episode of ours open at the end
  const auto reports = ending.endGameReports(45);
  ASSERT_EQ(reports.size(), 2u);
  EXPECT_EQ(reports[0].episode.end, 31);
  EXPECT_EQ(reports[1].episode.reason, EpisodeEnd::GameEnd);
  EXPECT_TRUE(ending.endGameReports(46).empty());
  const auto saved = loadWeights(weightsPath(dir2.path() / "weights", 7), 7);
  ASSERT_TRUE(saved);
  EXPECT_EQ(saved->episodes_learned, 1);  // the waiting episode with the decision
}

TEST(TerritoryRewardAgent, LearnsFromTheBallsGain) {
  TempDir dir;
  PassLearningAgent agent(optionsWith(dir, "territory"), 7);
  PassLearningAgent paper(optionsWith(dir, "inverse_length"), 7);
  std::mt19937_64 rng(5), rng2(5);
  for (PassLearningAgent* a : {&agent, &paper}) {
    auto& r = a == &agent ? rng : rng2;
    feed(*a, 1, 9, NearestToBall::Us, -20.0);  // kept from cycle 1 at x = -20
    a->choosePass(viewAt(10), r);
    feed(*a, 10, 30, NearestToBall::Us, 0.0);
  }
  std::vector<EpisodeReport> t, p;
  for (int c = 31; c <= 36; ++c) {
    for (auto& r : agent.observe(at(c, NearestToBall::Them, 6.25))) t.push_back(r);
    for (auto& r : paper.observe(at(c, NearestToBall::Them, 6.25))) p.push_back(r);
  }
  ASSERT_EQ(t.size(), 1u);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_DOUBLE_EQ(t[0].reward, 0.5);  // (6.25 - -20) / 52.5
  // Same eligibility, r = 0.5 against -1/30: the update is -15 times the paper's.
  for (std::size_t j = 0; j < kHeuristicCount; ++j)
    EXPECT_NEAR(agent.weights()[j], -15.0 * paper.weights()[j], 1e-12) << j;
}

TEST(RemainingLengthRewardAgent, EachDecisionGetsItsOwnRemainingLength) {
  TempDir dir;
  PassLearningAgent agent(optionsWith(dir, "remaining_length"), 7);
  std::mt19937_64 rng(9);
  feed(agent, 1, 9, NearestToBall::Us);
  agent.choosePass(viewAt(10), rng);  // L_t = 31 - 10 = 21
  feed(agent, 10, 25, NearestToBall::Us);
  agent.choosePass(viewAt(26), rng);  // L_t = 5
  feed(agent, 26, 30, NearestToBall::Us);
  const auto reports = feed(agent, 31, 36, NearestToBall::Them);
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].decisions, 2u);
  EXPECT_DOUBLE_EQ(reports[0].reward, (-1.0 / 21.0 - 1.0 / 5.0) / 2.0);
}

TEST(RewardOption, AnUnknownRuleIsRefusedAtStart) {
  TempDir dir;
  LearningOptions o = optionsWith(dir, "inverse_length");
  o.reward = "longest";
  EXPECT_THROW(PassLearningAgent(o, 7), LearningOptionsError);
  LearningOptions parsed;
  applyLearningOption(parsed, "reward", "territory");
  EXPECT_EQ(parsed.reward, "territory");
  EXPECT_THROW(applyLearningOption(parsed, "reward", "score"), LearningOptionsError);
  EXPECT_EQ(LearningOptions{}.reward, "inverse_length");
}

}  // namespace
}  // namespace pg::learning
