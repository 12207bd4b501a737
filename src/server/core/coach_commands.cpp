// Online coach substitutions (spec 4.6): the limits the real server applies to
// `(change_player_type UNUM TYPE)` from a team's online coach.
#include <string>

#include "server/core/simulation.h"

namespace pg::server {

std::string Simulation::onlineCoachChangePlayerType(Side side, int unum, int type) {
  const GameState& g = state_.game;
  if (g.play_mode == PlayMode::PlayOn) return "(warning cannot_sub_while_playon)";
  if (sp_.half_time >= 0 && g.time >= sp_.normalTimeCycles() + sp_.extraHalfTimeCycles() * sp_.nr_extra_halfs)
    return "(warning cannot_sub_while_penalty_shootouts)";
  const int s = sideIndex(side);
  if (subs_count_[s] >= pp_.subs_max) return "(warning no_subs_left)";
  if (type < 0 || type >= static_cast<int>(types_.size())) return "(error out_of_range_player_type)";
  std::vector<int>& used = type_used_count_[s];
  if (used.empty()) used.assign(types_.size(), 0);
  const bool unlimited = type == 0 && pp_.allow_mult_default_type;
  if (!unlimited && used[type] > 0 && used[type] >= pp_.pt_max) return "(warning no_left_of_that_type)";
  if (unum < 1 || unum > kTeamSize || !state_.player({side, unum}).connected) return "(warning no_such_player)";
  int on_field = 0;
  for (const PlayerState& p : state_.players)
    if (p.id.side == side && p.connected && p.type == type && p.type != 0) ++on_field;
  if (!unlimited && on_field >= pp_.pt_max && state_.player({side, unum}).type != type)
    return "(warning max_of_that_type_on_field)";
  changePlayerType({side, unum}, type);
  if (g.time > 0) {  // substitutions before the first kick-off are free
    ++subs_count_[s];
    ++used[type];
  }
  return "(ok change_player_type " + std::to_string(unum) + " " + std::to_string(type) + ")";
}

}  // namespace pg::server
