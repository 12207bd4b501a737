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
  const ClosedEpisode episode = closeEpisode(begin, end);
  const int length = end - begin;
  const double reward = length > 0 ? -1.0 / static_cast<double>(length) : 0.0;
  const std::vector<double> rewards(episode.decisions.size(), reward);
  return learnFrom(episode, rewards, reward, learn);
}

ClosedEpisode ReinforceLearner::closeEpisode(int begin, int end) {
  ClosedEpisode episode{begin, end, {}};
  for (const Decision& d : pending_)
    if (d.cycle >= begin && d.cycle <= end) episode.decisions.push_back(d);
  discardUpTo(end);
  return episode;
}

EpisodeUpdateResult ReinforceLearner::learnFrom(const ClosedEpisode& episode, std::span<const double> rewards,
                                                double episode_reward, bool learn) {
  if (rewards.size() != episode.decisions.size())
    throw std::invalid_argument("one reward per decision expected");
  EpisodeUpdateResult result;
  result.decisions = episode.decisions.size();
  // Guard: L <= 0 cannot come from the tracker (a kept run lasts > 5 cycles), but if it does the
  // reward -1/L is undefined or of the wrong sign, so the episode is not learned from.
  if (episode.end - episode.begin <= 0) return result;
  result.reward = episode_reward;
  if (!learn || result.decisions == 0) return result;
  // b is read before this episode's r joins the window: it must not depend on the current episode,
  // or E[(r - b) e] would no longer equal E[r e].
  if (baseline_ == RewardBaseline::RunningMean) result.baseline = recent_.mean();
  const bool uniform = std::all_of(rewards.begin(), rewards.end(), [&](double r) { return r == rewards[0]; });
  if (uniform) {
    // The paper's arithmetic, operation for operation: eps * (r - b) * sum_t e_j(t).
    Weights sum{};
    for (const Decision& d : episode.decisions)
      for (std::size_t j = 0; j < kHeuristicCount; ++j) sum[j] += d.eligibility[j];
    const double advantage = rewards[0] - result.baseline;
    for (std::size_t j = 0; j < kHeuristicCount; ++j) result.delta[j] = learning_rate_ * advantage * sum[j];
  } else {
    Weights sum{};
    for (std::size_t t = 0; t < episode.decisions.size(); ++t)
      for (std::size_t j = 0; j < kHeuristicCount; ++j)
        sum[j] += (rewards[t] - result.baseline) * episode.decisions[t].eligibility[j];
    for (std::size_t j = 0; j < kHeuristicCount; ++j) result.delta[j] = learning_rate_ * sum[j];
  }
  for (std::size_t j = 0; j < kHeuristicCount; ++j) weights_[j] += result.delta[j];
  // The window holds the episodes this midfielder learned from (it made a decision in them, L > 0):
  // b estimates the mean r of exactly the episodes whose r multiplies an eligibility. Episodes
  // without its decisions (another player's passes, set plays) follow another reward distribution
  // and change no weight. The window is kept with `none` too, so that a run switched to
  // running_mean later starts from its real recent rewards. With per-decision rewards the entry is
  // the episode's mean r_t, so one entry is still one episode.
  recent_.add(result.reward);
  result.applied = true;
  return result;
}

void ReinforceLearner::discardUpTo(int cycle) {
  std::erase_if(pending_, [cycle](const Decision& d) { return d.cycle <= cycle; });
}

}  // namespace pg::learning
