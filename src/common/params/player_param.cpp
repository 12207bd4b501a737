#include "common/params/player_param.h"

namespace pg {

const ParamTable<PlayerParam>& playerParamTable() {
  static const ParamTable<PlayerParam> table({
      {"allow_mult_default_type", &PlayerParam::allow_mult_default_type, 12},
      {"catchable_area_l_stretch_max", &PlayerParam::catchable_area_l_stretch_max, 14},
      {"catchable_area_l_stretch_min", &PlayerParam::catchable_area_l_stretch_min, 14},
      {"dash_power_rate_delta_max", &PlayerParam::dash_power_rate_delta_max, 7},
      {"dash_power_rate_delta_min", &PlayerParam::dash_power_rate_delta_min, 7},
      {"effort_max_delta_factor", &PlayerParam::effort_max_delta_factor, 7},
      {"effort_min_delta_factor", &PlayerParam::effort_min_delta_factor, 7},
      {"extra_stamina_delta_max", &PlayerParam::extra_stamina_delta_max, 7},
      {"extra_stamina_delta_min", &PlayerParam::extra_stamina_delta_min, 7},
      {"foul_detect_probability_delta_factor", &PlayerParam::foul_detect_probability_delta_factor, 14},
      {"inertia_moment_delta_factor", &PlayerParam::inertia_moment_delta_factor, 7},
      {"kick_power_rate_delta_max", &PlayerParam::kick_power_rate_delta_max, 14},
      {"kick_power_rate_delta_min", &PlayerParam::kick_power_rate_delta_min, 14},
      {"kick_rand_delta_factor", &PlayerParam::kick_rand_delta_factor, 7},
      {"kickable_margin_delta_max", &PlayerParam::kickable_margin_delta_max, 7},
      {"kickable_margin_delta_min", &PlayerParam::kickable_margin_delta_min, 7},
      {"new_dash_power_rate_delta_max", &PlayerParam::new_dash_power_rate_delta_max, 8},
      {"new_dash_power_rate_delta_min", &PlayerParam::new_dash_power_rate_delta_min, 8},
      {"new_stamina_inc_max_delta_factor", &PlayerParam::new_stamina_inc_max_delta_factor, 8},
      {"player_decay_delta_max", &PlayerParam::player_decay_delta_max, 7},
      {"player_decay_delta_min", &PlayerParam::player_decay_delta_min, 7},
      {"player_size_delta_factor", &PlayerParam::player_size_delta_factor, 7},
      {"player_speed_max_delta_max", &PlayerParam::player_speed_max_delta_max, 7},
      {"player_speed_max_delta_min", &PlayerParam::player_speed_max_delta_min, 7},
      {"player_types", &PlayerParam::player_types, 7},
      {"pt_max", &PlayerParam::pt_max, 7},
      {"random_seed", &PlayerParam::random_seed, 8},
      {"stamina_inc_max_delta_factor", &PlayerParam::stamina_inc_max_delta_factor, 7},
      {"subs_max", &PlayerParam::subs_max, 7},
  });
  return table;
}

}  // namespace pg
