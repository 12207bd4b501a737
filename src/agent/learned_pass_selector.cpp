#include "agent/learned_pass_selector.h"

#include "agent/situation_builder.h"

namespace pg {

PassDecision LearnedPassSelector::choose(const Situation& situation, std::mt19937_64& rng) {
  const learning::ActionChoice choice = learner_.choosePass(worldViewFrom(situation), rng);
  if (choice.dribble) return PassDecision{true, situation.self_unum, situation.self_pos};
  return PassDecision{false, choice.receiver_unum.value_or(0), choice.target};
}

}  // namespace pg
