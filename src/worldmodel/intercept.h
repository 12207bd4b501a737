#pragma once
// How soon a player can reach a moving ball, by a simple model: the ball follows its noise-free
// path; the player needs some cycles to turn towards the interception point and then runs at its
// type's top speed, and it is "there" when the ball comes within its kickable area (or catchable
// area for a goalie). Good enough to rank players; not a full dash simulation.
#include <optional>
#include <span>

#include "common/geom/vector2.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"

namespace pg {

struct InterceptInput {
  Vec2 pos = Vec2::Zero();
  Vec2 vel = Vec2::Zero();
  std::optional<AngleDeg> body;  // unknown body: assume one turn is needed whenever |angle| > 0
  double control_radius = 1.085; // kickable area (or catchable length for the goalie)
};

struct InterceptResult {
  int cycles = -1;             // -1: not within max_cycles
  Vec2 ball_pos = Vec2::Zero();// where the ball is at that cycle
};

// The cycles an estimate looks ahead unless told otherwise.
inline constexpr int kInterceptHorizon = 60;

// Cycles until a player described by `who` can control the ball at (ball_pos, ball_vel). The cycles
// are tried in order, so a shorter max_cycles gives the same answer wherever the answer is within it.
InterceptResult estimateIntercept(const InterceptInput& who, const PlayerType& type, const ServerParam& sp,
                                  const Vec2& ball_pos, const Vec2& ball_vel, int max_cycles = kInterceptHorizon);

// Cycles a player needs to turn to `dir` at speed |vel| (inertia, 180 deg maximum moment per turn).
int turnCyclesNeeded(double angle_diff_deg, double speed, const PlayerType& type, const ServerParam& sp,
                     double tolerance_deg);

}  // namespace pg
