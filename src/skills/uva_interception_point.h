#pragma once
// Which point of the ball's path UvA Trilearn Base 2003's interceptor runs to
// (WorldModel::predictCommandToInterceptBall, WorldModelPredict.cpp), in this project's words.
//
// Every cycle UvA tries the ball's positions 0, 1, 2 ... cycles ahead. For each it forecasts a run of
// its own move-to-pos commands planned to arrive at that cycle (uva_move_to_pos.h) and notes how far
// from the ball the run ends. Among the reachable cycles (the run ends within the kickable distance)
// it knows three:
//   - the first reachable cycle;
//   - the "old" one: the cycle whose ball position lies nearest (under 1 m) to the point chosen in the
//     cycle before, if there the ball is still fast (over 0.6 m/cycle) and the run ends close to it
//     (under 0.7 of the kickable distance);
//   - the "safer" one: a chain of later cycles, each within 3 of the last (or of the old one), where
//     the run ends ever closer to the ball, while it still ends beyond 0.5 of the kickable distance;
//     an old point right before a link moves on to it.
// It runs to the old point unless the safer chain goes more than 2 cycles past it, and otherwise to
// the first. With no point from the cycle before, the first reachable point is the one, however much
// closer a later one would bring the ball to the body; with one, the old point may be carried along
// the chain and the ball taken many cycles later. The purpose, by UvA's own comment: a point that
// stays put from cycle to cycle, so that the run needs fewer turns.
// The point chosen is remembered for the next cycle and forgotten when the interceptor has not run
// for more than 2 cycles.
#include <optional>

#include "worldmodel/world_model.h"

namespace pg::skills {

// The facts of UvA's choice (WorldModelPredict.cpp, predictCommandToInterceptBall; player.conf).
struct UvaInterceptRule {
  static constexpr int kHorizon = 40;               // player_when_to_intercept in UvA's player.conf
  static constexpr int kPastFirst = 20;             // cycles tried after the first reachable one
  static constexpr int kNoneReachable = 100;        // cycles run for when nothing is reachable
  static constexpr double kFieldMargin = 1.0;       // the ball must lie 1 m inside the lines (isInField)
  static constexpr int kDriftCycles = 4;            // the drift before the run looks at most 4 cycles ahead
  static constexpr double kOldPointRadius = 1.0;    // the ball passes within 1 m of the old point
  static constexpr double kOldBallSpeed = 0.6;      // ... still faster than 0.6 m/cycle
  static constexpr double kOldEndRatio = 0.70;      // ... the run ends within 0.7 kickable distances
  static constexpr double kSaferStartDistance = 10; // the chain's first bound on the run's end distance
  static constexpr double kSaferEndRatio = 0.50;    // the chain stops once it ends within 0.5 of it
  static constexpr int kSaferStep = 3;              // each link within 3 cycles of the last (or the old)
  static constexpr double kSaferMaxAbsY = 32.0;     // safer points lie within |y| < 32 and |x| < 50
  static constexpr double kSaferMaxAbsX = 50.0;
  static constexpr int kOldKeptUntil = 2;           // the old point stays unless safer > old + 2
  static constexpr int kMemoryCycles = 2;           // the old point is forgotten after 2 cycles off
};

// The interceptor's memory from one cycle to the next (UvA keeps it in static variables).
struct UvaInterceptMemory {
  std::optional<Vec2> point;  // the point chosen the last time
  GameTime when;              // when that was
};

// The outcome of one cycle's choice.
struct UvaInterceptChoice {
  int cycles = UvaInterceptRule::kNoneReachable;  // cycles until the ball is at `point`
  Vec2 point = Vec2::Zero();
  int first = -1;  // the first reachable cycle, -1 if none
  int old = -1;    // the cycle nearest the previous point that qualified, -1 if none
  int safer = -1;  // the end of the safer chain, -1 if none
};

// The choice for a player in `self`'s state and a ball at (ball_pos, ball_vel), given the point it
// chose the cycle before (nullopt: none, or forgotten).
UvaInterceptChoice chooseUvaInterceptionPoint(const Self& self, const ServerParam& sp, const Vec2& ball_pos,
                                              const Vec2& ball_vel, const std::optional<Vec2>& previous);

// The previous point if the memory still holds one at `now` (UvA: forgotten when its last run lies
// more than 2 cycles back, counted as UvA's Time counts, stoppage included).
std::optional<Vec2> rememberedPoint(const UvaInterceptMemory& memory, const GameTime& now);

}  // namespace pg::skills
