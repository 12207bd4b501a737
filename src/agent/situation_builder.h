#pragma once
// Copies what the decision needs out of the world model (the only place the decision touches it).
#include "agent/situation.h"
#include "learning/world_view.h"
#include "worldmodel/world_model.h"

namespace pg {

// Ball confidence needed to act on the ball's position rather than look for it.
inline constexpr double kBallKnownConfidence = 0.85;

Situation situationFrom(const WorldModel& wm, int cycles_in_mode);

// The learner's snapshot: every known teammate (self excluded) and opponent.
learning::WorldView worldViewFrom(const Situation& s);

}  // namespace pg
