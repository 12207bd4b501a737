// The REINFORCE update of eq. 6 and a synthetic bandit on which it must learn the better action.
#include "learning/reinforce_learner.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <vector>

namespace pg::learning {
namespace {

TEST(ReinforceLearner, UpdateIsEpsilonTimesRewardTimesSummedEligibility) {
  ReinforceLearner learner(Weights{1, 0, 0, 0, -1}, 0.1);
  learner.recordDecision(12, Weights{0.5, -0.2, 0, 1, 0});
  learner.recordDecision(15, Weights{0.1, 0.4, 0, -3, 2});
  const auto result = learner.finishEpisode(10, 30);  // L = 20, r = -0.05
  EXPECT_TRUE(result.applied);
  EXPECT_EQ(result.decisions, 2u);
  EXPECT_DOUBLE_EQ(result.reward, -0.05);
  const Weights expected{1 + 0.1 * -0.05 * 0.6, 0.1 * -0.05 * 0.2, 0, 0.1 * -0.05 * -2, -1 + 0.1 * -0.05 * 2};
  for (std::size_t j = 0; j < kHeuristicCount; ++j) EXPECT_DOUBLE_EQ(learner.weights()[j], expected[j]) << j;
  EXPECT_EQ(learner.pendingDecisions(), 0u);
}

TEST(ReinforceLearner, OnlyDecisionsInsideTheEpisodeCount) {
  ReinforceLearner learner(Weights{}, 1.0);
  learner.recordDecision(5, Weights{100, 0, 0, 0, 0});   // before the episode: belongs to none
  learner.recordDecision(10, Weights{1, 0, 0, 0, 0});    // at begin
  learner.recordDecision(20, Weights{1, 0, 0, 0, 0});    // at end
  learner.recordDecision(21, Weights{7, 0, 0, 0, 0});    // after: kept for a later episode
  const auto result = learner.finishEpisode(10, 20);
  EXPECT_EQ(result.decisions, 2u);
  EXPECT_DOUBLE_EQ(learner.weights()[0], -0.1 * 2);
  EXPECT_EQ(learner.pendingDecisions(), 1u);
  learner.discardUpTo(21);
  EXPECT_EQ(learner.pendingDecisions(), 0u);
}

TEST(ReinforceLearner, NoDecisionOrZeroLengthMeansNoUpdate) {
  ReinforceLearner learner(Weights{1, 2, 3, 4, 5}, 0.1);
  auto none = learner.finishEpisode(0, 50);
  EXPECT_FALSE(none.applied);
  EXPECT_DOUBLE_EQ(none.reward, -0.02);
  learner.recordDecision(7, Weights{1, 1, 1, 1, 1});
  const auto zero = learner.finishEpisode(7, 7);  // L = 0: r undefined, guarded
  EXPECT_FALSE(zero.applied);
  EXPECT_EQ(zero.decisions, 1u);
  EXPECT_EQ(zero.reward, 0.0);
  EXPECT_EQ(learner.weights(), (Weights{1, 2, 3, 4, 5}));
  learner.recordDecision(9, Weights{1, 1, 1, 1, 1});
  EXPECT_FALSE(learner.finishEpisode(0, 20, /*learn=*/false).applied);
  EXPECT_EQ(learner.weights(), (Weights{1, 2, 3, 4, 5}));
  EXPECT_THROW(ReinforceLearner(Weights{}, -0.1), std::invalid_argument);
}

// A one-state task: three actions with fixed heuristic vectors; action 0 always keeps the ball
// longer (L = 40, r = -1/40) than the others (L = 8, r = -1/8). With T = 10 and eps = 0.1 from w = 0,
// REINFORCE must make action 0 the likely choice.
TEST(ReinforceLearner, LearnsTheActionWithTheSmallerPenaltyInABandit) {
  const std::vector<HeuristicValues> actions{{9, 8, 7, 6, 9}, {4, 8, 7, 6, 5}, {6, 3, 7, 6, 5}};
  const double t = 10.0;
  ReinforceLearner learner(Weights{}, 0.1);
  std::mt19937_64 rng(99);
  const double initial = boltzmannProbabilities(actions, learner.weights(), t)[0];
  EXPECT_NEAR(initial, 1.0 / 3.0, 1e-12);
  int cycle = 0;
  for (int episode = 0; episode < 8000; ++episode) {
    const auto p = boltzmannProbabilities(actions, learner.weights(), t);
    const std::size_t a = sampleAction(p, rng);
    learner.recordDecision(cycle + 1, eligibility(actions, p, a, t));
    const int length = a == 0 ? 40 : 8;
    learner.finishEpisode(cycle, cycle + length);
    cycle += length + 1;
  }
  const double learned = boltzmannProbabilities(actions, learner.weights(), t)[0];
  EXPECT_GT(learned, 0.9);
}

}  // namespace
}  // namespace pg::learning
