#pragma once
// UvA Trilearn Base 2003's own team, deMeer5 and deMeer5_goalie (its PlayerTeams.cpp), as decisions
// on a Situation (base-team setting strategy = demeer5). Field players:
//   before kick-off (kick-off modes included): the kick-off formation; our kick-off is taken by the
//     player nearest the centre spot (UvA: number 9) with a full-speed kick at a goal corner;
//   ball unknown: search it; kickable: a full-speed kick at the goal corner of the cycle's parity
//     (y = -+0.4 goal_width), unless the player is a pass learner; the fastest teammate to the ball
//     (the goalkeeper counts) intercepts unless the ball is theirs to restart; the others go to their
//     strategic position when further off than 1.5 m + |x - ball x| / 10 and fresh enough, else
//     they watch the ball.
// Goalkeeper: on a rectangle in front of its goal where the line from the ball to the goal centre
// crosses it; catches what is catchable; intercepts only what it reaches first of all players
// inside its penalty area; after a catch (and at our goal kick) turns to the side line, moves to the
// emptier rectangle corner after 25 cycles and kicks out after 28.
#include "agent/decision.h"

namespace pg {

Intent decideDeMeer5(const Situation& s, DecisionContext& context);
Intent decideDeMeer5Goalie(const Situation& s, DecisionContext& context);

// Parts, exposed for tests.
// UvA's WorldModel::isBeforeKickOff: before kick-off, after a goal, and both kick-off modes.
bool uvaBeforeKickOff(PlayMode mode);
// The goal corner deMeer5 aims at in `cycle`: (52.5, (-1 + 2 (cycle % 2)) * 0.4 * goal_width).
Vec2 deMeer5ShotTarget(int cycle);
// Whether self is the fastest of the known teammates to the ball (goalkeeper included; ties to self).
bool fastestTeammateToBall(const Situation& s);
// UvA's isBallInOurPossesion: the fastest known player to the ball is one of ours (self included).
bool uvaBallOurs(const Situation& s);
// Where deMeer5_goalie stands: the line from the ball to our goal's centre, met by the front of the
// rectangle x = -52.5 + 0.7 * 16.5, |y| <= 20.16 / 2, or by its sides; x no lower than -49.
Vec2 goalieRectanglePoint(const Vec2& ball);
// WorldModel::getStrategicPosition with Formations::getStrategicPosition: the formation of the mode
// (FT_INITIAL before kick-off), the ball moved for dead balls and possession, x behind the offside
// line less 1.5 m (up to the ball for a player behind it while ours), |y| <= 0.8 * 34.
Vec2 uvaStrategicPosition(const Situation& s, const FormationSet& formations, const DecisionSettings& settings);

}  // namespace pg
