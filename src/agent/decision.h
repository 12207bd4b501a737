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

// Which team's rules decide: this project's own (decision.cpp) or UvA Trilearn Base 2003's deMeer5
// and deMeer5_goalie (demeer5.cpp).
enum class BaseStrategy { PassGrad, DeMeer5 };

struct DecisionSettings {
  BaseStrategy strategy = BaseStrategy::PassGrad;
  // Strategic positions by UvA's WorldModel::getStrategicPosition (dead-ball ball shifts, fastest-player
  // possession test, 1.5 m offside margin, |y| <= 27.2) instead of strategicPositionOf; deMeer5 only.
  bool uva_strategic_position = false;
  // The formation's pass learners choose passes when the ball is theirs (false: nobody passes, every
  // field player in possession shoots, as in UvA's deMeer5).
  bool learners_pass = true;
  int set_play_urgency_cycles = 30;  // see isSetPlayTaker
  int goalie_hold_cycles = 5;        // the goalie waits this long with a caught ball, then clears
  double goal_corner_inset = 0.7;    // aim this far inside a goal post
  double teleport_tolerance = 0.5;   // (move) again if farther than this from the formation spot

  // Base-team settings of the profiles (conf/profiles/*.conf); the defaults are profile passgrad's.
  // The goalie catches a catchable ball that a teammate played last (the referee then calls a back
  // pass: an indirect free kick for them), as UvA's deMeer5_goalie does; else it kicks it away.
  bool goalie_catches_teammates_ball = false;
  // The goalkeeper is among a midfielder's pass receivers (UvA's OBJECT_SET_TEAMMATES) or not
  // (OBJECT_SET_TEAMMATES_NO_GOALIE).
  bool pass_to_goalie = true;
  // While our team has the ball in play, positions are computed for a ball this far further forward
  // (UvA: WorldModel::getStrategicPosition, ball x + 5).
  double possession_shift = 0.0;
  // While our team has the ball, a player behind it may go up to the ball's x even if the offside
  // margin would keep it further back (UvA: WorldModel::getStrategicPosition, dMaxX).
  bool max_x_to_ball_when_ours = false;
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
Vec2 strategicPositionOf(const Situation& s, const FormationSet& formations, const DecisionSettings& settings = {});
// Whether the player nearest to the ball (self included) is one of ours, among the known players.
bool ballNearestToUs(const Situation& s);
// The situation the pass selector chooses from: the teammates that are pass receivers.
Situation passOptionsOf(const Situation& s, const DecisionSettings& settings);
Intent kickableAction(const Situation& s, DecisionContext& context);

}  // namespace pg
