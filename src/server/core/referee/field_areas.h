#pragma once
// Geometry the referee rules share: pitch/penalty/goal areas and the standard ways of moving a
// restart spot or the players (spec 9.3, 9.4). All in the global frame.
#include <optional>

#include "common/geom/side.h"
#include "common/geom/vector2.h"
#include "common/protocol/play_mode.h"

namespace pg::server {

class Simulation;

Vec2 truncateToPitch(Vec2 pos);
// Moves `pos` out of the penalty area of `side` (both when nullopt), as the real referee does.
Vec2 moveOutOfPenalty(std::optional<Side> side, Vec2 pos);
Vec2 moveOutOfGoalArea(std::optional<Side> side, Vec2 pos);
// Penalty area of `side` (both when nullopt), grown by the ball size.
bool inPenaltyArea(std::optional<Side> side, const Vec2& pos, double ball_size);

// Restart awards: place the ball and change the mode.
void awardFreeKick(Simulation& sim, Side side, Vec2 pos);
void awardGoalKick(Simulation& sim, Side side, Vec2 pos);
void awardKickIn(Simulation& sim, Side side, Vec2 pos);
void awardCornerKick(Simulation& sim, Side side, Vec2 pos);
void awardDropBall(Simulation& sim, Vec2 pos);

// Players of `side` (all when nullopt) inside the clearing circle around the ball are moved onto it
// (9.15 m, or 5.5 m after back passes / fouls in the penalty area), repeated up to 10 times.
void clearPlayersFromBall(Simulation& sim, std::optional<Side> side);
// Kick-off positioning (spec 9.2): players into their own half and, for the side not kicking off,
// out of the centre circle.
void placePlayersInTheirField(Simulation& sim);

}  // namespace pg::server
