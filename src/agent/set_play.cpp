#include "agent/set_play.h"

#include <cmath>

namespace pg {

bool inOwnPenaltyArea(const Vec2& p) { return p.x() <= -52.5 + 16.5 && std::fabs(p.y()) <= 20.16; }

bool isSetPlayTaker(const Situation& s, int urgency_cycles) {
  const bool goalie_may_take = inOwnPenaltyArea(s.ball_pos);
  if (s.self_goalie && !goalie_may_take) return false;
  const double own = (s.self_pos - s.ball_pos).norm();
  // Teammates clearly nearer than self. Positions of far players are rough in every model: with no
  // margin two players can each believe the other nearer and nobody goes; near-ties both go.
  constexpr double kTieMargin = 2.0;
  int nearer = 0;
  for (const KnownPlayer& mate : s.teammates) {
    if (mate.goalie && !goalie_may_take) continue;
    if ((mate.pos - s.ball_pos).norm() < own - kTieMargin) ++nearer;
  }
  if (nearer == 0) return true;
  return nearer == 1 && s.cycles_in_mode >= urgency_cycles;
}

Vec2 keepAwayFromBall(const Vec2& pos, const Vec2& ball, double keep_away) {
  const Vec2 off = pos - ball;
  const double d = off.norm();
  if (d >= keep_away) return pos;
  // Standing on the ball: step back towards our own goal.
  const Vec2 dir = d > 1e-6 ? Vec2(off / d) : Vec2(-1.0, 0.0);
  return ball + dir * keep_away;
}

}  // namespace pg
