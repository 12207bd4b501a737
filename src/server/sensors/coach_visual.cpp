#include "server/sensors/coach_visual.h"

#include <cmath>

#include "common/geom/angle.h"
#include "server/core/wire_angles.h"

namespace pg::server {

void buildSeeGlobal(const WorldState& world, const ServerParam& sp, MessageBuffer& out, double version) {
  // rcssserver's coach visual families: 7 (neither pointing nor flags), 8-12 (pointing, " t"),
  // 13 and later (pointing, " t" or " k").
  const bool pointing = version >= 8.0;
  const bool kicked = version >= 13.0;
  // Goals in rcssserver's field order: right, then left.
  out.put("(see_global ").putInt(world.game.time).put(" ((g r) 52.5 0) ((g l) -52.5 0)");
  const BallState& b = world.ball;
  out.put(" ((b)").spaceNumber(b.pos.x()).spaceNumber(b.pos.y()).spaceNumber(b.vel.x()).spaceNumber(b.vel.y()).put(')');
  for (const PlayerState& p : world.players) {
    if (!p.enabled) continue;
    out.put(" (");
    putShortPlayerName(world, p, out);
    out.spaceNumber(p.pos.x()).spaceNumber(p.pos.y()).spaceNumber(p.vel.x()).spaceNumber(p.vel.y());
    out.spaceInt(truncatedWireDegrees(p.body_committed)).spaceInt(truncatedWireDegrees(p.neck_committed));
    if (pointing && p.arm.pointing(sp.point_to_duration)) {
      const Vec2 rel = p.arm.target - p.pos;
      out.spaceInt(static_cast<int>(std::rint(normalizeDeg(std::atan2(rel.y(), rel.x()) * kDegPerRad))));
    }
    if (pointing && p.tackling()) out.put(" t");
    else if (kicked && p.kickedLastCycle()) out.put(" k");
    out.put(')');
  }
  out.put(')');
}

void putShortPlayerName(const WorldState& world, const PlayerState& p, MessageBuffer& out) {
  out.put("(p \"").put(world.game.team_names[static_cast<std::size_t>(sideIndex(p.id.side))]).put("\" ");
  out.putInt(p.id.unum);
  if (p.goalie) out.put(" goalie");
  out.put(')');
}

void buildCoachHearOfSay(const WorldState& world, const SayMessage& say, MessageBuffer& out) {
  out.put("(hear ").putInt(say.time).put(' ');
  putShortPlayerName(world, world.player(say.speaker), out);
  out.put(" \"").put(say.text).put("\")");
}

}  // namespace pg::server
