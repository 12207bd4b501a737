#pragma once
// REINFORCE with the Boltzmann policy's characteristic eligibility (paper eq. 6): every decision
// stores e_j(t); at the end of an episode of our team, w_j += eps * (r - b) * sum_t e_j(t), r = -1/L,
// b = 0 (RewardBaseline::None, the paper's rule) or the mean of the recent rewards (RunningMean, see
// reward_baseline.h).
#include <cstddef>
#include <vector>

#include "learning/boltzmann_policy.h"
#include "learning/reward_baseline.h"

namespace pg::learning {

struct EpisodeUpdateResult {
  std::size_t decisions = 0;  // decisions of this midfielder inside [begin, end]
  bool applied = false;       // false when there was no decision or L <= 0
  double reward = 0.0;        // -1/L, 0 when L <= 0
  double baseline = 0.0;      // the b subtracted from r (0 unless applied with RunningMean)
  Weights delta{};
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
  EpisodeUpdateResult finishEpisode(int begin, int end, bool learn = true);
  // Forgets decisions up to `cycle` that can no longer belong to an episode of ours.
  void discardUpTo(int cycle);

  const Weights& weights() const { return weights_; }
  double learningRate() const { return learning_rate_; }
  const RecentRewards& recentRewards() const { return recent_; }
  std::size_t pendingDecisions() const { return pending_.size(); }

 private:
  struct Decision {
    int cycle;
    Weights eligibility;
  };
  Weights weights_;
  double learning_rate_;
  RewardBaseline baseline_;
  RecentRewards recent_;
  std::vector<Decision> pending_;
};

}  // namespace pg::learning
