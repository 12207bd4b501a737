#pragma once
// One heterogeneous player type, as announced by `(player_type (id N)...)`. Type 0 is the plain
// server_param values; types 1..17 are drawn by the server from player_param (spec section 4.6).
#include <string>

#include "common/params/param_table.h"
#include "common/params/server_param.h"

namespace pg {

struct PlayerType {
  int id = 0;
  double player_speed_max = 1.05;
  double stamina_inc_max = 45.0;
  double player_decay = 0.4;
  double inertia_moment = 5.0;
  double dash_power_rate = 0.006;
  double player_size = 0.3;
  double kickable_margin = 0.7;
  double kick_rand = 0.1;
  double extra_stamina = 50.0;
  double effort_max = 1.0;
  double effort_min = 0.6;
  // v14+
  double kick_power_rate = 0.027;
  double foul_detect_probability = 0.5;
  double catchable_area_l_stretch = 1.0;
  // v18+: distances at which seen information fades
  double unum_far_length = 20.0;
  double unum_too_far_length = 40.0;
  double team_far_length = 125.096;
  double team_too_far_length = 125.096;
  double player_max_observation_length = 125.096;
  double ball_vel_far_length = 20.0;
  double ball_vel_too_far_length = 40.0;
  double ball_max_observation_length = 125.096;
  double flag_chg_far_length = 20.0;
  double flag_chg_too_far_length = 40.0;
  double flag_max_observation_length = 125.096;
  // v19+: noise rates of the Gaussian see model
  double dist_noise_rate = 0.0125;
  double focus_dist_noise_rate = 0.0125;
  double land_dist_noise_rate = 0.00125;
  double land_focus_dist_noise_rate = 0.00125;

  UnknownParams unknown;

  // The default type: every value taken from the server parameters.
  static PlayerType fromServerParam(const ServerParam& sp);

  double kickableArea(const ServerParam& sp) const { return player_size + sp.ball_size + kickable_margin; }
  // Top speed a full-effort dash can sustain, capped by player_speed_max.
  double realSpeedMax(const ServerParam& sp) const;
  double catchableAreaLengthMin(const ServerParam& sp) const { return sp.catchable_area_l * (2.0 - catchable_area_l_stretch); }
  double catchableAreaLengthMax(const ServerParam& sp) const { return sp.catchable_area_l * catchable_area_l_stretch; }
};

// Field table in the fixed order the server sends (not alphabetical); `id` is handled separately.
const ParamTable<PlayerType>& playerTypeTable();

}  // namespace pg
