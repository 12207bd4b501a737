#pragma once
// `sense_body` (spec 7) and `fullstate` (spec 7.1, global coordinates) in the dialect of the
// player's protocol version (player_serializer.h).
#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

// Appends `(sense_body TIME ...)` for `id`.
void buildSenseBody(const WorldState& world, const ServerParam& sp, PlayerId id, MessageBuffer& out);

// Appends `(fullstate TIME ...)` for `id` (the layout of its version family).
void buildFullstate(const WorldState& world, const ServerParam& sp, PlayerId id, MessageBuffer& out);

}  // namespace pg::server
