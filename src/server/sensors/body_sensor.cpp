#include "server/sensors/body_sensor.h"

#include "server/sensors/player_serializer.h"

namespace pg::server {

void buildSenseBody(const WorldState& world, const ServerParam& sp, PlayerId id, MessageBuffer& out) {
  const PlayerState& p = world.player(id);
  PlayerSerializer::forVersion(p.version).senseBody(world, sp, p, out);
}

void buildFullstate(const WorldState& world, const ServerParam& sp, PlayerId id, MessageBuffer& out) {
  const PlayerState& me = world.player(id);
  PlayerSerializer::forVersion(me.version).fullstate(world, sp, me, out);
}

}  // namespace pg::server
