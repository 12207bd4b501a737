// reward = territory: how far the team carried the ball toward the opponent goal while it kept it.
// r = clip((x_end - x_begin) / 52.5, -1, 1) for every decision of the episode, x in the own frame (we
// attack +x), x_begin where the team began to keep the ball, x_end where it lost it (the first cycle
// of the opponent's keeping, or where the referee stopped play). An episode that ends in a goal of
// ours counts as reaching the goal line, x_end = +52.5; one that ends in a goal against us (an own
// goal, or a shot before the opponent's run had lasted six cycles), as x_end = -52.5, the same rule
// mirrored. Unlike -1/L it can be positive: an episode that gains ground is rewarded, one that gives
// ground away punished, whatever its length.
#include <algorithm>

#include "learning/reward_rule.h"

namespace pg::learning {
namespace {

// Half the field's length (105 m / 2), the goal line's x: a gain of half the field, e.g. from the
// centre circle to the goal, is the full reward 1. Clipping at +-1 keeps a rare gain from our own
// goal line to theirs (x from -52.5 to 52.5, 2 before the clip) from weighing as two episodes, so the
// reward's scale matches the goal rule's.
constexpr double kHalfFieldLength = 52.5;

double endX(const Episode& e) {
  if (e.reason == EpisodeEnd::Goal && e.scored_by == Team::Us) return kHalfFieldLength;
  if (e.reason == EpisodeEnd::Goal && e.scored_by == Team::Them) return -kHalfFieldLength;
  return e.ball_at_end->x();
}

class TerritoryReward final : public RewardRule {
 public:
  std::string_view name() const override { return "territory"; }
  double decisionReward(const EpisodeFacts& facts, int /*decision_cycle*/) const override {
    const Episode& e = facts.episode;
    const bool goal = e.reason == EpisodeEnd::Goal && e.scored_by.has_value();
    // Without a ball position (the player never knew where it was) there is no gain to measure: 0,
    // the reward that moves no weight.
    if (!e.ball_at_begin || (!goal && !e.ball_at_end)) return 0.0;
    return std::clamp((endX(e) - e.ball_at_begin->x()) / kHalfFieldLength, -1.0, 1.0);
  }
};

}  // namespace

std::unique_ptr<RewardRule> makeTerritoryReward() { return std::make_unique<TerritoryReward>(); }

}  // namespace pg::learning
