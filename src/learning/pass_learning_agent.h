#pragma once
// The learner as the player agent sees it, kept apart from behaviours (keepaway style): the agent asks
// for a pass choice when a midfielder controls the ball, reports the possession state once per cycle,
// and tells it when the game ends. Learning, weights files and the episode log live behind this class.
#include <cstddef>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "learning/boltzmann_policy.h"
#include "learning/decision_log.h"
#include "learning/episode_log.h"
#include "learning/learning_options.h"
#include "learning/possession_tracker.h"
#include "learning/reinforce_learner.h"
#include "learning/reward_rule.h"
#include "learning/weights_store.h"
#include "learning/world_view.h"

namespace pg::learning {

// What the midfielder decided: a pass to one of the view's teammates, or "self" (dribble).
struct ActionChoice {
  bool dribble = false;                // true: the action "self" (pass from and to the passer)
  std::optional<std::size_t> teammate_index;  // index into WorldView::teammates when passing
  std::optional<int> receiver_unum;    // the receiver's number when known (self_unum for a dribble)
  Vec2 target{0.0, 0.0};               // receiver position (own frame); the passer's own for a dribble
  double probability = 0.0;            // pi(a) of the chosen action
};

// What one episode of our team brought, as logged.
struct EpisodeReport {
  Episode episode;
  std::size_t decisions = 0;  // this midfielder's decisions inside the episode
  bool learned = false;       // an update was applied (learn mode, decisions > 0, L > 0)
  // The reward rule's r (reward_rule.h): -1/L for the paper's rule; with per-decision rewards the mean
  // over this midfielder's decisions, with none of them the reward a decision at the begin would get.
  // 0 when L <= 0.
  double reward = 0.0;
  double baseline = 0.0;      // the b of the update (reward_baseline = running_mean), else 0
  Weights weights_after{};
};

class PassLearningAgent {
 public:
  // Loads the midfielder's weights file in learn/greedy mode (throws WeightsFileError for a
  // malformed file, and in greedy mode also for a missing one), opens the episode log.
  PassLearningAgent(const LearningOptions& options, int self_unum);
  ~PassLearningAgent();
  PassLearningAgent(const PassLearningAgent&) = delete;
  PassLearningAgent& operator=(const PassLearningAgent&) = delete;

  // Chooses among the view's teammates and self with the Boltzmann policy; `rng` is the caller's
  // seeded generator. Records the decision (eligibility) for the current episode.
  ActionChoice choosePass(const WorldView& view, std::mt19937_64& rng);

  // Feeds the possession tracker once per cycle; when an episode of our team is settled, applies the
  // update (learn mode), writes the log row, saves every N episodes, and reports it. With an immediate
  // reward rule an episode is settled when it ends; with a waiting one (goal) later (see below), and a
  // goal can settle several in one cycle: observe returns all of them, oldest first, observeCycle the
  // first (all that the paper's rule can ever give).
  std::vector<EpisodeReport> observe(const PossessionObservation& observation);
  std::optional<EpisodeReport> observeCycle(const PossessionObservation& observation);

  // Closes an open episode at `cycle` (learning from it), settles every waiting episode, counts the
  // game and saves the weights. Calling it again is harmless. Returns the report of the episode open
  // at the end, if it was ours; endGameReports also those that were waiting, oldest first.
  std::optional<EpisodeReport> endGame(int cycle);
  std::vector<EpisodeReport> endGameReports(int cycle);

  // Episodes of ours that ended but wait for their reward (only with a waiting rule).
  std::size_t waitingEpisodes() const { return waiting_.size(); }
  const RewardRule& rewardRule() const { return *reward_; }

  PolicyMode mode() const { return options_.policy; }
  double temperature() const;  // the T actually used by the current mode
  const Weights& weights() const { return learner_.weights(); }
  const WeightsRecord& record() const { return record_; }
  const PossessionTracker& tracker() const { return tracker_; }

 private:
  struct WaitingEpisode {
    Episode episode;
    ClosedEpisode closed;
  };
  // An episode of ours ended: settles it now or, for a waiting rule, keeps it in waiting_.
  void finish(const Episode& episode, std::vector<EpisodeReport>& reports);
  // Settles the waiting episodes that `goal` (if any) or the clock at `cycle` decides.
  void settleWaiting(int cycle, const std::optional<GoalEvent>& goal, bool period_break,
                     std::vector<EpisodeReport>& reports);
  EpisodeReport settle(const Episode& episode, const ClosedEpisode& closed, const std::optional<GoalEvent>& goal);
  void save();

  LearningOptions options_;
  int self_unum_;
  WeightsRecord record_;
  ReinforceLearner learner_;
  std::unique_ptr<RewardRule> reward_;
  std::vector<WaitingEpisode> waiting_;  // oldest first
  PossessionTracker tracker_;
  std::unique_ptr<EpisodeLog> log_;
  std::unique_ptr<DecisionLog> decisions_log_;
  std::unique_ptr<EpisodeLog> game_episodes_log_;  // the episodes beside the decision log (one game's)
  PlayMode last_mode_ = PlayMode::Unknown;
  std::size_t episodes_since_save_ = 0;
  bool game_ended_ = false;
};

}  // namespace pg::learning
