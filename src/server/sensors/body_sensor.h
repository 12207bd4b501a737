#pragma once
// `sense_body` (spec 7) for protocol 18/19 clients (v13-17 grammar without change_focus/focus_point
// for older versions), and `fullstate` (spec 7.1) in global coordinates.
#include "common/params/server_param.h"
#include "server/core/world_state.h"
#include "server/sensors/message_buffer.h"

namespace pg::server {

// Appends `(sense_body TIME ...)` for `id`.
void buildSenseBody(const WorldState& world, const ServerParam& sp, PlayerId id, MessageBuffer& out);

// Appends `(fullstate TIME ...)` for `id` (v13+ layout).
void buildFullstate(const WorldState& world, const ServerParam& sp, PlayerId id, MessageBuffer& out);

}  // namespace pg::server
