#pragma once
// REINFORCE with the Boltzmann policy's characteristic eligibility (paper eq. 6): every decision
// stores e_j(t); at the end of an episode of our team, w_j += eps * (r - b) * sum_t e_j(t), r = -1/L
// (or, with another reward rule, w_j += eps * sum_t (r_t - b) e_j(t), reward_rule.h),
// b = 0 (RewardBaseline::None, the paper's rule) or the mean of the recent rewards (RunningMean, see
// reward_baseline.h).
#include <cstddef>
#include <span>
#include <vector>

#include "learning/boltzmann_policy.h"
#include "learning/reward_baseline.h"

namespace pg::learning {

struct EpisodeUpdateResult {
  std::size_t decisions = 0;  // decisions of this midfielder inside [begin, end]
  bool applied = false;       // false when there was no decision or L <= 0
  double reward = 0.0;        // the episode's reward (-1/L for the paper's rule), 0 when L <= 0
  double baseline = 0.0;      // the b subtracted from r (0 unless applied with RunningMean)
  Weights delta{};
};

// One decision's cycle and eligibility e(t), as recorded.
struct RecordedDecision {
  int cycle = 0;
  Weights eligibility{};
};

// A finished episode taken out of the learner with its decisions (begin <= cycle <= end), so that it
// can wait for its reward (reward_rule.h: the goal rule) while later decisions are recorded.
struct ClosedEpisode {
  int begin = 0;
  int end = 0;
  std::vector<RecordedDecision> decisions;  // in the order they were made
};

class ReinforceLearner {
 public:
  // `recent` is the reward window carried over from earlier games (the weights file).
  ReinforceLearner(const Weights& initial, double learning_rate, RewardBaseline baseline = RewardBaseline::None,
                   RecentRewards recent = {});

  void recordDecision(int cycle, const Weights& eligibility);
  // Learns from the decisions with begin <= cycle <= end (if `learn`), then forgets every decision
  // up to `end` (those before `begin` belonged to no episode). L = end - begin; L <= 0: no update.
  // An applied update then adds r to the recent rewards (in both baseline modes).
  // Same as closeEpisode followed by learnFrom with r = -1/L for every decision (the paper's rule).
  EpisodeUpdateResult finishEpisode(int begin, int end, bool learn = true);
  // Takes the decisions with begin <= cycle <= end out and forgets every decision up to `end`.
  ClosedEpisode closeEpisode(int begin, int end);
  // w_j += eps * sum_t (r_t - b) e_j(t), rewards[t] for episode.decisions[t] (if `learn`, L > 0 and at
  // least one decision). `episode_reward` is the reward reported and added to the recent rewards: the
  // mean of the r_t, or with no decision the rule's reward of the episode. When every r_t equals
  // rewards[0] the sum is computed as (r - b) * sum_t e(t), exactly the arithmetic of finishEpisode.
  // Throws std::invalid_argument when rewards and decisions differ in number.
  EpisodeUpdateResult learnFrom(const ClosedEpisode& episode, std::span<const double> rewards, double episode_reward,
                                bool learn = true);
  // Forgets decisions up to `cycle` that can no longer belong to an episode of ours.
  void discardUpTo(int cycle);

  const Weights& weights() const { return weights_; }
  double learningRate() const { return learning_rate_; }
  const RecentRewards& recentRewards() const { return recent_; }
  std::size_t pendingDecisions() const { return pending_.size(); }

 private:
  using Decision = RecordedDecision;
  Weights weights_;
  double learning_rate_;
  RewardBaseline baseline_;
  RecentRewards recent_;
  std::vector<Decision> pending_;
};

}  // namespace pg::learning
