#include "server/core/referee/kick_off_position_rule.h"

#include "server/core/referee/field_areas.h"
#include "server/core/simulation.h"

namespace pg::server {

void KickOffPositionRule::analyse() {
  const ServerParam& sp = sim_.serverParam();
  if (!sp.use_offside || !sp.forbid_kick_off_offside) return;
  const PlayMode pm = sim_.state().game.play_mode;
  if (pm == PlayMode::BeforeKickOff || pm == PlayMode::KickOffLeft || pm == PlayMode::KickOffRight)
    placePlayersInTheirField(sim_);
}

}  // namespace pg::server
