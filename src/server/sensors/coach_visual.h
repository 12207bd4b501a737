#pragma once
// The trainer's visual `(see_global TIME ...)` in global coordinates: goals, ball, then every enabled
// player with type, position, velocity, body and neck angles (and t/k flags).
#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

void buildSeeGlobal(const WorldState& world, const ServerParam& sp, MessageBuffer& out);

}  // namespace pg::server
