// reward = remaining_length: per-decision credit on the paper's scale. A decision made in cycle t gets
// r_t = -1/L_t with L_t = end - t, the cycles the ball stayed ours from that decision on, so a pass that
// loses the ball soon after it is blamed, and the passes that came before it (which kept the ball
// longer) much less. For a decision at the episode's begin it is the paper's -1/L.
#include <algorithm>

#include "learning/reward_rule.h"

namespace pg::learning {
namespace {

// A decision in the episode's last cycle (t = end: the ball was lost in the cycle of the kick) has
// L_t = 0; it counts as one cycle, the shortest possession there is, so its r = -1 is the worst of the
// rule and stays finite. Any other floor would be a made-up number; 1 is the unit of L.
constexpr int kShortestRemaining = 1;

class RemainingLengthReward final : public RewardRule {
 public:
  std::string_view name() const override { return "remaining_length"; }
  double decisionReward(const EpisodeFacts& facts, int decision_cycle) const override {
    const int remaining = std::max(facts.episode.end - decision_cycle, kShortestRemaining);
    return -1.0 / static_cast<double>(remaining);
  }
};

}  // namespace

std::unique_ptr<RewardRule> makeRemainingLengthReward() { return std::make_unique<RemainingLengthReward>(); }

}  // namespace pg::learning
