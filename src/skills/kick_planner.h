#pragma once
// Multi-kick planning with the server's kick model (spec 3.4, noise off): find up to three kicks that
// give the ball a wanted velocity, where every intermediate ball position stays kickable and clear
// of our own body next cycle. The planner works in a frame centred on the player.
#include <optional>
#include <vector>

#include "common/geom/vector2.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"

namespace pg::skills {

struct KickState {
  Vec2 ball_rel = Vec2::Zero();  // ball - player (own frame)
  Vec2 ball_vel = Vec2::Zero();
  Vec2 self_vel = Vec2::Zero();
  AngleDeg body;
};

struct KickStep {
  double power = 0.0;
  double dir = 0.0;               // relative to body
  Vec2 ball_vel_after = Vec2::Zero();  // ball velocity right after this kick (before the step)
};

struct KickPlan {
  std::vector<KickStep> steps;    // empty when nothing useful is possible
  Vec2 final_vel = Vec2::Zero();  // ball velocity after the last kick
  bool reaches_target = false;    // final_vel within tolerance of the wanted velocity
};

// Kick power multiplier (effective power = POWER * kick_power_rate * this), spec 3.4.
double kickPowerFactor(const Vec2& ball_rel, AngleDeg body, const PlayerType& type, const ServerParam& sp);
// The ball velocity after one kick (noise off, accel and speed clamped as at the step).
Vec2 ballVelocityAfterKick(const KickState& s, double power, double dir, const PlayerType& type, const ServerParam& sp);
// The (power, dir) whose kick brings the ball velocity closest to `wanted`; power clamped to maxpower.
KickStep bestSingleKick(const KickState& s, const Vec2& wanted, const PlayerType& type, const ServerParam& sp);
// Advances the ball and the (not dashing) player by one step; used to simulate a plan.
KickState stepAfterKick(const KickState& s, const KickStep& kick, const PlayerType& type, const ServerParam& sp);

class KickPlanner {
 public:
  KickPlanner(const ServerParam& sp, const PlayerType& type);
  // Plans for ball velocity `wanted` (own frame) with at most `max_kicks` kicks (1..3). The first
  // step is what to send now. If the target cannot be met, the plan reaching the highest speed along
  // the wanted direction is returned with reaches_target = false.
  KickPlan plan(const KickState& state, const Vec2& wanted, int max_kicks = 3) const;

 private:
  bool safeIntermediate(const Vec2& ball_rel_next) const;
  const ServerParam& sp_;
  const PlayerType& type_;
  std::vector<Vec2> waypoints_;  // candidate ball positions relative to the player, in the body frame
};

}  // namespace pg::skills
