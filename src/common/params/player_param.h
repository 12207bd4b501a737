#pragma once
// rcssserver 19 player parameters: the ranges from which heterogeneous player types are drawn
// (rcssserver 19's player_param). random_seed = -1 means "seed from the clock" on the real
// server; the value sent to clients is the seed actually used.
#include <string>

#include "common/params/param_table.h"

namespace pg {

struct PlayerParam {
  bool allow_mult_default_type = false;
  double catchable_area_l_stretch_max = 1.3;
  double catchable_area_l_stretch_min = 1.0;
  double dash_power_rate_delta_max = 0.0;
  double dash_power_rate_delta_min = 0.0;
  double effort_max_delta_factor = -0.004;
  double effort_min_delta_factor = -0.004;
  double extra_stamina_delta_max = 50.0;
  double extra_stamina_delta_min = 0.0;
  double foul_detect_probability_delta_factor = 0.0;
  double inertia_moment_delta_factor = 25.0;
  double kick_power_rate_delta_max = 0.0;
  double kick_power_rate_delta_min = 0.0;
  double kick_rand_delta_factor = 1.0;
  double kickable_margin_delta_max = 0.1;
  double kickable_margin_delta_min = -0.1;
  double new_dash_power_rate_delta_max = 0.0008;
  double new_dash_power_rate_delta_min = -0.0012;
  double new_stamina_inc_max_delta_factor = -6000.0;
  double player_decay_delta_max = 0.1;
  double player_decay_delta_min = -0.1;
  double player_size_delta_factor = -100.0;
  double player_speed_max_delta_max = 0.0;
  double player_speed_max_delta_min = 0.0;
  int player_types = 18;
  int pt_max = 1;
  int random_seed = -1;
  double stamina_inc_max_delta_factor = 0.0;
  int subs_max = 3;

  UnknownParams unknown;
};

const ParamTable<PlayerParam>& playerParamTable();

}  // namespace pg
