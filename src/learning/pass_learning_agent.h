#pragma once
// The learner as the player agent sees it, kept apart from behaviours (keepaway style): the agent asks
// for a pass choice when a midfielder controls the ball, reports the possession state once per cycle,
// and tells it when the game ends. Learning, weights files and the episode log live behind this class.
#include <cstddef>
#include <memory>
#include <optional>
#include <random>

#include "learning/boltzmann_policy.h"
#include "learning/decision_log.h"
#include "learning/episode_log.h"
#include "learning/learning_options.h"
#include "learning/possession_tracker.h"
#include "learning/reinforce_learner.h"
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
  double reward = 0.0;        // -1/L (0 when L <= 0)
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

  // Feeds the possession tracker once per cycle; when an episode of our team ends, applies the update
  // (learn mode), writes the log row, saves every N episodes, and returns what happened.
  std::optional<EpisodeReport> observeCycle(const PossessionObservation& observation);

  // Closes an open episode at `cycle` (learning from it), counts the game and saves the weights.
  // Calling it again is harmless.
  std::optional<EpisodeReport> endGame(int cycle);

  PolicyMode mode() const { return options_.policy; }
  double temperature() const;  // the T actually used by the current mode
  const Weights& weights() const { return learner_.weights(); }
  const WeightsRecord& record() const { return record_; }
  const PossessionTracker& tracker() const { return tracker_; }

 private:
  std::optional<EpisodeReport> finish(const Episode& episode);
  void save();

  LearningOptions options_;
  int self_unum_;
  WeightsRecord record_;
  ReinforceLearner learner_;
  PossessionTracker tracker_;
  std::unique_ptr<EpisodeLog> log_;
  std::unique_ptr<DecisionLog> decisions_log_;
  std::unique_ptr<EpisodeLog> game_episodes_log_;  // the episodes beside the decision log (one game's)
  std::size_t episodes_since_save_ = 0;
  bool game_ended_ = false;
};

}  // namespace pg::learning
