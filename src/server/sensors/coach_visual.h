#pragma once
// The trainer's visual `(see_global TIME ...)` in global coordinates: goals, ball, then every enabled
// player with position, velocity, body and neck angles as truncated integer degrees (and the pointing
// direction, t/k flags), as rcssserver 19 prints it.
#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

void buildSeeGlobal(const WorldState& world, const ServerParam& sp, MessageBuffer& out);

}  // namespace pg::server
