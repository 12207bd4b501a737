// reward = inverse_length, the paper's rule (eq. 6, docs/method.md): every decision of an episode gets
// r = -1/L, L = end - begin. The longer the team kept the ball, the nearer r is to 0. No constant of
// its own; the range is [-1/6, 0) since a kept episode lasts at least six cycles.
#include "learning/reward_rule.h"

namespace pg::learning {
namespace {

class InverseLengthReward final : public RewardRule {
 public:
  std::string_view name() const override { return "inverse_length"; }
  double decisionReward(const EpisodeFacts& facts, int /*decision_cycle*/) const override {
    // The learner never asks for L <= 0 (such an episode is not learned from).
    return -1.0 / static_cast<double>(facts.episode.length());
  }
};

}  // namespace

std::unique_ptr<RewardRule> makeInverseLengthReward() { return std::make_unique<InverseLengthReward>(); }

}  // namespace pg::learning
