#pragma once
// Copies what the decision needs out of the world model (the only place the decision touches it).
#include "agent/situation.h"
#include "learning/world_view.h"
#include "worldmodel/world_model.h"

namespace pg {

// Ball confidence needed to act on the ball's position rather than look for it (the default of the
// base-team setting ball-known-confidence; UvA's ball_conf_thr is 0.90).
inline constexpr double kBallKnownConfidence = 0.85;

// Players enter the situation when their confidence is above 0 and at least `known_player_confidence`
// (UvA Trilearn iterates only over players with confidence >= player_conf_thr, 0.85 in its
// player.conf: seen in the last 15 cycles; 0 keeps every player seen in the last 99 cycles).
// uva_races: the intercept estimates UvA's deMeer5 reads (base-team setting strategy = demeer5):
// teammates' in every mode after kick-off, not only in play, and the fastest opponent's
// (WorldModel::getFastestInSetTo over all players, for isBallInOurPossesion and the goalie).
Situation situationFrom(const WorldModel& wm, int cycles_in_mode, double known_player_confidence = 0.0,
                        bool uva_races = false, double ball_known_confidence = kBallKnownConfidence);

// The learner's snapshot: every known teammate (self excluded) and opponent.
learning::WorldView worldViewFrom(const Situation& s);

}  // namespace pg
