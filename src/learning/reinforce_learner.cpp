#include "learning/reinforce_learner.h"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace pg::learning {

ReinforceLearner::ReinforceLearner(const Weights& initial, double learning_rate, RewardBaseline baseline,
                                   RecentRewards recent)
    : weights_(initial), learning_rate_(learning_rate), baseline_(baseline), recent_(std::move(recent)) {
  if (!(learning_rate >= 0.0)) throw std::invalid_argument("learning rate must be >= 0");
}

void ReinforceLearner::recordDecision(int cycle, const Weights& eligibility) {
  pending_.push_back({cycle, eligibility});
}

EpisodeUpdateResult ReinforceLearner::finishEpisode(int begin, int end, bool learn) {
  EpisodeUpdateResult result;
  Weights sum{};
  for (const Decision& d : pending_) {
    if (d.cycle < begin || d.cycle > end) continue;
    ++result.decisions;
    for (std::size_t j = 0; j < kHeuristicCount; ++j) sum[j] += d.eligibility[j];
  }
  discardUpTo(end);
  const int length = end - begin;
  // Guard: L <= 0 cannot come from the tracker (a kept run lasts > 5 cycles), but if it does the
  // reward -1/L is undefined or of the wrong sign, so the episode is not learned from.
  if (length <= 0) return result;
  result.reward = -1.0 / static_cast<double>(length);
  if (!learn || result.decisions == 0) return result;
  // b is read before this episode's r joins the window: it must not depend on the current episode,
  // or E[(r - b) e] would no longer equal E[r e].
  if (baseline_ == RewardBaseline::RunningMean) result.baseline = recent_.mean();
  const double advantage = result.reward - result.baseline;
  for (std::size_t j = 0; j < kHeuristicCount; ++j) {
    result.delta[j] = learning_rate_ * advantage * sum[j];
    weights_[j] += result.delta[j];
  }
  // The window holds the episodes this midfielder learned from (it made a decision in them, L > 0):
  // b estimates the mean r of exactly the episodes whose r multiplies an eligibility. Episodes
  // without its decisions (another player's passes, set plays) follow another reward distribution
  // and change no weight. The window is kept with `none` too, so that a run switched to
  // running_mean later starts from its real recent rewards.
  recent_.add(result.reward);
  result.applied = true;
  return result;
}

void ReinforceLearner::discardUpTo(int cycle) {
  std::erase_if(pending_, [cycle](const Decision& d) { return d.cycle <= cycle; });
}

}  // namespace pg::learning
