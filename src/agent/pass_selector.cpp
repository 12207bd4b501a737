#include "agent/pass_selector.h"

namespace pg {

PassDecision UniformPassSelector::choose(const Situation& situation, std::mt19937_64& rng) {
  const std::size_t options = situation.teammates.size() + 1;  // + self
  std::uniform_int_distribution<std::size_t> pick(0, options - 1);
  const std::size_t k = pick(rng);
  if (k == situation.teammates.size()) return PassDecision{true, situation.self_unum, situation.self_pos};
  const KnownPlayer& mate = situation.teammates[k];
  return PassDecision{false, mate.unum, mate.pos};
}

}  // namespace pg
