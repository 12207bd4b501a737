#pragma once
// How soon a player can reach a moving ball, by a simple model: the ball follows its noise-free
// path; the player needs some cycles to turn towards the interception point and then runs at its
// type's top speed, and it is "there" when the ball comes within its kickable area (or catchable
// area for a goalie). Good enough to rank players; not a full dash simulation.
#include <array>
#include <optional>
#include <span>
#include <vector>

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

// Longer horizons are cut to this (a ball stops within ~100 cycles).
inline constexpr int kMaxInterceptHorizon = 200;

// Distance covered by k full dashes straight ahead from rest (the server's order: accel, speed clamp,
// move, decay), extended only as far as estimates have asked: most end within a few cycles.
class DashReach {
 public:
  DashReach(const PlayerType& type, const ServerParam& sp);
  bool sameParameters(const DashReach& other) const {
    return accel_ == other.accel_ && speed_max_ == other.speed_max_ && decay_ == other.decay_;
  }
  double operator()(int k);  // 0 <= k <= kMaxInterceptHorizon

 private:
  double accel_, speed_max_, decay_;
  double speed_ = 0.0, total_ = 0.0;
  int computed_ = 0;
  std::array<double, kMaxInterceptHorizon + 1> covered_;
};

// The ball's noise-free path from one state (position += velocity, velocity *= decay), extended on
// demand.
class BallPath {
 public:
  BallPath(const Vec2& pos, const Vec2& vel, double decay);
  bool startsAt(const Vec2& pos, const Vec2& vel, double decay) const {
    return pos == pos_[0] && vel == vel_[0] && decay == decay_;
  }
  void extendTo(int t);  // 0 <= t <= kMaxInterceptHorizon
  const Vec2& pos(int t) const { return pos_[static_cast<std::size_t>(t)]; }  // after extendTo(t)
  const Vec2& vel(int t) const { return vel_[static_cast<std::size_t>(t)]; }

 private:
  double decay_;
  int computed_ = 0;
  std::array<Vec2, kMaxInterceptHorizon + 1> pos_, vel_;
};

// What the estimates of one cycle share: the ball's path and each player type's dash reach. An
// estimate computes both the same way, step by step, with or without a cache; kept from one estimate
// to the next (a cycle asks for up to 11), they are computed once. Entries are found by their exact
// inputs, so a changed ball or type simply makes a new one.
class InterceptCache {
 public:
  DashReach& dashReach(const PlayerType& type, const ServerParam& sp);
  BallPath& ballPath(const Vec2& pos, const Vec2& vel, double decay);

 private:
  std::vector<DashReach> reaches_;  // one per player type in use: a short list
  std::optional<BallPath> ball_;
};

// Cycles until a player described by `who` can control the ball at (ball_pos, ball_vel). The cycles
// are tried in order, so a shorter max_cycles gives the same answer wherever the answer is within it.
// `cache` only saves work: the answer is the same without it.
InterceptResult estimateIntercept(const InterceptInput& who, const PlayerType& type, const ServerParam& sp,
                                  const Vec2& ball_pos, const Vec2& ball_vel, int max_cycles = kInterceptHorizon,
                                  InterceptCache* cache = nullptr);

// Cycles a player needs to turn to `dir` at speed |vel| (inertia, 180 deg maximum moment per turn).
int turnCyclesNeeded(double angle_diff_deg, double speed, const PlayerType& type, const ServerParam& sp,
                     double tolerance_deg);

}  // namespace pg
