#pragma once
// Set plays. Ours: the player nearest to the ball goes and kicks as in play on; the others take their
// positions. Theirs: every player keeps the required distance from the ball.
#include "agent/situation.h"
#include "common/geom/vector2.h"

namespace pg {

// 9.15 m plus a margin so that the referee never has to push us.
inline constexpr double kSetPlayKeepAway = 10.0;
// Our penalty area in the own frame (goal line at x = -52.5).
bool inOwnPenaltyArea(const Vec2& p);

// Whether this player takes our current set play. The goalie takes only set plays inside our penalty
// area (goal kicks, its free kick) and is passed over elsewhere. When the kick has waited for
// `urgency_cycles`, the second nearest goes as well, so that a disagreement between the players'
// world models cannot leave the ball lying until the referee drops it.
bool isSetPlayTaker(const Situation& s, int urgency_cycles);

// `pos` moved radially away from the ball until it is at least `keep_away` from it.
Vec2 keepAwayFromBall(const Vec2& pos, const Vec2& ball, double keep_away = kSetPlayKeepAway);

}  // namespace pg
