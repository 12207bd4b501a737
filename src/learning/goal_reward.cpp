// reward = goal: did the possession lead to a goal? Every decision of the episode gets
//   +1 if we score before the episode ends (the goal ends it) or within kOurGoalWindow cycles after,
//   -1 if the opponent scores within kTheirGoalWindow cycles after it ends (or its goal ends it),
//    0 otherwise.
// The first goal at or after the episode's end decides: after it play restarts with a kick-off, so a
// later goal is no consequence of the episode (this also settles the case "we score after 30 cycles,
// they score after 90", which the two windows alone would give both signs). A period break (half
// time, time over, the game's end) settles a waiting episode with 0 for the same reason.
// How the learner waits: waitCycles() = kTheirGoalWindow. PassLearningAgent keeps the finished
// episode with its decisions' eligibilities and settles it at the first goal, at a period break, or
// once more than kTheirGoalWindow cycles have passed since its end, whichever comes first; only then
// are its update, log row and window entry made. An episode ended by a goal is settled at once.
#include "learning/reward_rule.h"

namespace pg::learning {
namespace {

// Both windows are issue 23's, fixed before any run was made with the rule; why they are sensible:
// 50 cycles (5 s) for our goal: about the time a forward pass from midfield needs to become a shot.
// The ball is lost or shot within that: a kicked ball covers at most ~45 m (ball_speed_max 3 m/cycle,
// ball_decay 0.94) and a player runs ~1 m a cycle, so midfield to the opponent goal (about 50 m) takes
// some 50 cycles of play. A goal later than that owes more to the forwards than to the pass choice.
constexpr int kOurGoalWindow = 50;
// 100 cycles for theirs: a ball lost in midfield must be won, carried past our defence and shot by a
// team that starts from its own formation, about twice the way of our attack (our goal is some 50 m
// from where our midfielders lose the ball, and the opponent first has to turn play around). A bad
// pass is thus blamed for a counter-attack that takes longer than our own attacks.
constexpr int kTheirGoalWindow = 100;

class GoalReward final : public RewardRule {
 public:
  std::string_view name() const override { return "goal"; }
  int waitCycles() const override { return kTheirGoalWindow; }
  double decisionReward(const EpisodeFacts& facts, int /*decision_cycle*/) const override {
    const Episode& e = facts.episode;
    if (e.reason == EpisodeEnd::Goal && e.scored_by) return *e.scored_by == Team::Us ? 1.0 : -1.0;
    if (!facts.first_goal_after) return 0.0;
    const int after = facts.first_goal_after->cycle - e.end;
    if (facts.first_goal_after->scorer == Team::Us) return after <= kOurGoalWindow ? 1.0 : 0.0;
    return after <= kTheirGoalWindow ? -1.0 : 0.0;
  }
};

}  // namespace

std::unique_ptr<RewardRule> makeGoalReward() { return std::make_unique<GoalReward>(); }

}  // namespace pg::learning
