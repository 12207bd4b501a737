#pragma once
// UvA Trilearn Base 2003's way of running to a point (WorldModel::predictCommandToMoveToPos with
// predictCommandTurnTowards and getPowerForDash), stated on a player state rather than on the world
// model, so that the same rule gives both the command of this cycle and UvA's own forecast of where a
// run of several such commands ends (its interceptor simulates one run per candidate point;
// uva_interception_point.h).
#include "worldmodel/command.h"
#include "worldmodel/objects.h"

namespace pg::skills {

// UvA's getPowerForDash: the power that covers the along-body part of `to_target` in `cycles`
// cycles (at most player_speed_max), less the speed already along the body, with the server's
// default dash_power_rate and the player's effort, clipped to the powers the server takes.
double uvaPowerForDash(const Self& self, const ServerParam& sp, const Vec2& to_target, int cycles);

// Where the player is after `n` cycles without a command (UvA: predictPosAfterNrCycles(agent, n, 0)).
Vec2 uvaDriftedPosition(const Self& self, int n);

// UvA's predictCommandToMoveToPos (dDistBack 2.5, forwards): turn only when the body line misses the
// target by more than 0.9 (under 10 m), 2 (under 20 m) or 3 (beyond) times the kickable distance, or
// when the target lies behind and further than 2.5 m; else dash along the body so as to arrive in
// `cycles` cycles. (UvA's other turn condition, |angle| > player_when_to_turn, compares a constant
// 180 by operator precedence and always holds.)
BodyCommand uvaMoveToPos(const Self& self, const ServerParam& sp, const Vec2& target, int cycles);

// UvA's predictStateAfterCommand for its own player (no stamina given, so effort_max): a turn turns
// the body by moment / (1 + inertia * speed), a dash accelerates along the body (backwards for a
// negative power), the speed capped at the server's player_speed_max; then the player moves and
// its velocity decays. An empty command is a drift.
void uvaPredictStep(Self& state, const BodyCommand& command, const ServerParam& sp);

// Where a run of `cycles` such move-to-pos commands towards `target` ends, each planned to arrive
// in the cycles left (UvA's forecast inside predictCommandToInterceptBall).
Self uvaForecastRun(const Self& self, const ServerParam& sp, const Vec2& target, int cycles);

}  // namespace pg::skills
