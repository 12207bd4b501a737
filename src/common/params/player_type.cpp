#include "common/params/player_type.h"

#include <algorithm>
#include <cmath>

namespace pg {

PlayerType PlayerType::fromServerParam(const ServerParam& sp) {
  PlayerType t;
  t.id = 0;
  t.player_speed_max = sp.player_speed_max;
  t.stamina_inc_max = sp.stamina_inc_max;
  t.player_decay = sp.player_decay;
  t.inertia_moment = sp.inertia_moment;
  t.dash_power_rate = sp.dash_power_rate;
  t.player_size = sp.player_size;
  t.kickable_margin = sp.kickable_margin;
  t.kick_rand = sp.kick_rand;
  t.extra_stamina = sp.extra_stamina;
  t.effort_max = sp.effort_init;
  t.effort_min = sp.effort_min;
  t.kick_power_rate = sp.kick_power_rate;
  t.foul_detect_probability = sp.foul_detect_probability;
  t.catchable_area_l_stretch = 1.0;
  const double diagonal = std::sqrt(ServerParam::kPitchLength * ServerParam::kPitchLength +
                                    ServerParam::kPitchWidth * ServerParam::kPitchWidth);
  t.team_far_length = t.team_too_far_length = diagonal;
  t.player_max_observation_length = t.ball_max_observation_length = t.flag_max_observation_length = diagonal;
  t.dist_noise_rate = sp.dist_noise_rate;
  t.focus_dist_noise_rate = sp.focus_dist_noise_rate;
  t.land_dist_noise_rate = sp.land_dist_noise_rate;
  t.land_focus_dist_noise_rate = sp.land_focus_dist_noise_rate;
  return t;
}

double PlayerType::realSpeedMax(const ServerParam& sp) const {
  // Terminal speed v solves v = (v + a) * decay with a = max_dash_power * dash_power_rate * effort_max.
  const double accel = std::min(sp.max_dash_power * dash_power_rate * effort_max, sp.player_accel_max);
  const double terminal = accel / (1.0 - player_decay);
  return std::min(terminal, player_speed_max);
}

const ParamTable<PlayerType>& playerTypeTable() {
  static const ParamTable<PlayerType> table(
      {
          {"player_speed_max", &PlayerType::player_speed_max, 8},
          {"stamina_inc_max", &PlayerType::stamina_inc_max, 8},
          {"player_decay", &PlayerType::player_decay, 8},
          {"inertia_moment", &PlayerType::inertia_moment, 8},
          {"dash_power_rate", &PlayerType::dash_power_rate, 8},
          {"player_size", &PlayerType::player_size, 8},
          {"kickable_margin", &PlayerType::kickable_margin, 8},
          {"kick_rand", &PlayerType::kick_rand, 8},
          {"extra_stamina", &PlayerType::extra_stamina, 8},
          {"effort_max", &PlayerType::effort_max, 8},
          {"effort_min", &PlayerType::effort_min, 8},
          {"kick_power_rate", &PlayerType::kick_power_rate, 14},
          {"foul_detect_probability", &PlayerType::foul_detect_probability, 14},
          {"catchable_area_l_stretch", &PlayerType::catchable_area_l_stretch, 14},
          {"unum_far_length", &PlayerType::unum_far_length, 18},
          {"unum_too_far_length", &PlayerType::unum_too_far_length, 18},
          {"team_far_length", &PlayerType::team_far_length, 18},
          {"team_too_far_length", &PlayerType::team_too_far_length, 18},
          {"player_max_observation_length", &PlayerType::player_max_observation_length, 18},
          {"ball_vel_far_length", &PlayerType::ball_vel_far_length, 18},
          {"ball_vel_too_far_length", &PlayerType::ball_vel_too_far_length, 18},
          {"ball_max_observation_length", &PlayerType::ball_max_observation_length, 18},
          {"flag_chg_far_length", &PlayerType::flag_chg_far_length, 18},
          {"flag_chg_too_far_length", &PlayerType::flag_chg_too_far_length, 18},
          {"flag_max_observation_length", &PlayerType::flag_max_observation_length, 18},
          {"dist_noise_rate", &PlayerType::dist_noise_rate, 19},
          {"focus_dist_noise_rate", &PlayerType::focus_dist_noise_rate, 19},
          {"land_dist_noise_rate", &PlayerType::land_dist_noise_rate, 19},
          {"land_focus_dist_noise_rate", &PlayerType::land_focus_dist_noise_rate, 19},
      },
      /*keep_order=*/true);
  return table;
}

}  // namespace pg
