#pragma once
// The pass choice made by the learning module's PassLearningAgent (one per midfielder).
#include "agent/pass_selector.h"
#include "learning/pass_learning_agent.h"

namespace pg {

class LearnedPassSelector final : public PassSelector {
 public:
  explicit LearnedPassSelector(learning::PassLearningAgent& learner) : learner_(learner) {}
  PassDecision choose(const Situation& situation, std::mt19937_64& rng) override;

 private:
  learning::PassLearningAgent& learner_;
};

}  // namespace pg
