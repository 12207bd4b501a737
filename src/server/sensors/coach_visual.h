#pragma once
// The trainer's visual `(see_global TIME ...)` in global coordinates: goals, ball, then every enabled
// player with position, velocity, body and neck angles as truncated integer degrees (and the pointing
// direction, t/k flags), as rcssserver 19 prints it; and what the coaches hear of a player's say.
#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

// `version`: the coach's protocol version (7 <= version < 20).
void buildSeeGlobal(const WorldState& world, const ServerParam& sp, MessageBuffer& out, double version = 19.0);

// rcssserver's short player name in coach messages: (p "TEAM" UNUM[ goalie]), without the type.
void putShortPlayerName(const WorldState& world, const PlayerState& p, MessageBuffer& out);

// What the trainer and the online coaches hear of a player's say: (hear TIME (p "TEAM" UNUM[ goalie]) "MSG").
void buildCoachHearOfSay(const WorldState& world, const SayMessage& say, MessageBuffer& out);

}  // namespace pg::server
