#pragma once
// The base strategy (UvA Trilearn Base 2003 style) as one function from a Situation to an Intent:
//   before kick-off / after a goal: (move) to the kick-off formation;
//   ball kickable: midfielders ask the pass selector, the goalie clears, everyone else shoots at a
//   random corner of the opponent goal;
//   the team's fastest player to the ball intercepts, the goalie only inside its penalty area;
//   our set play: the nearest player takes it, theirs: keep 9.15 m; everyone else goes to its
//   strategic position.
#include <random>

#include "agent/intent.h"
#include "agent/pass_selector.h"
#include "agent/situation.h"
#include "formations/formation.h"

namespace pg {

struct DecisionSettings {
  int set_play_urgency_cycles = 30;  // see isSetPlayTaker
  int goalie_hold_cycles = 5;        // the goalie waits this long with a caught ball, then clears
  double goal_corner_inset = 0.7;    // aim this far inside a goal post
  double teleport_tolerance = 0.5;   // (move) again if farther than this from the formation spot
};

struct DecisionContext {
  const FormationSet& formations;
  PassSelector& passes;
  std::mt19937_64& rng;
  DecisionSettings settings = {};
};

Intent decide(const Situation& s, DecisionContext& context);

// Parts of the decision, exposed for tests.
bool selfInterceptsBall(const Situation& s);
double offsideLineOf(const Situation& s);
// The uniform number whose kick-off position is nearest the centre spot.
int kickOffTaker(const FormationSet& formations);
Vec2 strategicPositionOf(const Situation& s, const FormationSet& formations);
Intent kickableAction(const Situation& s, DecisionContext& context);

}  // namespace pg
