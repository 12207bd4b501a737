#pragma once
// The deterministic parts of the physics (spec 4.2-4.5), as free functions over plain state so that
// each formula can be tested on its own. Random perturbations come in through `Noise`.
#include <functional>

#include "common/geom/vector2.h"
#include "common/params/player_type.h"
#include "common/params/server_param.h"
#include "server/core/world_state.h"

namespace pg::server {

// uniform(lo, hi): a draw in [lo, hi] (the caller decides what "noise off" returns).
using Noise = std::function<double(double lo, double hi)>;

// Clamps of the dash arguments (spec 3.1): power into [min_dash_power, max_dash_power], direction into
// [min_dash_angle, max_dash_angle] and onto the dash_angle_step grid.
double clampDashPower(const ServerParam& sp, double power);
double clampDashDirection(const ServerParam& sp, double dir);
// Direction-dependent effectiveness of a dash (1 at 0 deg, side_dash_rate at 90, back_dash_rate at 180).
double dashDirectionRate(const ServerParam& sp, double dir_deg);

// Applies the legs' dash commands of the cycle (step 1 of 4.1): acceleration, stamina cost and, for
// unequal legs, the rotation. Returns true when a leg dashed (the dash counter goes up).
bool applyDashEffect(PlayerState& p, const PlayerType& type, const ServerParam& sp, const Noise& noise);

// Turn: the new body direction (degrees) for a moment, current speed and type (3.2).
double turnedBody(double body_committed, double moment, double speed, const PlayerType& type,
                  const ServerParam& sp, const Noise& noise);

// The kick acceleration before noise (3.4), and the maximal noise radius.
struct KickResult {
  Vec2 accel{0.0, 0.0};
  double max_noise = 0.0;
};
KickResult kickAcceleration(const PlayerState& p, const BallState& ball, double power, double dir,
                            const PlayerType& type, const ServerParam& sp);

// One object's movement for a cycle (the `_inc` of 4.2), including the goal-post bounce (4.3).
struct MovingBody {
  Vec2& pos;
  Vec2& vel;
  Vec2& accel;
  double size;
  double decay;
  double rand;
  double max_accel;
  double max_speed;
};
// Returns true when the object touched a goal post.
bool moveBody(MovingBody body, const ServerParam& sp, const Noise& noise);

// Stamina, effort, recovery and capacity after movement (4.5).
void updateStamina(PlayerState& p, const PlayerType& type, const ServerParam& sp);

}  // namespace pg::server
