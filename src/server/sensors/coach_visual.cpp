#include "server/sensors/coach_visual.h"

#include <cmath>

#include "common/geom/angle.h"
#include "server/core/wire_angles.h"

namespace pg::server {
namespace {

const std::string& teamName(const WorldState& world, const PlayerState& p) {
  return world.game.team_names[static_cast<std::size_t>(sideIndex(p.id.side))];
}

// rcssserver's long player name (PLAYER_NAME_FORMAT): no goalie mark, the team name unquoted.
void putLongPlayerName(const WorldState& world, const PlayerState& p, MessageBuffer& out) {
  out.put("(player ").put(teamName(world, p)).put(' ').putInt(p.id.unum).put(')');
}

// rcssserver's VisualSenderCoachV1 (coach versions 1-6): long names, body and neck before velocity.
void putObjectsV1(const WorldState& world, MessageBuffer& out) {
  out.put(" ((goal r) 52.5 0) ((goal l) -52.5 0)");
  const BallState& b = world.ball;
  out.put(" ((ball)").spaceNumber(b.pos.x()).spaceNumber(b.pos.y()).spaceNumber(b.vel.x()).spaceNumber(b.vel.y()).put(')');
  for (const PlayerState& p : world.players) {
    if (!p.enabled) continue;
    out.put(" (");
    putLongPlayerName(world, p, out);
    out.spaceNumber(p.pos.x()).spaceNumber(p.pos.y());
    out.spaceInt(truncatedWireDegrees(p.body_committed)).spaceInt(truncatedWireDegrees(p.neck_committed));
    out.spaceNumber(p.vel.x()).spaceNumber(p.vel.y()).put(')');
  }
}

// Coach versions 7 and later: short names, velocity before body and neck; `pointing` adds the
// pointing direction and " t" (v8+), `kicked` the " k" of a player that kicked (v13+ see_global).
void putObjects(const WorldState& world, const ServerParam& sp, MessageBuffer& out, bool pointing, bool kicked) {
  // Goals in rcssserver's field order: right, then left.
  out.put(" ((g r) 52.5 0) ((g l) -52.5 0)");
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
}

}  // namespace

void buildSeeGlobal(const WorldState& world, const ServerParam& sp, MessageBuffer& out, double version) {
  if (version < 7.0) {
    out.put("(see ").putInt(world.game.time);
    putObjectsV1(world, out);
  } else {
    // rcssserver's coach visual families: 7 (neither pointing nor flags), 8-12 (pointing, " t"),
    // 13 and later (pointing, " t" or " k").
    out.put("(see_global ").putInt(world.game.time);
    putObjects(world, sp, out, version >= 8.0, version >= 13.0);
  }
  out.put(')');
}

void buildCoachLook(const WorldState& world, const ServerParam& sp, MessageBuffer& out, double version) {
  out.put("(ok look ").putInt(world.game.time);
  if (version < 7.0) putObjectsV1(world, out);
  else putObjects(world, sp, out, version >= 13.0, false);
  out.put(')');
}

void putShortPlayerName(const WorldState& world, const PlayerState& p, MessageBuffer& out) {
  out.put("(p \"").put(teamName(world, p)).put("\" ");
  out.putInt(p.id.unum);
  if (p.goalie) out.put(" goalie");
  out.put(')');
}

void buildCoachHearOfSay(const WorldState& world, const SayMessage& say, MessageBuffer& out, double version) {
  out.put("(hear ").putInt(say.time).put(' ');
  if (version < 7.0) {
    putLongPlayerName(world, world.player(say.speaker), out);
    out.put(' ').put(say.text).put(')');
    return;
  }
  putShortPlayerName(world, world.player(say.speaker), out);
  out.put(" \"").put(say.text).put("\")");
}

}  // namespace pg::server
