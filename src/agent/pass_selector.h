#pragma once
// The pass choice of a midfielder in control of the ball: a pass to a known teammate or "self"
// (dribble). The learning module's PassLearningAgent makes it in the real team; a uniform choice is
// the fallback (and equals the paper's random-pass team).
#include <random>

#include "agent/situation.h"
#include "common/geom/vector2.h"

namespace pg {

struct PassDecision {
  bool dribble = true;
  int receiver_unum = 0;       // 0: receiver number not known (then kick to `target`)
  Vec2 target = Vec2::Zero();  // receiver position, own frame
};

class PassSelector {
 public:
  virtual ~PassSelector() = default;
  virtual PassDecision choose(const Situation& situation, std::mt19937_64& rng) = 0;
};

// Uniform among the known teammates and self.
class UniformPassSelector final : public PassSelector {
 public:
  PassDecision choose(const Situation& situation, std::mt19937_64& rng) override;
};

}  // namespace pg
