#pragma once
// The reward of an episode of ours, one rule per file (inverse_length_reward.cpp, ...), chosen by the
// learning option `reward` (conf/learning.conf). A rule gives every decision of an episode a reward
// r_t; the learner then moves w by eps * sum_t (r_t - b) e(t) (b = 0, or the running mean of
// reward_baseline.h). A rule that needs what happens after the episode (goal) says how long it waits:
// the episode is then held, decisions and all, until it is settled (pass_learning_agent.h).
// The rules read only the episode as the possession tracker reported it (possession_tracker.h) and,
// for a waiting rule, the first goal after its end: nothing of the world model.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "learning/possession_tracker.h"

namespace pg::learning {

// A goal announced by the referee (play mode goal_l / goal_r), in the observing player's time.
struct GoalEvent {
  Team scorer = Team::Us;
  int cycle = 0;
};

// What a rule may read about one finished episode of ours.
struct EpisodeFacts {
  Episode episode;
  // Only for a rule with waitCycles() > 0: the first goal at or after the episode's end, if it came
  // before the episode was settled (an episode ended by a goal has it at its end cycle).
  std::optional<GoalEvent> first_goal_after;
};

class RewardRule {
 public:
  virtual ~RewardRule() = default;
  virtual std::string_view name() const = 0;
  // Cycles after the episode's end in which a later event can still change its reward; 0: the reward
  // is known when the episode ends. The learner holds a waiting episode until the first goal, a period
  // break, the game's end, or until this many cycles have passed (see PassLearningAgent).
  virtual int waitCycles() const { return 0; }
  // r of a decision made in cycle `decision_cycle` (begin <= decision_cycle <= end) of the episode.
  virtual double decisionReward(const EpisodeFacts& facts, int decision_cycle) const = 0;
};

// The episode's reward as reported (episode log, r50) and kept in the running-mean window: the common
// value when every decision got the same r (exactly it, no rounding), their mean otherwise, and the
// reward of a decision at the episode's begin when this midfielder made none.
double episodeReward(const RewardRule& rule, const EpisodeFacts& facts, std::span<const double> decision_rewards);

// The rules, one registration line each (reward_registry.cpp); each factory lives in the rule's file.
std::unique_ptr<RewardRule> makeInverseLengthReward();
std::unique_ptr<RewardRule> makeRemainingLengthReward();
std::unique_ptr<RewardRule> makeTerritoryReward();
std::unique_ptr<RewardRule> makeGoalReward();

// The default: the paper's r = -1/L.
inline constexpr const char* kDefaultReward = "inverse_length";

// The registered names, in registration order.
std::vector<std::string> rewardRuleNames();
bool isRewardRule(std::string_view name);
// Throws std::invalid_argument naming the known rules for an unknown name.
std::unique_ptr<RewardRule> makeRewardRule(std::string_view name);

}  // namespace pg::learning
