#include "server/sensors/coach_serializer.h"

#include "server/sensors/coach_visual.h"

namespace pg::server {

const OnlineCoachSerializer& OnlineCoachSerializer::forVersion(double version) {
  static constexpr OnlineCoachSerializer v5(5), v6(6), v7(7), v8(8), v13(13), v14(14);
  if (version >= 14.0) return v14;
  if (version >= 13.0) return v13;
  if (version >= 8.0) return v8;
  if (version >= 7.0) return v7;
  if (version >= 6.0) return v6;
  return v5;
}

void OnlineCoachSerializer::init(Side side, MessageBuffer& out) const {
  // From 6 on the coach is told its side.
  if (family_ < 6) out.put("(init ok)");
  else out.put("(init ").put(sideChar(side)).put(" ok)");
}

void OnlineCoachSerializer::seeGlobal(const WorldState& world, const ServerParam& sp, Side viewer,
                                      MessageBuffer& out) const {
  buildSeeGlobal(world, sp, out, family_, viewer);
}

void OnlineCoachSerializer::look(const WorldState& world, const ServerParam& sp, Side viewer, MessageBuffer& out) const {
  buildCoachLook(world, sp, out, family_, viewer);
}

void OnlineCoachSerializer::hearOfSay(const WorldState& world, const ServerParam& sp, const SayMessage& say,
                                      Side viewer, MessageBuffer& out) const {
  buildCoachHearOfSay(world, sp, say, out, family_, viewer);
}

}  // namespace pg::server
